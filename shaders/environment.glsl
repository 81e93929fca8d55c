// SPDX-License-Identifier: MIT
// ---- The environment light (docs/lighting.md, "Environment light"; issue 20, point 3) -------
// Composed after models.glsl and before lighting.glsl, only into programs of a scene whose sky
// lights it (ShaderVariant::environment): a scene without it compiles what it always did.
// The composer #defines ENVIRONMENT to the model's rule, one of the functions below, each the
// twin of lighting/Environment.cpp's function of the same name. The maps are
// render/EnvironmentMaps.h's: the sky prefiltered by roughness (one cube map a distribution,
// roughness m at mipmap level m * uEnvironmentMaxLevel), its irradiance, and the split sum's
// table. Only textureLod: the vertex and geometry stages (Gouraud, flat) light here too.

// S(R, m, the material's distribution), bound for each draw (EnvironmentMaps::specularCubeOf):
// one sampler, so a fragment makes one lookup, not one for each cube and a choice among them.
uniform samplerCube uEnvironmentSpecular;
uniform samplerCube uEnvironmentIrradiance; // E(N)
uniform sampler2D uEnvironmentBrdf;         // (A, B) at (N.V, m): rg beckmann, ba ggx
uniform float uEnvironmentIntensity;
uniform float uEnvironmentMaxLevel;         // the mipmap level of roughness 1
uniform float uEnvironmentBrdfSize;         // the table's side in texels
// Whether uEnvironmentSpecular is a narrow lobe's own cube, prefiltered at the material's exact
// roughness and read at level 0: below the first level a blend of two levels is too far from
// the integral (EnvironmentMaps).
uniform bool uEnvironmentUsesExact;

struct EnvironmentLobes {
    vec3 diffuse;    // times E(N)
    vec3 specular;   // times S(R, roughness, distribution)
    float roughness; // in [0, 1]
    int distribution;
    bool splitSum; // cook-torrance: specular also times f0 A + B
};

float environmentClamp(float x) { return clamp(x, 0.0, 1.0); }

EnvironmentLobes diffuseAndBeckmann(vec3 diffuse, vec3 specular, float roughness, Frame f) {
    EnvironmentLobes lobes;
    lobes.diffuse = diffuse;
    lobes.specular = dot(f.N, f.V) > 0.0 ? specular : vec3(0.0);
    lobes.roughness = environmentClamp(roughness);
    lobes.distribution = 0;
    lobes.splitSum = false;
    return lobes;
}

float blinnEquivalentRoughness(float h) { return sqrt(2.0 / (max(h, 0.0) + 2.0)); }
float phongEquivalentRoughness(float h) { return blinnEquivalentRoughness(4.0 * max(h, 0.0)); }
// The share of a white sky each lobe reflects (lighting/Environment.h): 2 / (h + 1) for
// Phong's, 8 (1 - 2^(-(h + 2) / 2)) / (h + 2) for Blinn's.
#if defined(TEACHING_SKY_BY_RS_ALONE)
// Teaching path (n), the mistake: the lobe weighed by rs alone mirrors all of the sky.
float phongSkyAlbedo(float h) { return 1.0; }
float blinnSkyAlbedo(float h) { return 1.0; }
#else
float phongSkyAlbedo(float h) { return 2.0 / (max(h, 0.0) + 1.0); }
float blinnSkyAlbedo(float h) {
    float n = max(h, 0.0) + 2.0;
    return 8.0 * (1.0 - exp2(-0.5 * n)) / n;
}
#endif

EnvironmentLobes environmentNone(MaterialParams m, Frame f) {
    return diffuseAndBeckmann(vec3(0.0), vec3(0.0), 1.0, f);
}

EnvironmentLobes environmentLambert(MaterialParams m, Frame f) {
    return diffuseAndBeckmann(m.rd, vec3(0.0), 1.0, f);
}

EnvironmentLobes environmentPhong(MaterialParams m, Frame f) {
    return diffuseAndBeckmann(m.rd, m.rs * phongSkyAlbedo(m.h), phongEquivalentRoughness(m.h), f);
}

