// SPDX-License-Identifier: MIT
// ---- Transparency (docs/lighting.md, "Transparency"; section owner: issue 20 point 2) -------
// Composed into the fragment stage only, after lighting.glsl, when the material's alphaMode is
// blend or mask (ShaderVariant::alpha, render/Transparency.h); an opaque material compiles
// without it, exactly as before. The C++ twin is reference/BlendLayers.cpp. The composer
// #defines:
//   ALPHA_BLEND: the fragment is premultiplied, for glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
//   ALPHA_MASK: the fragment is cut out where its alpha is below alphaCutoff, else opaque;
//   ALPHA_TRANSMITS: blend and a model that reads Strauss's transparency t: the covered part
//   also lets t of what is behind through.

// The surface's alpha a: opacity times the colour texture's alpha (1 without one).
float surfaceAlpha(float texelAlpha) {
    return clamp(uMaterial.opacity * texelAlpha, 0.0, 1.0);
}

#if defined(ALPHA_BLEND)
// The displayed colour `shown` (sRGB-encoded where the scene asks) over what is behind:
// result = a * shown + (1 - a (1 - t)) * behind, with t = 0 for every model but Strauss.
vec4 blendedOutput(vec3 shown, float a) {
#if defined(ALPHA_TRANSMITS)
    float transmitted = clamp(uMaterial.transparency, 0.0, 1.0);
#else
    float transmitted = 0.0;
#endif
    return vec4(shown * a, a * (1.0 - transmitted));
}
#endif
// ---- end of the transparency section ----------------------------------------------------------
