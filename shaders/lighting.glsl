// SPDX-License-Identifier: MIT
// C = A + sum over lights of att * Li (.) c(L), clamped to [0, 1] (LIGHTING.md).
// REFLECT and AMBIENT are #defined by the composer to the chosen model's functions.

// MAX_LIGHTS and the LIGHT_* types (LIGHT_POINT, LIGHT_DIRECTIONAL, LIGHT_SPOT: spot lights and
// the flashlight, which the CPU places at the eye) are #defined by the composer from
// src/render/UniformBlocks.h, the C++ mirror of the blocks below.

// uMaterial, the material, is the MaterialBlock (binding 2) that the composer declares.
// What every program shares, in two std140 blocks (bindings 0 and 1, set after linking):
// one upload a change for all programs. render/UniformBlocks.h mirrors them byte for byte;
// std140 gives every array element 16 bytes, whatever its type.
layout(std140) uniform Camera {
    mat4 uView;
    mat4 uProjection;
    vec3 uEye; // camera position, world space
};
layout(std140) uniform Lights {
    vec3 uAmbient; // Ia
    int uLightCount;
    int uLightType[MAX_LIGHTS];
    vec3 uLightPosition[MAX_LIGHTS];
    vec3 uLightDirection[MAX_LIGHTS]; // the way the light travels
    vec3 uLightColor[MAX_LIGHTS];
    vec3 uLightAttenuation[MAX_LIGHTS]; // kc, kl, kq
    float uLightCosInner[MAX_LIGHTS];   // spot: cos of the inner half-angle
    float uLightCosOuter[MAX_LIGHTS];   // spot: cos of the outer half-angle
};

// The tangent frame of SCENE_FORMAT.md: T orthogonalised against N, and B = cross(N, T).
Frame makeFrame(vec3 N, vec3 tangent, vec3 V) {
    vec3 T = tangent - N * dot(N, tangent);
    float length2 = dot(T, T);
    // A tangent parallel to N carries no direction; fall back as the mesh rule does.
    if (length2 < 1e-12) {
        vec3 c = cross(vec3(0.0, 1.0, 0.0), N);
        T = dot(c, c) < 1e-12 ? vec3(1.0, 0.0, 0.0) : c;
        T = normalize(T - N * dot(N, T));
    } else {
        T *= inversesqrt(length2);
    }
    Frame f;
    f.N = N;
    f.T = T;
    f.B = cross(N, T);
    f.V = V;
    f.L = N;
    return f;
}

