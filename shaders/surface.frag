// SPDX-License-Identifier: MIT
// The fragment stage of every shading mode. Only Phong shading evaluates lighting here; with a
// texture, every mode samples the texel here, per fragment, so the texture stays sharp.

out vec4 fragColor;

// The ins are declared above this file by the composer, from the one table of them
// (render/StageInterface.cpp): Phong's world-space frame; Gouraud's colours, K and S or
// shadows.glsl's parts for both sides (vBack*, docs/lighting.md "Back faces"); flat's face
// colour, K and S or parts. The uvs come from flat's face (gUv) or the vertex stage (vUv).
#if defined(SURFACE_UVS) && defined(SHADING_FLAT)
#define SURFACE_UV gUv
#elif defined(SURFACE_UVS)
#define SURFACE_UV vUv
#endif
#if defined(EMISSIVE_MAP)
uniform sampler2D uEmissiveMap; // sRGB; maps section below
#endif

#if defined(SHADING_PHONG) || defined(SHADING_GOURAUD)
// docs/lighting.md, "Back faces": the fragment shows the back of its surface where the normal
// N points away from the eye's side of the triangle's plane, whose normal comes from the
// derivatives of P (so neither the winding nor a mirroring transform matters). The back is
// lit with N flipped: Phong flips it here, Gouraud takes the vertex stage's back colours.
// The CPU reference asks the same of its triangle (reference/ReferenceShading.cpp).
bool seesBack(vec3 N, vec3 P) {
#if defined(TEACHING_ONE_SIDED)
    return false; // the pitfalls light one side, as the course's code (render/Teaching.h)
#else
    vec3 face = cross(dFdx(P), dFdy(P));
    return dot(N, face) * dot(uEye - P, face) < 0.0;
#endif
}
#endif

void main() {
#if defined(SHADING_PHONG) || defined(SHADING_GOURAUD)
    vec3 N = normalize(vWorldNormal);
    bool back = seesBack(N, vWorldPosition);
    N = back ? -N : N;
#endif
#if defined(TEXTURED)
    vec3 texel = texture(uTexture, SURFACE_UV).rgb; // linear: the texture is sRGB8
#elif defined(LIGHTING_MAPS)
    vec3 texel = vec3(1.0);
#endif
#if defined(LIGHTING_MAPS)
    // Maps (maps.glsl): Phong shading only, so these programs have the Phong inputs. N is
    // already turned to the side the eye sees ("Back faces" above).
    vec3 color = shadeMapped(texel, vWorldPosition, N, vWorldTangent, SURFACE_UV);
#elif defined(SHADOWS) && defined(SHADING_GOURAUD) && defined(TEXTURED)
    vec3 color = clamp(exposeAndToneMap(back ? sumAffineParts(texel, vBackK, vBackS,
                                                              vWorldPosition, N)
                                             : sumAffineParts(texel, vK, vS, vWorldPosition, N)),
                       0.0, 1.0);
#elif defined(SHADOWS) && defined(SHADING_GOURAUD)
    vec3 color =
        clamp(exposeAndToneMap(sumParts(back ? vBackParts : vParts, vWorldPosition, N)), 0.0, 1.0);
#elif defined(SHADOWS) && defined(SHADING_FLAT) && defined(TEXTURED)
    vec3 color =
        clamp(exposeAndToneMap(sumAffineParts(texel, gK, gS, gWorldPosition, gFaceNormal)), 0.0,
              1.0);
#elif defined(SHADOWS) && defined(SHADING_FLAT)
    vec3 color = clamp(exposeAndToneMap(sumParts(gParts, gWorldPosition, gFaceNormal)), 0.0, 1.0);
#elif defined(SHADING_PHONG) && defined(TEXTURED)
    vec3 color = shadeTextured(texel, vWorldPosition, N, vWorldTangent);
#elif defined(SHADING_PHONG)
    vec3 color = shade(vWorldPosition, N, vWorldTangent);
#elif defined(SHADING_GOURAUD) && defined(TEXTURED)
    vec3 color = clamp(exposeAndToneMap(back ? texel * vBackK + vBackS : texel * vK + vS), 0.0, 1.0);
#elif defined(SHADING_GOURAUD)
    vec3 color = back ? vBackColor : vColor;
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
    // ---- Transparency (alpha.glsl, docs/lighting.md "Transparency"): at the end, so that
    // the derivatives above are taken before any fragment of the quad is discarded.
#if defined(ALPHA_BLEND) || defined(ALPHA_MASK)
#if defined(TEXTURED)
    float alpha = surfaceAlpha(texture(uTexture, SURFACE_UV).a);
#else
    float alpha = surfaceAlpha(1.0);
#endif
#endif
#if defined(ALPHA_MASK)
    if (alpha < uMaterial.alphaCutoff) {
        discard;
    }
#endif
#if defined(ALPHA_BLEND)
    fragColor = blendedOutput(encodeOutput(color), alpha);
#else
    fragColor = vec4(encodeOutput(color), 1.0);
#endif
    // ---- end of the transparency section ----
}