EnvironmentLobes environmentBlinn(MaterialParams m, Frame f) {
    return diffuseAndBeckmann(m.rd, m.rs * blinnSkyAlbedo(m.h), blinnEquivalentRoughness(m.h), f);
}

EnvironmentLobes environmentCookTorrance(MaterialParams m, Frame f) {
    EnvironmentLobes lobes = diffuseAndBeckmann(m.rd, m.rs, m.roughness, f);
    lobes.distribution = m.distribution;
    lobes.splitSum = true;
    return lobes;
}

EnvironmentLobes environmentStrauss(MaterialParams m, Frame f) {
    float s = min(m.smoothness, 0.999);
    float metal = m.metalness;
    float t = m.transparency;
    float rdS = (1.0 - s * s * s) * (1.0 - t);
    float rn = (1.0 - t) - rdS;
    float gamma = normalisedAngle(dot(f.N, f.V));
    float fGamma = straussFresnel(gamma);
    float g = straussShadow(gamma);
    float rj = min(1.0, rn + (rn + STRAUSS_KJ) * fGamma * g * g);
    vec3 specularColor = 1.0 + metal * (1.0 - fGamma) * (m.rd - 1.0);
    return diffuseAndBeckmann(m.rd * ((1.0 - metal * s) * rdS), specularColor * rj,
                              phongEquivalentRoughness(3.0 / (1.0 - s)), f);
}

EnvironmentLobes environmentWard(MaterialParams m, Frame f) {
    float alpha = sqrt(max(m.alphaX, 0.0) * max(m.alphaY, 0.0));
    return diffuseAndBeckmann(m.rd, m.rs, alpha, f);
}

EnvironmentLobes environmentAshikhminShirley(MaterialParams m, Frame f) {
    float nv = environmentClamp(dot(f.N, f.V));
    vec3 diffuse = m.rd * (1.0 - m.rs) * (1.0 - pow5(1.0 - 0.5 * nv));
    vec3 fresnel = m.rs + (1.0 - m.rs) * pow5(1.0 - nv);
    float n = sqrt(max(m.nu, 0.0) * max(m.nv, 0.0));
    return diffuseAndBeckmann(diffuse, fresnel, blinnEquivalentRoughness(n), f);
}

// The split sum's (A, B), the table's texel i holding N.V (or m) = i / (size - 1).
vec2 environmentBrdf(float nv, float roughness, int distribution) {
    vec2 uv = (vec2(nv, roughness) * (uEnvironmentBrdfSize - 1.0) + 0.5) / uEnvironmentBrdfSize;
    vec4 ab = textureLod(uEnvironmentBrdf, uv, 0.0);
    return distribution == 1 ? ab.ba : ab.rg;
}

// intensity * (diffuse (.) E(N) + specular (.) S(R)), unclamped, like the rest of the sum.
vec3 environmentLight(MaterialParams m, Frame f) {
    EnvironmentLobes lobes = ENVIRONMENT(m, f);
    // A term view's parts (models.glsl): the diffuse lobe is diffuse light, the specular specular.
    vec3 color = DIFFUSE_PART(lobes.diffuse) * textureLod(uEnvironmentIrradiance, f.N, 0.0).rgb;
#if !ENVIRONMENT_SPECULAR
    // The rule's specular lobe is 0 (Lambert): its lookup would add exactly nothing, and on a
    // software rasteriser a cube map's filtered lookup is a good part of the fragment's cost.
    return uEnvironmentIntensity * color;
#else
    float nDotV = dot(f.N, f.V);
    vec3 specular = SPECULAR_PART(lobes.specular);
    if (lobes.splitSum) {
        vec2 ab = environmentBrdf(environmentClamp(nDotV), lobes.roughness, lobes.distribution);
        specular *= m.f0 * ab.x + ab.y;
    }
    vec3 R = normalize(2.0 * nDotV * f.N - f.V);
    float level = uEnvironmentUsesExact ? 0.0 : lobes.roughness * uEnvironmentMaxLevel;
    vec3 prefiltered = textureLod(uEnvironmentSpecular, R, level).rgb;
    return uEnvironmentIntensity * (color + specular * prefiltered);
#endif
}
// ---- end of the environment light -----------------------------------------------------------
