// SPDX-License-Identifier: MIT
// The output transform that every pixel goes through, surfaces and sky alike (LIGHTING.md):
// a clamped linear colour, sRGB-encoded where the scene asks for it. Lit surfaces first go
// through exposure and a tone curve (exposeAndToneMap); with the defaults that is no change.

uniform bool uSrgb;        // encode the output with the sRGB transfer function
uniform float uExposureEv; // --exposure in stops; 0 (also a never-set uniform's value) is none
uniform int uToneMap;      // --tonemap: 0 none, 1 reinhard, 2 aces (lighting::ToneMap)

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

vec3 encodeOutput(vec3 c) {
    if (!uSrgb) {
        return c;
    }
    vec3 low = 12.92 * c;
    vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, vec3(lessThanEqual(c, vec3(0.0031308))));
}
