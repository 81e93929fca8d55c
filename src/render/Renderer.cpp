// SPDX-License-Identifier: MIT
#include "render/Renderer.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "lighting/Evaluate.h"
#include "lighting/Registry.h"
#include "render/ClosedMeshes.h"
#include "render/DrawList.h"
#include "render/Lod.h"
#include "render/Pass.h"
#include "render/SurfaceMaps.h"
#include "render/Transparency.h"
#include "scene/BlendOrder.h"
#include "scene/Transform.h"

namespace shadelab::render {

Renderer::Renderer() : Renderer(embeddedShaderSources()) {}

Renderer::Renderer(std::unique_ptr<ShaderSources> sources) : programs_(std::move(sources)) {}

const GpuMesh& Renderer::levelOfDetail(const scene::Object& object, const BoundingSphere& world,
                                       const FrameContext& f, int viewportHeight) {
    const lighting::Shading shading = f.scene.materialOf(object).shading;
    const auto& levels = meshes_->coarserLevels(object.mesh, object.meshLabel);
    const std::vector<float>& relative = meshes_->levelErrors(object.mesh, object.meshLabel);
    // The coarsest level whose measured distance from full detail projects under half a pixel
    // where the mesh is nearest the eye; the sphere carries the transform's largest scale.
    const float radiusPixels =
        nearestRadiusPixels(world, f.frame.camera.eye, f.frame.camera.projection, viewportHeight);
    float errorPixels[4] = {};
    const std::size_t count = std::min<std::size_t>(relative.size(), 4);
    for (std::size_t k = 0; k < count; ++k) {
        errorPixels[k] = relative[k] * radiusPixels;
    }
    const int level = chooseLevel(std::span<const float>(errorPixels, count));
    const auto& mesh = level == 0 ? object.mesh : levels[static_cast<std::size_t>(level - 1)];
    return meshes_->of(mesh, shading, f.rules.layout);
}

// Whether a material of the scene needs the GGX-prefiltered sky (cook-torrance with GGX).
static bool needsGgx(const scene::Scene& scene) {
    const std::optional<lighting::ModelId> cookTorrance = lighting::findModel("cook-torrance");
    return std::any_of(scene.objects.begin(), scene.objects.end(), [&](const scene::Object& o) {
        const lighting::Material& m = scene.materialOf(o);
        return o.mesh && m.model == cookTorrance && m.distribution == lighting::Distribution::Ggx;
    });
}

// The opaque objects' state: the depth test unless the lesson turns it off, both faces until
// a draw item says its back faces can go, and seamless cube maps where the sky lights them.
static gl::RenderState opaqueState(const FrameContext& f) {
    gl::RenderState state;
    state.depthTest = f.rules.depthTest;
    state.seamlessCubeMaps = f.environment;
    return state;
}

void Renderer::render(const scene::Scene& scene, RenderTarget& target, double timeSeconds) {
    stats_ = FrameStats{};
    // Everything derived from the scene, once: the camera at this target's aspect ratio,
    // each model matrix (parents before children) and the lights that objects carry.
    frame_ = scene::frameOf(scene, target.aspectRatio(), timeSeconds);
    FrameContext f{.scene = scene,
                   .frame = frame_,
                   .rules = drawRules(options_, mistakes_),
                   .display = scene.display,
                   .srgb = scene.colorSpace == scene::ColorSpace::Srgb,
                   .shadows = false,
                   .shadowLayout = {},
                   .environment = scene.environmentLightOn(),
                   .stats = stats_};
    // The sky's light: its maps are made once per sky (EnvironmentMaps), each in a pass into
    // its own framebuffer, so before the frame's target is bound.
    if (f.environment) {
        std::vector<EnvironmentLobe> exact;
        for (const scene::Object& object : scene.objects) {
            if (const auto lobe = object.mesh ? exactLobeOf(scene.surfaceOf(object)) : std::nullopt;
                lobe && std::find(exact.begin(), exact.end(), *lobe) == exact.end()) {
                exact.push_back(*lobe);
            }
        }
        environment_.prepare(programs_.sources(), *scene.sky, needsGgx(scene), exact, textures_);
        f.environmentIntensity = scene.environmentLight->intensity;
    }
    // The shadow maps that need it, in passes of their own. Nothing at all without a casting
    // light.
    f.shadows = options_.shadows &&
                shadows_.update(scene, frame_, programs_.sources(), *meshes_, textures_);
    f.shadowLayout = f.shadows ? shadows_.layout() : ShadowLayout{};
    stats_.shadowed = f.shadows;
    stats_.shadowLayers = f.shadows ? shadows_.layersDrawnLastUpdate() : 0;

    std::size_t uniformsBefore = 0;
    programs_.forEach([&](LightingProgram& p) { uniformsBefore += p.uniformUploads(); });
    const std::size_t materialsBefore = materials_.uploads();
    const std::size_t buffersBefore = shared_.cameraUploads() + shared_.lightUploads();

    // One upload per change for every program, before any of them draws.
    shared_.observe(scene.camera, scene.lights);
    shared_.bind(frame_);
    if (f.shadows) {
        shadows_.bind();
    }
    // Blended objects wait until the opaque ones and the sky are drawn (docs/lighting.md,
    // "Transparency"); without any, this is the frame it always was.
    std::vector<DrawItem> blended;
    drawOpaque(target, f, blended);
    std::size_t uniformsAfter = 0;
    programs_.forEach([&](LightingProgram& p) { uniformsAfter += p.uniformUploads(); });
    // A material block upload is counted with the uniforms, as when each program had its own.
    stats_.materialUploads = materials_.uploads() - materialsBefore;
    stats_.uniformUploads = uniformsAfter - uniformsBefore + stats_.materialUploads;
    stats_.bufferUploads = shared_.cameraUploads() + shared_.lightUploads() - buffersBefore;

    // Last, so the sky costs only the pixels that no object covered.
    if (scene.sky) {
        drawSky(target, f);
    }
    if (!blended.empty()) {
        drawBlended(target, blended, f);
    }
}

void Renderer::drawOpaque(RenderTarget& target, const FrameContext& f,
                          std::vector<DrawItem>& blended) {
    // The clear colour goes through the same output transform as the shaded pixels.
    const glm::vec3 clear(lighting::toDisplay(glm::dvec3(f.scene.background), f.srgb));
    Pass pass([&target] { target.bind(); }, {.color = glm::vec4(clear, 1.0f), .depth = true},
              opaqueState(f), &f.stats.stateChanges);
    if (options_.naive) {
        drawNaive(f, blended);
        return;
    }
    std::vector<DrawItem> items = buildDrawList(f, target.height());
    const auto firstBlended =
        std::stable_partition(items.begin(), items.end(), [&](const DrawItem& item) {
            return !scene::isBlended(f.scene, f.scene.objects[item.object]);
        });
    blended.assign(firstBlended, items.end());
    items.erase(firstBlended, items.end());
    submit(items, f, pass);
}

void Renderer::drawSky(RenderTarget& target, const FrameContext& f) {
    Pass pass([&target] { target.bind(); }, {}, SkyPass::renderState(), &f.stats.stateChanges);
    sky_.draw(programs_.sources(), *f.scene.sky, f.frame.camera, f.srgb, skyAnchor_, textures_);
}

void Renderer::drawBlended(RenderTarget& target, const std::vector<DrawItem>& blended,
                           const FrameContext& f) {
    // Blended surfaces read the environment's maps too, with the same seamless filtering.
    const auto state = [&f](bool mirrored, bool backFaces) {
        return blendedState(f.rules.depthTest, f.environment, mirrored, backFaces);
    };
    Pass pass([&target] { target.bind(); }, {}, state(false, true), &f.stats.stateChanges);
    // The order of scene/BlendOrder.h, which the CPU reference follows too; culled objects
    // simply have no item. One object at a time, never instanced: the order is the point.
    for (const std::size_t index : scene::blendOrder(f.scene, f.frame.world, f.frame.camera.view)) {
        const auto item = std::find_if(blended.begin(), blended.end(),
                                       [&](const DrawItem& d) { return d.object == index; });
        if (item == blended.end()) {
            continue;
        }
        const scene::Object& object = f.scene.objects[index];
        const glm::mat4& model = f.frame.world[index];
        const bool mirrored = glm::determinant(glm::mat3(model)) < 0.0f;
        LightingProgram& program = *item->program;
        program.use();
        ++f.stats.programSwitches;
        pass.setState(state(mirrored, true));
        drawObject(program, object, model, *item->mesh, f);
        pass.setState(state(mirrored, false));
        drawObject(program, object, model, *item->mesh, f);
    }
}

std::optional<EnvironmentLobe> Renderer::exactLobeOf(const scene::SurfaceMaterial& surface) const {
    return options_.exactEnvironmentLobes ? EnvironmentMaps::exactLobeOf(surface) : std::nullopt;
}

LightingProgram& Renderer::programFor(const scene::Object& object, bool instanced,
                                      const FrameContext& f) {
    const scene::SurfaceMaterial& surface = f.scene.surfaceOf(object);
    const bool textured = static_cast<bool>(surface.texture);
    ShaderVariant variant = instanced ? instancedVariant(textured) : f.rules.variant;
    variant.textured = textured;
    variant.shadows = f.shadowLayout;
    variant.maps = mapBitsDrawn(surface, options_.surfaceMaps, f.scene.term); // SurfaceMaps.h
    variant.alpha = alphaVariantOf(surface.params); // render/Transparency.h
    variant.environment = f.environment;
    variant.term = f.scene.term; // docs/lighting.md, "Term views"
    return programs_.get(surface.params, variant);
}

void Renderer::setSurface(LightingProgram& program, const scene::Object& object,
                          const FrameContext& f) {
    program.setOutputSrgb(f.srgb);
    program.setDisplayTransform(f.display);
    const scene::SurfaceMaterial& surface = f.scene.surfaceOf(object);
    materials_.bind(f.scene.materials, object.material);
    program.setModelFileValues(surface.params, f.scene.materials.version(object.material));
    if (surface.texture) {
        program.setTexture(textures_.surface(surface.texture), surface.texture.uvScale);
    }
    bindSurfaceMaps(program, textures_, surface,
                    mapBitsDrawn(surface, options_.surfaceMaps, f.scene.term));
    if (f.environment) {
        const EnvironmentMaps::SpecularCube lobe =
            environment_.specularCubeOf(surface, exactLobeOf(surface));
        program.setEnvironment(f.environmentIntensity, *lobe.cube, lobe.exact);
    }
}

void Renderer::drawObject(LightingProgram& program, const scene::Object& object,
                          const glm::mat4& model, const GpuMesh& mesh, const FrameContext& f) {
    setSurface(program, object, f);
    program.setModelMatrix(model);
    mesh.draw();
    ++f.stats.drawCalls;
    f.stats.triangles += static_cast<std::size_t>(mesh.indexCount()) / 3;
}

void Renderer::drawNaive(const FrameContext& f, std::vector<DrawItem>& blended) {
    // Both faces of everything, as the opaque pass began: the naive way culls nothing.
    for (std::size_t i = 0; i < f.scene.objects.size(); ++i) {
        const scene::Object& object = f.scene.objects[i];
        if (!object.mesh) {
            continue; // a group: it only carries its children
        }
        ++f.stats.objects;
        LightingProgram& program = programFor(object, false, f);
        const GpuMesh& mesh =
            meshes_->of(object.mesh, f.scene.materialOf(object).shading, f.rules.layout);
        if (scene::isBlended(f.scene, object)) {
            DrawItem item;
            item.program = &program;
            item.mesh = &mesh;
            item.object = i;
            blended.push_back(item);
            continue;
        }
        program.use();
        ++f.stats.programSwitches;
        drawObject(program, object, f.frame.world[i], mesh, f);
    }
}

std::vector<DrawItem> Renderer::buildDrawList(const FrameContext& f, int viewportHeight) {
    const scene::CameraState& camera = f.frame.camera;
    const ViewFrustum frustum(camera.projection * camera.view);
    bounds_.resize(f.scene.objects.size());
    std::vector<DrawItem> items;
    items.reserve(f.scene.objects.size());
    for (std::size_t i = 0; i < f.scene.objects.size(); ++i) {
        const scene::Object& object = f.scene.objects[i];
        if (!object.mesh) {
            continue;
        }
        ++f.stats.objects;
        const glm::mat4& model = f.frame.world[i];
        CachedBounds& bounds = bounds_[i];
        if (bounds.mesh != object.mesh.get() || bounds.model != model) {
            bounds.mesh = object.mesh.get();
            bounds.model = model;
            bounds.world = transformSphere(meshes_->bounds(object.mesh), model);
        }
        if (!frustum.intersects(bounds.world)) {
            ++f.stats.culled;
            continue;
        }
        DrawItem item;
        item.program = &programFor(object, false, f);
        const scene::SurfaceMaterial& surface = f.scene.surfaceOf(object);
        item.material = object.material;
        item.texture = surface.texture ? &textures_.surface(surface.texture) : nullptr;
        item.mesh = options_.levelOfDetail
                        ? &levelOfDetail(object, bounds.world, f, viewportHeight)
                        : &meshes_->of(object.mesh, surface.params.shading, f.rules.layout);
        item.distance = glm::length(bounds.world.centre - camera.eye);
        item.farDistance = item.distance + bounds.world.radius;
        // A mirroring transform turns the winding round, and from inside a closed solid its
        // back faces are what shows: both are drawn two-sided.
        item.cullBackFaces = f.rules.cullBackFaces && item.distance > bounds.world.radius &&
                             glm::determinant(glm::mat3(model)) > 0.0f &&
                             isClosedMesh(object.meshLabel);
        item.object = i;
        items.push_back(item);
    }
    sortDrawItems(items);
    return items;
}

void Renderer::submit(const std::vector<DrawItem>& items, const FrameContext& f, Pass& pass) {
    const LightingProgram* current = nullptr;
    gl::RenderState state = pass.state();
    for (std::size_t first = 0; first < items.size();) {
        std::size_t end = first + 1; // one past the run of draws that can be one instanced draw
        while (f.rules.instancing && end < items.size() && drawTogether(items[first], items[end])) {
            ++end;
        }
        const DrawItem& item = items[first];
        const scene::Object& object = f.scene.objects[item.object];
        LightingProgram& program = end - first > 1 ? programFor(object, true, f) : *item.program;
        if (&program != current) {
            program.use();
            ++f.stats.programSwitches;
            current = &program;
        }
        state.cull = item.cullBackFaces ? gl::Cull::Back : gl::Cull::None;
        pass.setState(state);
        if (end - first > 1) {
            drawInstanced(program, items, first, end, f);
        } else {
            drawObject(program, object, f.frame.world[item.object], *item.mesh, f);
        }
        first = end;
    }
}

void Renderer::drawInstanced(LightingProgram& program, const std::vector<DrawItem>& items,
                             std::size_t first, std::size_t end, const FrameContext& f) {
    setSurface(program, f.scene.objects[items[first].object], f);
    instanceData_.clear();
    for (std::size_t i = first; i < end; ++i) {
        const glm::mat4& model = f.frame.world[items[i].object];
        instanceData_.push_back({model, scene::normalMatrix(model)});
    }
    instances_.draw(*items[first].mesh, instanceData_);
    ++f.stats.drawCalls;
    f.stats.instanced += end - first;
    f.stats.triangles +=
        static_cast<std::size_t>(items[first].mesh->indexCount()) / 3 * (end - first);
}

io::Image renderOffscreen(Renderer& renderer, const scene::Scene& scene, scene::ImageSize size,
                          double timeSeconds, int samples) {
    FramebufferTarget target(size.width, size.height, samples);
    renderer.render(scene, target, timeSeconds);
    return target.readBack();
}

} // namespace shadelab::render
