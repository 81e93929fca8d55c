// SPDX-License-Identifier: MIT
// ---- Maps (docs/lighting.md, "Maps"; section owner: the surfaces work, issue 20) ----------
// Composed into the fragment stage only, after lighting.glsl, when the material has a map
// that changes its lighting (ShaderVariant::maps). The C++ twin is lighting/Maps.cpp plus
// reference/ReferenceShading.cpp. The composer #defines, from the material's maps and model:
//   NORMAL_MAP, SPECULAR_MAP, ROUGHNESS_MAP, OCCLUSION_MAP: which maps are bound;
//   SPECULAR_MAP_F0: the specular map multiplies f0 (cook-torrance), else rs;
//   APPLY_ROUGHNESS_MAP(m, g): the model's own roughness-like parameters times g.
// These maps act in Phong shading only: Gouraud and flat light at vertices or centroids
// with the geometric normal, where a texel is not known.

#if defined(NORMAL_MAP)
uniform sampler2D uNormalMap; // linear RGBA8: rgb = (n + 1) / 2 in tangent space, +y up
#endif
#if defined(SPECULAR_MAP)
uniform sampler2D uSpecularMap; // sRGB, like the colour texture
#endif
#if defined(ROUGHNESS_MAP)
uniform sampler2D uRoughnessMap; // linear; red
#endif
#if defined(OCCLUSION_MAP)
uniform sampler2D uOcclusionMap; // linear; red
#endif

#if defined(NORMAL_MAP)
// The normal map's normal in world space. T is the mesh tangent orthogonalised against N as
// makeFrame does, B = cross(N, T) turned round where the triangle's uvs wind against its
// normal (a mirrored uv), so the map's +y is always the way v grows. The winding's sign comes
// from screen-space derivatives, constant over a triangle: no handedness attribute is needed.
vec3 mappedNormal(vec3 N, vec3 tangent, vec3 P, vec2 uv) {
    vec3 n = texture(uNormalMap, uv).rgb * 2.0 - 1.0;
    n.xy *= uMaterial.normalStrength;
    Frame f = makeFrame(N, tangent, N);
    vec2 uvX = dFdx(uv), uvY = dFdy(uv);
    float uvWinding = uvX.x * uvY.y - uvX.y * uvY.x;
    float facing = dot(cross(dFdx(P), dFdy(P)), N);
    float handedness = uvWinding * facing >= 0.0 ? 1.0 : -1.0;
    return normalize(f.T * n.x + handedness * f.B * n.y + N * n.z);
}
#endif

// Phong shading with maps: the material's parameters and normal at this fragment, then the
// same sum as everywhere else. `texel` is the colour texture's (1 without one).
vec3 shadeMapped(vec3 texel, vec3 P, vec3 N, vec3 tangent, vec2 uv) {
    MaterialParams m = uMaterial;
    m.rd *= texel;
    m.ra *= texel;
#if defined(SPECULAR_MAP)
    vec3 s = texture(uSpecularMap, uv).rgb;
#if defined(SPECULAR_MAP_F0)
    m.f0 *= s;
#else
    m.rs *= s;
#endif
#endif
#if defined(ROUGHNESS_MAP)
    float g = texture(uRoughnessMap, uv).r;
    APPLY_ROUGHNESS_MAP(m, g);
#endif
#if defined(OCCLUSION_MAP)
    gAmbientOcclusion = texture(uOcclusionMap, uv).r;
#endif
#if defined(NORMAL_MAP)
    N = mappedNormal(N, tangent, P, uv);
#endif
    return clamp(exposeAndToneMap(shadeWith(m, P, N, tangent)), 0.0, 1.0);
}
// ---- end of the maps section ---------------------------------------------------------------
