#pragma once
// The lecture's classic mistakes, reproduced on purpose for `shadelab pitfalls`.
//
// These are teaching paths only. Every flag defaults to false, nothing but the pitfalls
// figures sets one, and each names the exact mistake it puts in place.

#include <cstdint>

namespace shadelab::render {

struct TeachingMistakes {
    // (a) glEnable(GL_DEPTH_TEST) forgotten: later objects paint over nearer ones.
    bool depthTestDisabled = false;
    // (b) normal = (uModel * vec4(aNormal, 1.0)).xyz instead of the normal matrix: translation
    //     leaks into the normal and non-uniform scale tilts it.
    bool normalsByModelMatrixW1 = false;
    // (c) glVertexAttribPointer(..., (void*)3) for the normal: 3 bytes, where 3 * sizeof(float)
    //     was meant, so the normal is read from the middle of the position's floats.
    bool normalOffsetThreeBytes = false;
    // (d) specular added without the [N.L > 0] facing guard: highlights shine through from behind.
    bool specularWithoutFacingGuard = false;

    bool operator==(const TeachingMistakes&) const = default;
    bool any() const {
        return depthTestDisabled || normalsByModelMatrixW1 || normalOffsetThreeBytes ||
               specularWithoutFacingGuard;
    }
};

// What else, beside the model and the shading mode, changes a program's GLSL: the mistakes
// that live there, and whether the surface samples a texture. A key for the program library.
struct ShaderVariant {
    bool normalsByModelMatrixW1 = false;
    bool specularWithoutFacingGuard = false;
    bool textured = false;
    // Model and normal matrices come per instance, from vertex attributes, not uniforms
    // (render/InstanceBuffer.h); not a teaching path, but it changes the GLSL all the same.
    bool instanced = false;
    // A light casts shadows: the SHADOWS variant reads the maps (shaders/shadows.glsl). A scene
    // without one never compiles it, so it renders exactly as before shadows existed.
    bool shadows = false;
    // The material's maps and emission (render/SurfaceMaps.h, MapBit): each bound map and the
    // EMISSIVE sum are compiled in only where used, so a material without them is unchanged.
    std::uint8_t maps = 0;
    auto operator<=>(const ShaderVariant&) const = default;
};

inline ShaderVariant shaderVariantOf(const TeachingMistakes& m, bool textured = false) {
    return {m.normalsByModelMatrixW1, m.specularWithoutFacingGuard, textured};
}

} // namespace shadelab::render
