// SPDX-License-Identifier: MIT
// The shadow pass writes depth only; no colour attachment is bound. With SHADOW_MASK a cut-out
// casts no shadow: the fragment is discarded where the surface's alpha, opacity times the
// colour texture's alpha (shaders/alpha.glsl), is below the cutoff.

#if defined(SHADOW_MASK)
in vec2 vUv;
uniform sampler2D uTexture;
uniform float uOpacity;
uniform float uAlphaCutoff;
#endif

void main() {
#if defined(SHADOW_MASK)
    if (clamp(uOpacity * texture(uTexture, vUv).a, 0.0, 1.0) < uAlphaCutoff) {
        discard;
    }
#endif
}
