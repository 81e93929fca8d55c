// C = A + sum over lights of att * Li (.) c(L), clamped to [0, 1] (LIGHTING.md).
// REFLECT and AMBIENT are #defined by the composer to the chosen model's functions.

#define MAX_LIGHTS 16
#define LIGHT_POINT 0
#define LIGHT_DIRECTIONAL 1

uniform MaterialParams uMaterial;
uniform vec3 uEye;        // camera position, world space
uniform vec3 uAmbient;    // Ia
uniform int uLightCount;
uniform int uLightType[MAX_LIGHTS];
uniform vec3 uLightPosition[MAX_LIGHTS];
uniform vec3 uLightDirection[MAX_LIGHTS]; // the way the light travels
uniform vec3 uLightColor[MAX_LIGHTS];
uniform vec3 uLightAttenuation[MAX_LIGHTS]; // kc, kl, kq
uniform bool uSrgb;       // encode the output with the sRGB transfer function
uniform float uExposureEv; // --exposure in stops; 0 (also a never-set uniform's value) is none
uniform int uToneMap;         // --tonemap: 0 none, 1 reinhard, 2 aces (lighting::ToneMap)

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

// Linear colour in, unclamped: the lighting sum at world point P.
vec3 shadeUnclamped(vec3 P, vec3 N, vec3 tangent) {
    Frame f = makeFrame(N, tangent, normalize(uEye - P));
#if !MODEL_USES_LIGHTS
    // Decided when the program is composed, not by a uniform. With a uniform test here,
    // constant/phong measured about 1.3x slower than phong/phong on llvmpipe: the early
    // return did not spare it the light loop. Compiled out, it is the cheapest program.
    return REFLECT(uMaterial, f);
#else
    vec3 color = AMBIENT(uMaterial, uAmbient);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 radiance = uLightColor[i];
        if (uLightType[i] == LIGHT_POINT) {
            vec3 toLight = uLightPosition[i] - P;
            float d = length(toLight);
            f.L = toLight / d;
            vec3 k = uLightAttenuation[i];
            radiance /= k.x + k.y * d + k.z * d * d;
        } else {
            f.L = -normalize(uLightDirection[i]);
        }
        color += radiance * REFLECT(uMaterial, f);
    }
    return color;
#endif
}

// After lighting and before the clamp: exposure, then the tone curve (lighting::exposeAndToneMap).
vec3 exposeAndToneMap(vec3 c) {
    if (uToneMap == 0 && uExposureEv == 0.0) {
        return c; // exactly LIGHTING.md's C
    }
    vec3 x = max(c, 0.0) * exp2(uExposureEv);
    if (uToneMap == 1) {
        return x / (1.0 + x);
    }
    if (uToneMap == 2) {
        return (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
    }
    return x;
}

vec3 shade(vec3 P, vec3 N, vec3 tangent) {
    return clamp(exposeAndToneMap(shadeUnclamped(P, N, tangent)), 0.0, 1.0);
}

vec3 encodeOutput(vec3 c) {
    if (!uSrgb) {
        return c;
    }
    vec3 low = 12.92 * c;
    vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, vec3(lessThanEqual(c, vec3(0.0031308))));
}
