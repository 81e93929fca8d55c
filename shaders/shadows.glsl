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
    ivec4 uShadowSlot[MAX_SHADOW_LIGHTS];      // x: light index, y: first layer, z: layers
    vec4 uShadowBias[MAX_SHADOW_LIGHTS];       // x: normal offset (texels), y: texel size,
                                               // z: 1 when y is per unit distance
    vec4 uShadowLightPosition[MAX_SHADOW_LIGHTS];
    ivec4 uShadowSettings;                     // x: slots in use, y: 1 for PCF
    vec4 uShadowFilter;                        // x: PCF radius (texels), y: 1 / map size
};
uniform sampler2DArrayShadow uShadowMaps;

// Which part of the sum shadeWith() is forming: -1 every light, each times its visibility
// (Phong, per fragment); 0 the ambient and the lights that cast no shadow; k >= 1 the term of
// shadow-casting light k - 1 alone (Gouraud and flat carry the parts to the fragment).
int gShadowPart = -1;

float ambientWeight() { return gShadowPart > 0 ? 0.0 : 1.0; }

// How much of shadow slot s's light reaches P: 1 lit, 0 blocked, between at a filtered edge.
float shadowVisibility(int s, vec3 P, vec3 N) {
    int lightIndex = uShadowSlot[s].x;
    int layer = uShadowSlot[s].y;
    vec3 fromLight = P - uShadowLightPosition[s].xyz;
    vec3 L = uLightType[lightIndex] == LIGHT_DIRECTIONAL ? -normalize(uLightDirection[lightIndex])
                                                         : normalize(-fromLight);
    if (uShadowSlot[s].z == 6) {
        vec3 a = abs(fromLight);
        int face = a.x >= a.y && a.x >= a.z ? (fromLight.x > 0.0 ? 0 : 1)
                   : a.y >= a.z             ? (fromLight.y > 0.0 ? 2 : 3)
                                            : (fromLight.z > 0.0 ? 4 : 5);
        layer += face;
    }
    // Normal-offset bias: look the map up from a point moved off the surface by a few texels,
    // more where the surface turns away from the light (where one texel spans more depth).
    float texel = uShadowBias[s].y;
    if (uShadowBias[s].z > 0.5) {
        texel *= length(fromLight);
    }
    float cosine = clamp(dot(N, L), 0.0, 1.0);
    float offset = uShadowBias[s].x * max(1.0, uShadowFilter.x) * texel;
    vec3 moved = P + N * offset * sqrt(1.0 - cosine * cosine);
    vec4 clip = uShadowMatrix[layer] * vec4(moved, 1.0);
    if (clip.w <= 0.0) {
        return 1.0;
    }
    vec3 at = clip.xyz / clip.w * 0.5 + 0.5;
    if (any(lessThan(at.xy, vec2(0.0))) || any(greaterThan(at.xy, vec2(1.0)))) {
        return 1.0; // outside the map, which covers every caster: nothing blocks
    }
    // Nearer than every caster: lit; beyond them all: compared at the far plane.
    float depth = clamp(at.z, 0.0, 1.0);
    if (uShadowSettings.y == 0) {
        return texture(uShadowMaps, vec4(at.xy, float(layer), depth));
    }
    // PCF: a k x k grid of comparisons over [-radius, radius] texels, each tap at the centre of
    // its cell and itself filtered over 2 x 2 texels by the hardware; k = max(2, ceil(radius)),
    // so neighbouring taps are at most 2 texels apart and the bilinear footprints meet. At the
    // default radius 1.5 that is 4 taps: on llvmpipe each costs about as much as the lighting.
    float radius = uShadowFilter.x;
    if (radius <= 0.0) {
        return texture(uShadowMaps, vec4(at.xy, float(layer), depth));
    }
    int k = max(2, int(ceil(radius)));
    float cell = 2.0 * radius / float(k) * uShadowFilter.y;
    vec2 corner = at.xy - vec2(radius * uShadowFilter.y) + 0.5 * vec2(cell);
    float sum = 0.0;
    for (int y = 0; y < k; ++y) {
        for (int x = 0; x < k; ++x) {
            sum += texture(uShadowMaps, vec4(corner + vec2(float(x), float(y)) * cell,
                                             float(layer), depth));
        }
    }
    return sum / float(k * k);
}

float shadowWeight(int i, vec3 P, vec3 N, vec3 L, vec3 radiance) {
    int s = uShadowOfLight[i].x;
    if (gShadowPart < 0) {
        // Where the light gives nothing anyway (behind the surface, outside a cone), the map
        // is not read: the weight cannot change the colour there.
        bool dark = dot(N, L) <= 0.0 || radiance == vec3(0.0);
        return s < 0 || dark ? 1.0 : shadowVisibility(s, P, N);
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
        parts[p] = p <= uShadowSettings.x ? shadeUnclamped(P, N, tangent) : vec3(0.0);
    }
    gShadowPart = -1;
}

// The fragment's sum of the parts, each shadow-casting light's weighted by its visibility.
vec3 sumParts(vec3 parts[SHADOW_PARTS], vec3 P, vec3 N) {
    vec3 color = parts[0];
    for (int s = 0; s < uShadowSettings.x; ++s) {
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
        if (p <= uShadowSettings.x) {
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
    for (int i = 0; i < uShadowSettings.x; ++i) {
        if (K[i + 1] != vec3(0.0) || S[i + 1] != vec3(0.0)) {
            float v = shadowVisibility(i, P, N);
            k += v * K[i + 1];
            s += v * S[i + 1];
        }
    }
    return texel * k + s;
}
#endif
