// SPDX-License-Identifier: MIT
// Shadows (LIGHTING.md, "With shadows"), composed after lighting.glsl in the SHADOWS variant
// only, so a scene without a shadow-casting light compiles none of this.
//
// Every map is a layer of one depth array texture, read with hardware comparison: a
// directional light or a spot has one layer, a point light six (the faces of its cube,
// +x, -x, +y, -y, +z, -z). One sampler2DArrayShadow serves all lights, since GLSL 3.30 cannot
// index an array of samplers with a variable, and WebGL2 has no cube-map arrays.
// render/ShadowBlock.h mirrors the block byte for byte.

#define MAX_SHADOW_LIGHTS 4
#define MAX_SHADOW_LAYERS 24
#define SHADOW_PARTS 5 // part 0 (ambient and the other lights), one per shadow-casting light

layout(std140) uniform Shadows {
    mat4 uShadowMatrix[MAX_SHADOW_LAYERS];
    ivec4 uShadowOfLight[MAX_LIGHTS];          // x: the light's slot, -1 when it casts none
    vec4 uShadowBias[MAX_SHADOW_LIGHTS];       // x: normal offset (texels), y: texel size
                                               // (per unit distance for a perspective map)
    vec4 uShadowLightPosition[MAX_SHADOW_LIGHTS]; // xyz: the place, or towards a sun
    vec4 uShadowFilter;                        // x: PCF radius (texels), y: 1 / map size
};
uniform sampler2DArrayShadow uShadowMaps;

// Which part of the sum shadeWith() is forming: -1 every light, each times its visibility
// (Phong, per fragment); 0 the ambient and the lights that cast no shadow; k >= 1 the term of
// shadow-casting light k - 1 alone (Gouraud and flat carry the parts to the fragment).
int gShadowPart = -1;

float ambientWeight() { return gShadowPart > 0 ? 0.0 : 1.0; }

// The composer compiles this file for the scene's shadow layout (render/ShadowLayout.h): the
// number of slots, each slot's kind of map and the PCF grid's side are constants, so the loops
// below unroll and each slot runs the code of its own kind alone (docs/performance.md).
#define SHADOW_ORTHOGRAPHIC 0 // a directional light: one layer, w = 1
#define SHADOW_PERSPECTIVE 1  // a spot: one layer
#define SHADOW_CUBE 2         // a point light: six layers, +x, -x, +y, -y, +z, -z
const int kShadowKind[MAX_SHADOW_LIGHTS] = int[MAX_SHADOW_LIGHTS](SHADOW_KINDS);

// Slot s's first layer: the layers of the slots before it, in order (render/ShadowPass.cpp
// assigns them so, and render/ShadowLayout.cpp checks it). A constant for a constant s, so
// the matrix below is read at a fixed place, not through an index.
int firstShadowLayer(int s) {
    int layer = 0;
    for (int t = 0; t < s; ++t) {
        layer += kShadowKind[t] == SHADOW_CUBE ? 6 : 1;
    }
    return layer;
}

// How much of shadow slot s's light reaches P: 1 lit, 0 blocked, between at a filtered edge.
// s is a constant wherever this is called (an unrolled loop), so kShadowKind[s] is one too.
float shadowVisibility(int s, vec3 P, vec3 N) {
    int kind = kShadowKind[s];
    int layer = firstShadowLayer(s);
    // A directional light's slot holds the unit vector towards the light, a positional one's
    // its place (render/ShadowBlock.cpp).
    vec3 fromLight = P - uShadowLightPosition[s].xyz;
    vec3 L = kind == SHADOW_ORTHOGRAPHIC ? uShadowLightPosition[s].xyz : normalize(-fromLight);
    if (kind == SHADOW_CUBE) {
        vec3 a = abs(fromLight);
        int face = a.x >= a.y && a.x >= a.z ? (fromLight.x > 0.0 ? 0 : 1)
                   : a.y >= a.z             ? (fromLight.y > 0.0 ? 2 : 3)
                                            : (fromLight.z > 0.0 ? 4 : 5);
        layer += face;
    }
    // Normal-offset bias: look the map up from a point moved off the surface by a few texels,
    // more where the surface turns away from the light (where one texel spans more depth).
    // A perspective map's texel grows with the distance from the light.
    float texel = uShadowBias[s].y;
    if (kind != SHADOW_ORTHOGRAPHIC) {
        texel *= length(fromLight);
    }
    float cosine = clamp(dot(N, L), 0.0, 1.0);
    float offset = uShadowBias[s].x * max(1.0, uShadowFilter.x) * texel;
    vec3 moved = P + N * offset * sqrt(1.0 - cosine * cosine);
    vec4 clip = uShadowMatrix[layer] * vec4(moved, 1.0);
    vec3 at = clip.xyz;
    if (kind != SHADOW_ORTHOGRAPHIC) { // an orthographic map's w is 1
        if (clip.w <= 0.0) {
            return 1.0;
        }
        at /= clip.w;
    }
    at = at * 0.5 + 0.5;
    if (any(lessThan(at.xy, vec2(0.0))) || any(greaterThan(at.xy, vec2(1.0)))) {
        return 1.0; // outside the map, which covers every caster: nothing blocks
    }
    // Nearer than every caster: lit; beyond them all: compared at the far plane.
    float depth = clamp(at.z, 0.0, 1.0);
    // One bilinear comparison (a hard map is sampled nearest, so that one is hard), or PCF: a
    // k x k grid of comparisons over [-radius, radius] texels, each tap at the centre of its
    // cell and itself filtered over 2 x 2 texels by the hardware (k = SHADOW_TAPS,
    // render/ShadowLayout.h). Zero gradients, since the map has one level and llvmpipe then
    // spares the derivatives texture() takes (the same taps, the same filter).
    const int k = SHADOW_TAPS;
    float radius = k == 1 ? 0.0 : uShadowFilter.x;
    float cell = 2.0 * radius / float(k) * uShadowFilter.y;
    vec2 corner = at.xy - vec2(radius * uShadowFilter.y) + 0.5 * vec2(cell);
    float sum = 0.0;
    for (int j = 0; j < k; ++j) {
        for (int i = 0; i < k; ++i) {
            sum += textureGrad(uShadowMaps,
                               vec4(corner + vec2(float(i), float(j)) * cell, float(layer), depth),
                               vec2(0.0), vec2(0.0));
        }
    }
    return sum / float(k * k);
}

