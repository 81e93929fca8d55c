// SPDX-License-Identifier: MIT
// Prefilters the sky into the environment maps once per sky (render/EnvironmentMaps.h;
// docs/lighting.md, "Environment light"). Each texel of one face and level of a cube map gets,
// for its direction d:
//   FILTER_SPECULAR:   S(d, m, D): samples of D around N = V = d, each sky weighted by N.l;
//   FILTER_IRRADIANCE: E(d): cosine-weighted samples of the sky.
// Each sample reads the sky at the mipmap level that matches the solid angle it stands for
// (filtered importance sampling), so a few hundred samples give a smooth map. The C++ twins
// of the sampling are lighting/Environment.cpp's; the CPU reference integrates the same.
// SKY_GRADIENT, SKY_CUBEMAP or SKY_DOME is #defined as for the sky pass.

out vec4 fragColor;

uniform int uFace;           // 0..5: +x, -x, +y, -y, +z, -z
uniform float uSize;         // this level's side in texels
uniform float uRoughness;    // FILTER_SPECULAR: m of this level
uniform int uDistribution;   // 0 beckmann, 1 ggx
uniform int uSamples;        // Hammersley points per texel
uniform float uSkyTexelSolidAngle; // of the sky image's base level, steradians

#if defined(SKY_GRADIENT)
uniform vec3 uZenith;
uniform vec3 uHorizon;
uniform vec3 uNadir;
#elif defined(SKY_CUBEMAP)
uniform samplerCube uSkyTexture; // unit 0
#else
uniform sampler2D uSkyTexture; // unit 0, equirectangular
#endif

const float PI = 3.14159265358979323846;

// The sky of SCENE_FORMAT.md in unit direction d, its image read at mipmap level `lod`.
vec3 skyAt(vec3 d, float lod) {
#if defined(SKY_GRADIENT)
    return d.y >= 0.0 ? uHorizon + (uZenith - uHorizon) * d.y
                      : uHorizon + (uNadir - uHorizon) * (-d.y);
#elif defined(SKY_CUBEMAP)
    return textureLod(uSkyTexture, d, lod).rgb;
#else
    float u = atan(d.x, d.z) / (2.0 * PI);
    u = u < 0.0 ? u + 1.0 : u;
    return textureLod(uSkyTexture, vec2(u, 1.0 - acos(clamp(d.y, -1.0, 1.0)) / PI), lod).rgb;
#endif
}

// GL's cube-map convention: the direction of face coordinates (sc, tc) in [-1, 1].
vec3 faceDirection(int face, vec2 c) {
    if (face == 0) return vec3(1.0, -c.y, -c.x);
    if (face == 1) return vec3(-1.0, -c.y, c.x);
    if (face == 2) return vec3(c.x, 1.0, c.y);
    if (face == 3) return vec3(c.x, -1.0, -c.y);
    if (face == 4) return vec3(c.x, -c.y, 1.0);
    return vec3(-c.x, -c.y, -1.0);
}

vec2 hammersley(uint i, uint n) {
    uint bits = (i << 16u) | (i >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return vec2((float(i) + 0.5) / float(n), float(bits) * 2.3283064365386963e-10);
}

// The mipmap level whose texels cover the solid angle of one of n samples of density pdf.
float sampleLod(float pdf, int n) {
    float perSample = 1.0 / (float(n) * max(pdf, 1e-6));
    return max(0.5 * log2(perSample / uSkyTexelSolidAngle), 0.0);
}

void main() {
    vec2 c = gl_FragCoord.xy / uSize * 2.0 - 1.0;
    vec3 N = normalize(faceDirection(uFace, c));
    vec3 up = abs(N.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 T = normalize(cross(up, N));
    vec3 B = cross(N, T);
    uint n = uint(uSamples);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < n; ++i) {
        vec2 xi = hammersley(i, n);
        float phi = 2.0 * PI * xi.y;
#if defined(FILTER_IRRADIANCE)
        float r = sqrt(xi.x);
        float cosTheta = sqrt(max(1.0 - xi.x, 0.0));
        vec3 l = vec3(r * cos(phi), r * sin(phi), cosTheta);
        float lod = sampleLod(cosTheta / PI, uSamples);
        sum += skyAt(normalize(l.x * T + l.y * B + l.z * N), lod);
        weight += 1.0;
#else
        float m = max(uRoughness, 1e-3);
        float m2 = m * m;
        float cos2 = uDistribution == 1 ? (1.0 - xi.x) / (1.0 + (m2 - 1.0) * xi.x)
                                        : 1.0 / (1.0 - m2 * log(1.0 - xi.x));
        float cosTheta = sqrt(cos2);
        float sinTheta = sqrt(max(1.0 - cos2, 0.0));
        vec3 h = vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
        vec3 l = 2.0 * h.z * h - vec3(0.0, 0.0, 1.0);
        if (l.z <= 0.0) {
            continue;
        }
        // The density of l is D(h) (N.h) / (4 V.h) = D / 4 with N = V.
        float D = uDistribution == 1
                      ? m2 / (PI * ((1.0 - cos2) + cos2 * m2) * ((1.0 - cos2) + cos2 * m2))
                      : exp(-(1.0 - cos2) / (cos2 * m2)) / (PI * m2 * cos2 * cos2);
        float lod = sampleLod(D / 4.0, uSamples);
        sum += l.z * skyAt(normalize(l.x * T + l.y * B + l.z * N), lod);
        weight += l.z;
#endif
    }
    fragColor = vec4(weight > 0.0 ? sum / weight : vec3(0.0), 1.0);
}
