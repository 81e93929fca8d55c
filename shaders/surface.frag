// The fragment stage of every shading mode. Only Phong shading evaluates lighting here.

out vec4 fragColor;

#if defined(SHADING_PHONG)
in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec3 vWorldTangent;
#elif defined(SHADING_GOURAUD)
in vec3 vColor;
#else
flat in vec3 gColor;
#endif

void main() {
#if defined(SHADING_PHONG)
    vec3 color = shade(vWorldPosition, normalize(vWorldNormal), vWorldTangent);
#elif defined(SHADING_GOURAUD)
    vec3 color = vColor;
#else
    vec3 color = gColor;
#endif
    fragColor = vec4(encodeOutput(color), 1.0);
}
