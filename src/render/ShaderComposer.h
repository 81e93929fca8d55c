// SPDX-License-Identifier: MIT
#pragma once
// Builds the GLSL of one program stage from a handful of files and #defines: every
// model x shading pair comes from the same few files, never from copies; so does the sky.

#include <string>
#include <vector>

#include "gl/Api.h"
#include "gl/Program.h"

#include "lighting/Material.h"
#include "render/ShaderSources.h"
#include "render/Teaching.h"
#include "scene/Texture.h"

namespace shadelab::render {

struct ComposedSource {
    std::string text;
    std::vector<std::string> sourceNames; // index K names the file of "#line 1 K"
};

// The stages a shading mode needs: flat adds a geometry stage.
std::vector<GLenum> stagesFor(lighting::Shading shading);

ComposedSource composeStage(const ShaderSources& sources, lighting::ModelId model,
                            lighting::Shading shading, GLenum stage, ShaderVariant variant = {});

} // namespace shadelab::render

namespace shadelab::render {

// The sky's two stages (sky.vert, and output.glsl + sky.frag) for one kind of sky.
ComposedSource composeSkyStage(const ShaderSources& sources, scene::Sky::Kind kind, GLenum stage);
// The environment maps' prefiltering (render/EnvironmentMaps.h): sky.vert, and
// environment-filter.frag for the specular maps or, with `irradiance`, the irradiance map.
ComposedSource composeEnvironmentFilterStage(const ShaderSources& sources, scene::Sky::Kind kind,
                                             bool irradiance, GLenum stage);

} // namespace shadelab::render

namespace shadelab::render {

// Compiles and links a vertex and a fragment stage composed above; `label` names the program
// in a link error.
gl::Program linkStages(const ComposedSource& vertex, const ComposedSource& fragment,
                       const std::string& label);

// The pick pass's two stages (pick.vert, pick.frag): object numbers, not colours.
ComposedSource composePickStage(const ShaderSources& sources, GLenum stage);
// The shadow pass's stages (shadow-depth.vert, shadow-depth.frag): depth only.
// mask: the variant for casters whose alphaMode is mask, which discards their cut-outs.
ComposedSource composeShadowDepthStage(const ShaderSources& sources, GLenum stage,
                                       bool mask = false);
// The viewer overlay's stages: pick.vert's positions, overlay.frag's flat colour.
ComposedSource composeOverlayStage(const ShaderSources& sources, GLenum stage);

} // namespace shadelab::render
