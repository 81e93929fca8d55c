// The output transform that every pixel goes through, surfaces and sky alike (LIGHTING.md):
// a clamped linear colour, sRGB-encoded where the scene asks for it.

uniform bool uSrgb; // encode the output with the sRGB transfer function

vec3 encodeOutput(vec3 c) {
    if (!uSrgb) {
        return c;
    }
    vec3 low = 12.92 * c;
    vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, vec3(lessThanEqual(c, vec3(0.0031308))));
}
