// SPDX-License-Identifier: MIT
#include "render/ShaderComposer.h"

#include <string_view>

#include "gl/Capabilities.h"
#include "gl/Shader.h"
#include "lighting/Environment.h"
#include "lighting/Registry.h"
#include "render/AttributeLocations.h"
#include "render/MaterialBlock.h"
#include "render/ModelFileInline.h"
#include "render/ModelFileProgram.h"
#include "render/StageInterface.h"
#include "render/SurfaceMaps.h"
#include "render/Transparency.h"
#include "render/UniformBlocks.h"

namespace shadelab::render {

// Without a geometry stage (WebGL2), flat shading is computed in the vertex stage from meshes
// whose vertices each carry their face (render/FacedMesh.h).
static bool flatByFaceVertices(lighting::Shading shading) {
    return shading == lighting::Shading::Flat && !gl::capabilities().geometryShaders;
}

std::vector<GLenum> stagesFor(lighting::Shading shading) {
    if (shading == lighting::Shading::Flat && !flatByFaceVertices(shading)) {
        return {GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER};
    }
    return {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER};
}

static std::string_view stageFile(GLenum stage) {
    switch (stage) {
    case GL_VERTEX_SHADER:
        return "surface.vert";
    case GL_GEOMETRY_SHADER:
        return "flat.geom";
    default:
        return "surface.frag";
    }
}

static std::string_view shadingDefine(lighting::Shading shading) {
    switch (shading) {
    case lighting::Shading::Flat:
        return "SHADING_FLAT";
    case lighting::Shading::Gouraud:
        return "SHADING_GOURAUD";
    case lighting::Shading::Phong:
        return "SHADING_PHONG";
    }
    return "SHADING_PHONG";
}

// Appends one file, numbered so that a driver's "0:LINE" names it (see below).
static void appendFile(ComposedSource& out, const ShaderSources& sources, std::string_view file) {
    // Mesa ignores the source-string number of #line, so the file index is also carried in
    // the line number itself: file K starts at line K * lineBlock + 1.
    const std::size_t index = out.sourceNames.size();
    out.text +=
        "#line " + std::to_string(index * gl::lineBlock + 1) + " " + std::to_string(index) + "\n";
    out.text += sources.read(file);
    out.text += "\n";
    out.sourceNames.push_back(sources.label(file));
}

// Appends text the program writes itself (the material block), numbered like a file.
static void appendGenerated(ComposedSource& out, std::string label, const std::string& text) {
    const std::size_t index = out.sourceNames.size();
    out.text +=
        "#line " + std::to_string(index * gl::lineBlock + 1) + " " + std::to_string(index) + "\n";
    out.text += text;
    out.sourceNames.push_back(std::move(label));
}

// REFLECT and AMBIENT name a built-in model's functions in shaders/models.glsl.
static std::string builtinModelDefines(const lighting::ModelInfo& info) {
    return "#define REFLECT " + std::string(info.glslFunction) + "\n" + "#define AMBIENT " +
           std::string(info.glslAmbient) + "\n" + "#define MODEL_USES_LIGHTS " +
           (info.usesLights ? "1" : "0") + "\n";
}

ComposedSource composeStage(const ShaderSources& sources, lighting::ModelId model,
                            lighting::Shading shading, GLenum stage, ShaderVariant variant,
                            const lighting::ModelFile* file) {
    const lighting::ModelInfo& info = lighting::model(model);
    ComposedSource out;
    // GLSL 3.30 core runs on every desktop context we create (4.5 core or the 3.3 fallback);
    // the browser gets GLSL ES 3.00 (gl/Capabilities.h).
    out.text = std::string(gl::capabilities().glslHeader);
    out.text += "#define " + std::string(shadingDefine(shading)) + "\n";
    out.text += "#define ATTRIB_POSITION " + std::to_string(attribute::position) + "\n";
    out.text += "#define ATTRIB_NORMAL " + std::to_string(attribute::normal) + "\n";
    out.text += "#define ATTRIB_TANGENT " + std::to_string(attribute::tangent) + "\n";
    out.text += "#define ATTRIB_UV " + std::to_string(attribute::uv) + "\n";
    out.text += file != nullptr ? modelFileDefines() : builtinModelDefines(info);
    out.text += glslLightDefines();
    if (flatByFaceVertices(shading)) {
        out.text += "#define FLAT_FACE_VERTICES\n";
        out.text += "#define ATTRIB_FACE_CENTRE " + std::to_string(attribute::faceCentre) + "\n";
    }
    if (variant.textured) {
        out.text += "#define TEXTURED\n";
    }
    out.text += lighting::termDefines(variant.term); // shaders/models.glsl; none for `all`
    // Maps and emission (render/SurfaceMaps.h); nothing at all for a material without them.
    out.text += mapDefines(variant.maps, model, shading, variant.textured);
    out.text += alphaDefines(variant.alpha, model); // render/Transparency.h; none when opaque
    const bool lightingMaps = shading == lighting::Shading::Phong &&
                              (variant.maps & mapBit::lighting) != 0 && stage == GL_FRAGMENT_SHADER;
    if (variant.instanced) {
        out.text += "#define INSTANCED\n";
        out.text +=
            "#define ATTRIB_INSTANCE_MODEL " + std::to_string(attribute::instanceModel) + "\n";
        out.text += "#define ATTRIB_INSTANCE_NORMAL_MATRIX " +
                    std::to_string(attribute::instanceNormalMatrix) + "\n";
    }
    if (variant.shadows.any()) {
        out.text += "#define SHADOWS\n" + shadowLayoutDefines(variant.shadows);
    }
    // The sky's light has a rule per built-in model only (docs/model-files.md).
    const bool environment = variant.environment && info.usesLights && file == nullptr;
    if (environment) {
        const lighting::EnvironmentRule& rule = lighting::environmentRule(model);
        out.text += "#define ENVIRONMENT_LIGHT\n#define ENVIRONMENT " +
                    std::string(rule.glslFunction) + "\n";
        out.text +=
            std::string("#define ENVIRONMENT_SPECULAR ") + (rule.specular ? "1" : "0") + "\n";
    }
    // Teaching paths (render/Teaching.h); never set outside `shadelab pitfalls`.
    if (variant.normalsByModelMatrixW1) {
        out.text += "#define TEACHING_NORMALS_BY_MODEL_MATRIX_W1\n";
    }
    if (variant.skyWeighedByRsAlone) {
        out.text += "#define TEACHING_SKY_BY_RS_ALONE\n";
    }
    if (variant.specularWithoutFacingGuard) {
        out.text += "#define TEACHING_NO_FACING_GUARD\n";
    }
    if (variant.oneSided) {
        out.text += "#define TEACHING_ONE_SIDED\n";
    }
    out.sourceNames.push_back("<defines for " + (file ? file->fileName : std::string(info.name)) +
                              "/" + std::string(lighting::shadingName(shading)) + ">");
    appendGenerated(out, "<MaterialBlock from lighting/Parameters.cpp>", materialBlockGlsl());
    for (std::string_view name :
         {std::string_view("models.glsl"), std::string_view("output.glsl"),
          std::string_view("environment.glsl"), std::string_view("lighting.glsl"),
          std::string_view("shadows.glsl"), std::string_view("maps.glsl"),
          std::string_view("alpha.glsl")}) {
        if ((name == "environment.glsl" && !environment) ||
            (name == "shadows.glsl" && !variant.shadows.any()) ||
            (name == "maps.glsl" && !lightingMaps) ||
            (name == "alpha.glsl" &&
             (variant.alpha == alphaVariant::opaque || stage != GL_FRAGMENT_SHADER))) {
            continue;
        }
        appendFile(out, sources, name);
        if (name == "models.glsl" && file != nullptr) {
            appendGenerated(out, "<the adapter of " + file->fileName + ">", modelFileAdapterGlsl());
            if (!gl::capabilities().separateShaderUnits) {
                // One shader per stage (GLSL ES): the file's unit in the stage itself.
                out.text += inlinedModelFileUnit(*file);
            }
        }
    }
    // The stage's ins and outs, from the one declaration of them (render/StageInterface.h).
    const InterfaceKey key{.shading = shading,
                           .geometryStage = stagesFor(shading).size() == 3,
                           .textured = variant.textured,
                           .shadows = variant.shadows.any(),
                           .surfaceUvs = needsSurfaceUvs(variant.maps, shading, variant.textured)};
    appendGenerated(out, "<stage interface from render/StageInterface.cpp>",
                    stageInterfaceGlsl(stage, key));
    appendFile(out, sources, stageFile(stage));
    return out;
}

static std::string skyDefine(scene::Sky::Kind kind) {
    switch (kind) {
    case scene::Sky::Kind::Gradient:
        return "#define SKY_GRADIENT\n";
    case scene::Sky::Kind::Cubemap:
        return "#define SKY_CUBEMAP\n";
    case scene::Sky::Kind::Dome:
        return "#define SKY_DOME\n";
    }
    return "#define SKY_GRADIENT\n";
}

ComposedSource composeSkyStage(const ShaderSources& sources, scene::Sky::Kind kind, GLenum stage) {
    ComposedSource out;
    out.text = std::string(gl::capabilities().glslHeader) + skyDefine(kind);
    out.sourceNames.push_back("<defines for the sky>");
    if (stage == GL_FRAGMENT_SHADER) {
        appendFile(out, sources, "output.glsl");
    }
    appendFile(out, sources, stage == GL_VERTEX_SHADER ? "sky.vert" : "sky.frag");
    return out;
}

ComposedSource composeEnvironmentFilterStage(const ShaderSources& sources, scene::Sky::Kind kind,
                                             bool irradiance, GLenum stage) {
    if (stage == GL_VERTEX_SHADER) {
        return composeSkyStage(sources, kind, stage); // the same full-screen triangle
    }
    ComposedSource out;
    out.text = std::string(gl::capabilities().glslHeader) + skyDefine(kind) +
               (irradiance ? "#define FILTER_IRRADIANCE\n" : "#define FILTER_SPECULAR\n");
    out.sourceNames.push_back("<defines for the environment maps>");
    appendFile(out, sources, "environment-filter.frag");
    return out;
}

gl::Program linkStages(const ComposedSource& vertex, const ComposedSource& fragment,
                       const std::string& label) {
    const gl::Shader vs(GL_VERTEX_SHADER, vertex.text, vertex.sourceNames);
    const gl::Shader fs(GL_FRAGMENT_SHADER, fragment.text, fragment.sourceNames);
    return gl::Program({&vs, &fs}, label);
}

// A pass that reads positions only: its vertex or fragment file after the one #define.
static ComposedSource composePositionsStage(const ShaderSources& sources, GLenum stage,
                                            const std::string& purpose, std::string_view vertexFile,
                                            std::string_view fragmentFile) {
    ComposedSource out;
    out.text = std::string(gl::capabilities().glslHeader) + "#define ATTRIB_POSITION " +
               std::to_string(attribute::position) + "\n";
    out.sourceNames.push_back("<defines for " + purpose + ">");
    appendFile(out, sources, stage == GL_VERTEX_SHADER ? vertexFile : fragmentFile);
    return out;
}

ComposedSource composePickStage(const ShaderSources& sources, GLenum stage) {
    return composePositionsStage(sources, stage, "picking", "pick.vert", "pick.frag");
}

ComposedSource composeShadowDepthStage(const ShaderSources& sources, GLenum stage, bool mask) {
    if (!mask) {
        return composePositionsStage(sources, stage, "the shadow pass", "shadow-depth.vert",
                                     "shadow-depth.frag");
    }
    // A masked caster's cut-out (docs/lighting.md, "Transparency"): its uvs and texture too.
    ComposedSource out;
    out.text = std::string(gl::capabilities().glslHeader) + "#define SHADOW_MASK\n" +
               "#define ATTRIB_POSITION " + std::to_string(attribute::position) + "\n" +
               "#define ATTRIB_UV " + std::to_string(attribute::uv) + "\n";
    out.sourceNames.push_back("<defines for the shadow pass of masks>");
    appendFile(out, sources, stage == GL_VERTEX_SHADER ? "shadow-depth.vert" : "shadow-depth.frag");
    return out;
}

ComposedSource composeOverlayStage(const ShaderSources& sources, GLenum stage) {
    if (stage == GL_VERTEX_SHADER) {
        return composePickStage(sources, stage);
    }
    ComposedSource out;
    out.text = std::string(gl::capabilities().glslHeader);
    out.sourceNames.push_back("<defines for the overlay>");
    appendFile(out, sources, "overlay.frag");
    return out;
}

} // namespace shadelab::render
