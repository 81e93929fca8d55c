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
#include "render/SurfaceMaps.h"
#include "render/Transparency.h"
#include "scene/BlendOrder.h"
#include "scene/Transform.h"

namespace shadelab::render {

Renderer::Renderer() : Renderer(embeddedShaderSources()) {}

Renderer::Renderer(std::unique_ptr<ShaderSources> sources) : programs_(std::move(sources)) {}

const GpuMesh& Renderer::levelOfDetail(const scene::Object& object, const BoundingSphere& world,
                                       int viewportHeight) {
    const auto& levels = meshes_->coarserLevels(object.mesh, object.meshLabel);
    const std::vector<float>& relative = meshes_->levelErrors(object.mesh, object.meshLabel);
    // The coarsest level whose measured distance from full detail projects under half a pixel
    // where the mesh is nearest the eye; the sphere carries the transform's largest scale.
    const float radiusPixels =
        nearestRadiusPixels(world, frame_.camera.eye, frame_.camera.projection, viewportHeight);
    float errorPixels[4] = {};
    const std::size_t count = std::min<std::size_t>(relative.size(), 4);
    for (std::size_t k = 0; k < count; ++k) {
        errorPixels[k] = relative[k] * radiusPixels;
    }
    const int level = chooseLevel(std::span<const float>(errorPixels, count));
    const auto& mesh = level == 0 ? object.mesh : levels[static_cast<std::size_t>(level - 1)];
    return meshes_->of(mesh, object.material.shading, rules_.layout);
}

// Whether a material of the scene needs the GGX-prefiltered sky (cook-torrance with GGX).
static bool needsGgx(const scene::Scene& scene) {
    const std::optional<lighting::ModelId> cookTorrance = lighting::findModel("cook-torrance");
    return std::any_of(scene.objects.begin(), scene.objects.end(), [&](const scene::Object& o) {
        return o.mesh && o.material.model == cookTorrance &&
               o.material.distribution == lighting::Distribution::Ggx;
    });
}

void Renderer::render(const scene::Scene& scene, RenderTarget& target, double timeSeconds) {
    // The sky's light: its maps are made once per sky (EnvironmentMaps), drawn into their own
    // framebuffer, so before the target is bound.
    environmentOn_ = scene.environmentLightOn();
    if (environmentOn_) {
        std::vector<EnvironmentLobe> exact;
        for (const scene::Object& object : scene.objects) {
            if (const auto lobe = EnvironmentMaps::exactLobeOf(object);
                lobe && std::find(exact.begin(), exact.end(), *lobe) == exact.end()) {
                exact.push_back(*lobe);
            }
        }
        environment_.prepare(programs_.sources(), *scene.sky, needsGgx(scene), exact, textures_);
        environmentIntensity_ = scene.environmentLight->intensity;
    }
    target.bind();
    rules_ = drawRules(options_, mistakes_);
    // Everything derived from the scene, once: the camera at this target's aspect ratio,
    // each model matrix (parents before children) and the lights that objects carry.
    frame_ = scene::frameOf(scene, target.aspectRatio(), timeSeconds);
    // The shadow maps that need it, before the frame's own target is cleared (the pass
    // leaves the target bound as it found it). Nothing at all without a casting light.
    stats_ = FrameStats{};
    shadowsOn_ = options_.shadows &&
                 shadows_.update(scene, frame_, programs_.sources(), *meshes_, textures_);
    stats_.shadowLayers = shadowsOn_ ? shadows_.layersDrawnLastUpdate() : 0;

    const bool srgb = scene.colorSpace == scene::ColorSpace::Srgb;
    // The clear colour goes through the same output transform as the shaded pixels.
    const glm::dvec3 clear = lighting::toDisplay(glm::dvec3(scene.background), srgb);
    glClearColor(static_cast<float>(clear.r), static_cast<float>(clear.g),
                 static_cast<float>(clear.b), 1.0f);
    if (rules_.depthTest) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    std::size_t uniformsBefore = 0;
    programs_.forEach([&](LightingProgram& p) { uniformsBefore += p.uniformUploads(); });
    const std::size_t buffersBefore = shared_.cameraUploads() + shared_.lightUploads();
    display_ = scene.display;

    // One upload per change for every program, before any of them draws.
    shared_.observe(scene.camera, scene.lights);
    shared_.bind(frame_);
    if (shadowsOn_) {
        shadows_.bind();
    }
    // Blended objects wait until the opaque ones and the sky are drawn (docs/lighting.md,
    // "Transparency"); without any, this is the frame it always was.
    std::vector<DrawItem> blended;
    if (environmentOn_) {
        gl::setSeamlessCubeMaps(true); // only around the draws that read the maps
    }
    if (options_.naive) {
        drawNaive(scene, srgb, blended);
    } else {
        std::vector<DrawItem> items = buildDrawList(scene, target.height());
        const auto firstBlended =
            std::stable_partition(items.begin(), items.end(), [&](const DrawItem& item) {
                return !scene::isBlended(scene.objects[item.object]);
            });
        blended.assign(firstBlended, items.end());
        items.erase(firstBlended, items.end());
        submit(items, scene, srgb);
    }
    if (environmentOn_) {
        gl::setSeamlessCubeMaps(false);
    }
    std::size_t uniformsAfter = 0;
    programs_.forEach([&](LightingProgram& p) { uniformsAfter += p.uniformUploads(); });
    stats_.uniformUploads = uniformsAfter - uniformsBefore;
    stats_.bufferUploads = shared_.cameraUploads() + shared_.lightUploads() - buffersBefore;

    // Last, so the sky costs only the pixels that no object covered.
    if (scene.sky) {
        sky_.draw(programs_.sources(), *scene.sky, frame_.camera, srgb, skyAnchor_, textures_);
    }
    if (!blended.empty()) {
        // Blended surfaces read the environment's maps too, with the same seamless filtering.
        gl::setSeamlessCubeMaps(environmentOn_);
        drawBlended(blended, scene, srgb);
        gl::setSeamlessCubeMaps(false);
    }
}

void Renderer::drawBlended(const std::vector<DrawItem>& blended, const scene::Scene& scene,
                           bool srgb) {
    // The order of scene/BlendOrder.h, which the CPU reference follows too; culled objects
    // simply have no item. One object at a time, never instanced: the order is the point.
    BlendedPassState state;
    for (const std::size_t index : scene::blendOrder(scene, frame_.world, frame_.camera.view)) {
        const auto item = std::find_if(blended.begin(), blended.end(),
                                       [&](const DrawItem& d) { return d.object == index; });
        if (item == blended.end()) {
            continue;
        }
        const scene::Object& object = scene.objects[index];
        const glm::mat4& model = frame_.world[index];
        const bool mirrored = glm::determinant(glm::mat3(model)) < 0.0f;
        LightingProgram& program = *item->program;
        program.use();
        ++stats_.programSwitches;
        state.drawBackFaces(mirrored);
        drawObject(program, object, model, *item->mesh, srgb);
        state.drawFrontFaces(mirrored);
        drawObject(program, object, model, *item->mesh, srgb);
    }
}

LightingProgram& Renderer::programFor(const scene::Object& object, bool instanced) {
    const bool textured = static_cast<bool>(object.texture);
    ShaderVariant variant = instanced ? instancedVariant(textured) : rules_.variant;
    variant.textured = textured;
    variant.shadows = shadowsOn_;
    variant.maps = mapBitsDrawn(object, options_.surfaceMaps); // render/SurfaceMaps.h
    variant.alpha = alphaVariantOf(object.material);           // render/Transparency.h
    variant.environment = environmentOn_;
    return programs_.get(object.material.model, object.material.shading, variant);
}

void Renderer::setSurface(LightingProgram& program, const scene::Object& object, bool srgb) {
    program.setOutputSrgb(srgb);
    program.setDisplayTransform(display_);
    program.setMaterial(object.material);
    if (object.texture) {
        program.setTexture(textures_.surface(object.texture), object.texture.uvScale);
    }
    bindSurfaceMaps(program, textures_, object, mapBitsDrawn(object, options_.surfaceMaps));
    if (environmentOn_) {
        const std::optional<EnvironmentLobe> exact = EnvironmentMaps::exactLobeOf(object);
        program.setEnvironment(environmentIntensity_,
                               exact ? &environment_.exactCube(*exact) : nullptr);
    }
}

void Renderer::drawObject(LightingProgram& program, const scene::Object& object,
                          const glm::mat4& model, const GpuMesh& mesh, bool srgb) {
    setSurface(program, object, srgb);
    program.setModelMatrix(model);
    mesh.draw();
    ++stats_.drawCalls;
    stats_.triangles += static_cast<std::size_t>(mesh.indexCount()) / 3;
}

void Renderer::drawNaive(const scene::Scene& scene, bool srgb, std::vector<DrawItem>& blended) {
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const scene::Object& object = scene.objects[i];
        if (!object.mesh) {
            continue; // a group: it only carries its children
        }
        ++stats_.objects;
        LightingProgram& program = programFor(object, false);
        if (scene::isBlended(object)) {
            DrawItem item;
            item.program = &program;
            item.mesh = &meshes_->of(object.mesh, object.material.shading, rules_.layout);
            item.object = i;
            blended.push_back(item);
            continue;
        }
        program.use();
        ++stats_.programSwitches;
        drawObject(program, object, frame_.world[i],
                   meshes_->of(object.mesh, object.material.shading, rules_.layout), srgb);
    }
}

