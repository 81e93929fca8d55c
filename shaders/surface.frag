// The fragment stage of every shading mode. Only Phong shading evaluates lighting here; with a
// texture, every mode samples the texel here, per fragment, so the texture stays sharp.

out vec4 fragColor;

#if defined(SHADING_PHONG)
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
#if defined(TEXTURED) && defined(SHADING_FLAT)
in vec2 gUv;
#define SURFACE_UV gUv
#elif defined(TEXTURED)
in vec2 vUv;
#define SURFACE_UV vUv
#endif

void main() {
#if defined(TEXTURED)
    vec3 texel = texture(uTexture, SURFACE_UV).rgb; // linear: the texture is sRGB8
#endif
#if defined(SHADING_PHONG) && defined(TEXTURED)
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
    fragColor = vec4(encodeOutput(color), 1.0);
}
