// The fragment stage of every shading mode. Only Phong shading evaluates lighting here; with a
// texture, every mode samples the texel here, per fragment, so the texture stays sharp.

out vec4 fragColor;

#if defined(SHADOWS) && defined(SHADING_GOURAUD)
// The parts of C (shadows.glsl): each shadow-casting light's weighted by its visibility here.
#if defined(TEXTURED)
in vec3 vK[SHADOW_PARTS];
in vec3 vS[SHADOW_PARTS];
#else
in vec3 vParts[SHADOW_PARTS];
#endif
in vec3 vWorldPosition;
in vec3 vWorldNormal;
#elif defined(SHADOWS) && defined(SHADING_FLAT)
#if defined(TEXTURED)
flat in vec3 gK[SHADOW_PARTS];
flat in vec3 gS[SHADOW_PARTS];
#else
flat in vec3 gParts[SHADOW_PARTS];
#endif
in vec3 gWorldPosition;
flat in vec3 gFaceNormal;
#elif defined(SHADING_PHONG)
in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec3 vWorldTangent;
#elif defined(SHADING_GOURAUD) && defined(TEXTURED)
in vec3 vK;
in vec3 vS;
#elif defined(SHADING_GOURAUD)
in vec3 vColor;
#elif defined(TEXTURED)
flat in vec3 gK;
flat in vec3 gS;
#else
flat in vec3 gColor;
#endif
#if defined(SURFACE_UVS) && defined(SHADING_FLAT)
in vec2 gUv;
#define SURFACE_UV gUv
#elif defined(SURFACE_UVS)
in vec2 vUv;
#define SURFACE_UV vUv
#endif
#if defined(EMISSIVE_MAP)
uniform sampler2D uEmissiveMap; // sRGB; maps section below
#endif

void main() {
#if defined(TEXTURED)
    vec3 texel = texture(uTexture, SURFACE_UV).rgb; // linear: the texture is sRGB8
#elif defined(LIGHTING_MAPS)
    vec3 texel = vec3(1.0);
#endif
#if defined(LIGHTING_MAPS)
    // Maps (maps.glsl): Phong shading only, so these programs have the Phong inputs.
    vec3 color = shadeMapped(texel, vWorldPosition, normalize(vWorldNormal), vWorldTangent,
                             SURFACE_UV);
#elif defined(SHADOWS) && defined(SHADING_GOURAUD) && defined(TEXTURED)
    vec3 color = clamp(exposeAndToneMap(sumAffineParts(texel, vK, vS, vWorldPosition,
                                                       normalize(vWorldNormal))),
                       0.0, 1.0);
#elif defined(SHADOWS) && defined(SHADING_GOURAUD)
    vec3 color = clamp(exposeAndToneMap(sumParts(vParts, vWorldPosition, normalize(vWorldNormal))),
                       0.0, 1.0);
#elif defined(SHADOWS) && defined(SHADING_FLAT) && defined(TEXTURED)
    vec3 color =
        clamp(exposeAndToneMap(sumAffineParts(texel, gK, gS, gWorldPosition, gFaceNormal)), 0.0,
              1.0);
#elif defined(SHADOWS) && defined(SHADING_FLAT)
    vec3 color = clamp(exposeAndToneMap(sumParts(gParts, gWorldPosition, gFaceNormal)), 0.0, 1.0);
#elif defined(SHADING_PHONG) && defined(TEXTURED)
    vec3 color =
        shadeTextured(texel, vWorldPosition, normalize(vWorldNormal), vWorldTangent);
#elif defined(SHADING_PHONG)
    vec3 color = shade(vWorldPosition, normalize(vWorldNormal), vWorldTangent);
#elif defined(SHADING_GOURAUD) && defined(TEXTURED)
    vec3 color = clamp(exposeAndToneMap(texel * vK + vS), 0.0, 1.0);
#elif defined(SHADING_GOURAUD)
    vec3 color = vColor;
#elif defined(TEXTURED)
    vec3 color = clamp(exposeAndToneMap(texel * gK + gS), 0.0, 1.0);
#else
    vec3 color = gColor;
#endif
    // ---- Maps: emission (docs/lighting.md, "Maps"), in every mode and model. Unlit, added
    // to the displayed colour after exposure and the tone curve, then clamped again.
#if defined(EMISSIVE_MAP)
    color = clamp(color + uMaterial.emissive * texture(uEmissiveMap, SURFACE_UV).rgb, 0.0, 1.0);
#elif defined(EMISSIVE)
    color = clamp(color + uMaterial.emissive, 0.0, 1.0);
#endif
    // ---- end of the maps section ----
    fragColor = vec4(encodeOutput(color), 1.0);
}