std::vector<DrawItem> Renderer::buildDrawList(const scene::Scene& scene, int viewportHeight) {
    const ViewFrustum frustum(frame_.camera.projection * frame_.camera.view);
    bounds_.resize(scene.objects.size());
    MaterialIds materials;
    std::vector<DrawItem> items;
    items.reserve(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const scene::Object& object = scene.objects[i];
        if (!object.mesh) {
            continue;
        }
        ++stats_.objects;
        const glm::mat4& model = frame_.world[i];
        CachedBounds& bounds = bounds_[i];
        if (bounds.mesh != object.mesh.get() || bounds.model != model) {
            bounds.mesh = object.mesh.get();
            bounds.model = model;
            bounds.world = transformSphere(meshes_->bounds(object.mesh), model);
        }
        if (!frustum.intersects(bounds.world)) {
            ++stats_.culled;
            continue;
        }
        DrawItem item;
        item.program = &programFor(object, false);
        item.material = materials.of(object.material);
        item.texture = object.texture ? &textures_.surface(object.texture) : nullptr;
        item.mesh = options_.levelOfDetail
                        ? &levelOfDetail(object, bounds.world, viewportHeight)
                        : &meshes_->of(object.mesh, object.material.shading, rules_.layout);
        item.distance = glm::length(bounds.world.centre - frame_.camera.eye);
        // A mirroring transform turns the winding round, and from inside a closed solid its
        // back faces are what shows: both are drawn two-sided.
        item.cullBackFaces = rules_.cullBackFaces && item.distance > bounds.world.radius &&
                             glm::determinant(glm::mat3(model)) > 0.0f &&
                             isClosedMesh(object.meshLabel);
        item.object = i;
        items.push_back(item);
    }
    sortDrawItems(items);
    return items;
}