// Phong: every shadow slot's visibility at P, looked up once per fragment before the light
// loop (shadeWith), not once per light: llvmpipe runs a skipped lookup all the same, so a
// lookup inside the loop cost every light one (docs/performance.md).
float gShadowVisibility[MAX_SHADOW_LIGHTS];

void shadowsAt(vec3 P, vec3 N) {
    for (int s = 0; s < SHADOW_SLOT_COUNT; ++s) {
        gShadowVisibility[s] = shadowVisibility(s, P, N);
    }
}

float shadowWeight(int i, vec3 P, vec3 N, vec3 L, vec3 radiance) {
    int s = uShadowOfLight[i].x;
    if (gShadowPart < 0) {
        return s < 0 ? 1.0 : gShadowVisibility[s];
    }
    if (gShadowPart == 0) {
        return s < 0 ? 1.0 : 0.0;
    }
    return s == gShadowPart - 1 ? 1.0 : 0.0;
}

// Gouraud and flat: the parts of C at a vertex or a centroid, unclamped. parts[0] holds the
// ambient and the lights without shadows; parts[k + 1] shadow slot k's term.
void shadeParts(vec3 P, vec3 N, vec3 tangent, out vec3 parts[SHADOW_PARTS]) {
    for (int p = 0; p < SHADOW_PARTS; ++p) {
        gShadowPart = p;
        parts[p] = p <= SHADOW_SLOT_COUNT ? shadeUnclamped(P, N, tangent) : vec3(0.0);
    }
    gShadowPart = -1;
}

// The fragment's sum of the parts, each shadow-casting light's weighted by its visibility.
vec3 sumParts(vec3 parts[SHADOW_PARTS], vec3 P, vec3 N) {
    vec3 color = parts[0];
    for (int s = 0; s < SHADOW_SLOT_COUNT; ++s) {
        if (parts[s + 1] != vec3(0.0)) { // a light that gives nothing here needs no lookup
            color += shadowVisibility(s, P, N) * parts[s + 1];
        }
    }
    return color;
}

#if defined(TEXTURED)
// The same for C = t (.) K + S: K and S in parts.
void shadeAffineParts(vec3 P, vec3 N, vec3 tangent, out vec3 K[SHADOW_PARTS],
                      out vec3 S[SHADOW_PARTS]) {
    for (int p = 0; p < SHADOW_PARTS; ++p) {
        gShadowPart = p;
        if (p <= SHADOW_SLOT_COUNT) {
            shadeAffine(P, N, tangent, K[p], S[p]);
        } else {
            K[p] = vec3(0.0);
            S[p] = vec3(0.0);
        }
    }
    gShadowPart = -1;
}

vec3 sumAffineParts(vec3 texel, vec3 K[SHADOW_PARTS], vec3 S[SHADOW_PARTS], vec3 P, vec3 N) {
    vec3 k = K[0], s = S[0];
    for (int i = 0; i < SHADOW_SLOT_COUNT; ++i) {
        if (K[i + 1] != vec3(0.0) || S[i + 1] != vec3(0.0)) {
            float v = shadowVisibility(i, P, N);
            k += v * K[i + 1];
            s += v * S[i + 1];
        }
    }
    return texel * k + s;
}
#endif
