// SPDX-License-Identifier: MIT
#pragma once
// The lecture's classic mistakes, reproduced on purpose for `shadelab pitfalls`.
//
// These are teaching paths only. Every flag defaults to false, nothing but the pitfalls
// figures sets one, and each names the exact mistake it puts in place.

#include <cstdint>

#include "lighting/Terms.h"
#include "render/GpuMesh.h"
#include "render/RendererOptions.h"
#include "render/ShadowLayout.h"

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
    // (n) Phong's and Blinn's sky reflection weighed by rs alone, as if the lobe reflected all
    //     of the sky: with rs = 1, the default, every material under a bright sky goes white.
    bool skyWeighedByRsAlone = false;

    bool operator==(const TeachingMistakes&) const = default;
    bool any() const {
        return depthTestDisabled || normalsByModelMatrixW1 || normalOffsetThreeBytes ||
               specularWithoutFacingGuard || skyWeighedByRsAlone;
    }
};

// What else, beside the model and the shading mode, changes a program's GLSL: the mistakes
// that live there, and whether the surface samples a texture. A key for the program library.
struct ShaderVariant {
    bool normalsByModelMatrixW1 = false;
    bool specularWithoutFacingGuard = false;
    bool skyWeighedByRsAlone = false;
    bool textured = false;
    // Model and normal matrices come per instance, from vertex attributes, not uniforms
    // (render/InstanceBuffer.h); not a teaching path, but it changes the GLSL all the same.
    bool instanced = false;
    // A light casts shadows: the SHADOWS variant reads the maps (shaders/shadows.glsl), compiled
    // for the scene's slots and filter (render/ShadowLayout.h). A scene without one never
    // compiles it, so it renders exactly as before shadows existed.
    ShadowLayout shadows;
    // Any mistake at all: the back of a surface is lit as its front, as the course's code
    // does, so each pitfall shows only its own mistake (docs/lighting.md, "Back faces").
    bool oneSided = false;
    // The material's maps and emission (render/SurfaceMaps.h, MapBit): each bound map and the
    // EMISSIVE sum are compiled in only where used, so a material without them is unchanged.
    std::uint8_t maps = 0;
    // The material's alphaMode (render/Transparency.h, alphaVariant): blend or mask compile
    // shaders/alpha.glsl; opaque (0) compiles exactly what it did before transparency.
    std::uint8_t alpha = 0;
    // The sky lights the scene (shaders/environment.glsl, render/EnvironmentMaps.h); a scene
    // without an environment light never compiles it.
    bool environment = false;
    // A term view (docs/lighting.md, "Term views"): which part of C the program draws. `all`
    // compiles exactly what it did before term views existed.
    lighting::Term term = lighting::Term::All;
    auto operator<=>(const ShaderVariant&) const = default;
};

inline ShaderVariant shaderVariantOf(const TeachingMistakes& m, bool textured = false) {
    return {.normalsByModelMatrixW1 = m.normalsByModelMatrixW1,
            .specularWithoutFacingGuard = m.specularWithoutFacingGuard,
            .skyWeighedByRsAlone = m.skyWeighedByRsAlone,
            .textured = textured,
            .shadows = {},
            .oneSided = m.any()};
}

// What one frame's draws do, decided once from the options and the mistakes. This is the one
// place that asks which teaching path is on: the renderer's main path reads these rules and
// has no `if` of its own about a mistake.
struct DrawRules {
    bool depthTest = true;     // off for (a)
    bool cullBackFaces = true; // off for (a) too: the back faces showing is the lesson
    // Off for any mistake: the pitfalls figures show the course's one draw per object.
    bool instancing = false;
    VertexLayout layout = VertexLayout::Correct; // (c)
    ShaderVariant variant;                       // (b) and (d), in the GLSL
};

inline DrawRules drawRules(const RendererOptions& options, const TeachingMistakes& m) {
    DrawRules rules;
    rules.depthTest = !m.depthTestDisabled;
    rules.cullBackFaces = options.cullBackFaces && !m.depthTestDisabled;
    rules.instancing = options.instancing && !m.any();
    rules.layout =
        m.normalOffsetThreeBytes ? VertexLayout::NormalOffsetThreeBytes : VertexLayout::Correct;
    rules.variant = shaderVariantOf(m);
    return rules;
}

} // namespace shadelab::render