// The cone factor of LIGHTING.md; inner == outer (equal cosines) is a hard edge.
float spotFactor(int i, vec3 L) {
    float cosTheta = dot(-L, normalize(uLightDirection[i]));
    float cosInner = uLightCosInner[i];
    float cosOuter = uLightCosOuter[i];
    if (cosInner > cosOuter) {
        return clamp((cosTheta - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
    }
    return cosTheta >= cosOuter ? 1.0 : 0.0;
}

// ---- Maps: the occlusion map scales the ambient light (maps.glsl sets it per fragment) ----
#if defined(OCCLUSION_MAP)
float gAmbientOcclusion = 1.0;
#define AMBIENT_LIGHT (uAmbient * gAmbientOcclusion)
#define AMBIENT_OCCLUSION gAmbientOcclusion
#else
#define AMBIENT_LIGHT uAmbient
#define AMBIENT_OCCLUSION 1.0
#endif
// ---- end of the maps section ----

#if defined(SHADOWS)
// shaders/shadows.glsl, composed after this file: the weight of light i's term at P, and of
// the ambient term, in the part of the sum being formed (LIGHTING.md, "With shadows").
float shadowWeight(int i, vec3 P, vec3 N, vec3 L, vec3 radiance);
float ambientWeight();
void shadowsAt(vec3 P, vec3 N); // Phong: the maps read once for every light below
#endif

// Linear colour in, unclamped: the lighting sum at world point P for material m.
vec3 shadeWith(MaterialParams m, vec3 P, vec3 N, vec3 tangent) {
    Frame f = makeFrame(N, tangent, normalize(uEye - P));
#if !MODEL_USES_LIGHTS
    // Decided when the program is composed, not by a uniform. With a uniform test here,
    // constant/phong measured about 1.3x slower than phong/phong on llvmpipe: the early
    // return did not spare it the light loop. Compiled out, it is the cheapest program.
#if defined(SHADOWS)
    return EMISSIVE_PART(REFLECT(m, f)) * ambientWeight(); // all in the part without lights
#else
    return EMISSIVE_PART(REFLECT(m, f)); // an unlit colour is the emissive part
#endif
#else
    vec3 color = AMBIENT_PART(AMBIENT(m, AMBIENT_LIGHT)); // uAmbient, times an occlusion map's value
#if defined(ENVIRONMENT_LIGHT)
    // The sky's light (environment.glsl) is ambient light as Ia is: an occlusion map scales
    // it, and with shadows it is in the part without lights.
    color += environmentLight(m, f) * AMBIENT_OCCLUSION;
#endif
#if defined(SHADOWS)
    color *= ambientWeight();
#if defined(SHADING_PHONG)
    shadowsAt(P, N);
#endif
#endif
    for (int i = 0; i < uLightCount; ++i) {
        vec3 radiance = uLightColor[i];
        if (uLightType[i] == LIGHT_DIRECTIONAL) {
            f.L = -normalize(uLightDirection[i]);
        } else {
            vec3 toLight = uLightPosition[i] - P;
            float d = length(toLight);
            f.L = toLight / d;
            vec3 k = uLightAttenuation[i];
            radiance /= k.x + k.y * d + k.z * d * d;
            if (uLightType[i] == LIGHT_SPOT) {
                radiance *= spotFactor(i, f.L);
            }
        }
#if defined(SHADOWS)
        radiance *= shadowWeight(i, P, N, f.L, radiance);
#endif
        color += radiance * REFLECT(m, f);
    }
    return color;
#endif
}

vec3 shadeUnclamped(vec3 P, vec3 N, vec3 tangent) { return shadeWith(uMaterial, P, N, tangent); }

#if defined(SURFACE_UVS)
uniform vec2 uUvScale; // the texture's and every map's (SURFACE_UVS: TEXTURED or a map)
#endif
#if defined(TEXTURED)
uniform sampler2D uTexture; // unit 0, set once after linking

// LIGHTING.md, "With a texture": every model is affine in the texel t, C = t (.) K + S.
// S is the colour with rd = ra = 0, and K what rd and ra add to it.
void shadeAffine(vec3 P, vec3 N, vec3 tangent, out vec3 K, out vec3 S) {
    MaterialParams untextured = uMaterial;
    untextured.rd = vec3(0.0);
    untextured.ra = vec3(0.0);
    S = shadeWith(untextured, P, N, tangent);
    K = shadeWith(uMaterial, P, N, tangent) - S;
}

// Per fragment: rd and ra take the texel's colour before the formula is evaluated.
vec3 shadeTextured(vec3 texel, vec3 P, vec3 N, vec3 tangent) {
    MaterialParams m = uMaterial;
    m.rd *= texel;
    m.ra *= texel;
#if defined(MODEL_FILE)
    shadelabTexelNow = texel; // a model file reads it as shadelabTexel (docs/model-files.md)
#endif
    return clamp(exposeAndToneMap(shadeWith(m, P, N, tangent)), 0.0, 1.0);
}
#endif

// The displayed colour of a lit point: exposure and tone curve (output.glsl), then the clamp.
vec3 shade(vec3 P, vec3 N, vec3 tangent) {
    return clamp(exposeAndToneMap(shadeUnclamped(P, N, tangent)), 0.0, 1.0);
}