void Renderer::submit(const std::vector<DrawItem>& items, const scene::Scene& scene, bool srgb) {
    const LightingProgram* current = nullptr;
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW); // meshes wind counter-clockwise seen from outside
    bool culling = false;
    glDisable(GL_CULL_FACE);
    for (std::size_t first = 0; first < items.size();) {
        std::size_t end = first + 1; // one past the run of draws that can be one instanced draw
        while (rules_.instancing && end < items.size() &&
               drawTogether(items[first], items[end], scene.objects)) {
            ++end;
        }
        const DrawItem& item = items[first];
        const scene::Object& object = scene.objects[item.object];
        LightingProgram& program = end - first > 1 ? programFor(object, true) : *item.program;
        if (&program != current) {
            program.use();
            ++stats_.programSwitches;
            current = &program;
        }
        if (item.cullBackFaces != culling) {
            culling = item.cullBackFaces;
            culling ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE);
        }
        if (end - first > 1) {
            drawInstanced(program, scene, items, first, end, srgb);
        } else {
            drawObject(program, object, frame_.world[item.object], *item.mesh, srgb);
        }
        first = end;
    }
}

void Renderer::drawInstanced(LightingProgram& program, const scene::Scene& scene,
                             const std::vector<DrawItem>& items, std::size_t first, std::size_t end,
                             bool srgb) {
    setSurface(program, scene.objects[items[first].object], srgb);
    instanceData_.clear();
    for (std::size_t i = first; i < end; ++i) {
        const glm::mat4& model = frame_.world[items[i].object];
        instanceData_.push_back({model, scene::normalMatrix(model)});
    }
    instances_.draw(*items[first].mesh, instanceData_);
    ++stats_.drawCalls;
    stats_.instanced += end - first;
    stats_.triangles +=
        static_cast<std::size_t>(items[first].mesh->indexCount()) / 3 * (end - first);
}

io::Image renderOffscreen(Renderer& renderer, const scene::Scene& scene, scene::ImageSize size,
                          double timeSeconds, int samples) {
    FramebufferTarget target(size.width, size.height, samples);
    renderer.render(scene, target, timeSeconds);
    return target.readBack();
}

} // namespace shadelab::render
