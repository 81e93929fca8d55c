#include "render/Renderer.h"

#include "render/SurfaceMaps.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "gl/Capabilities.h"
#include "lighting/Evaluate.h"
#include "render/ClosedMeshes.h"
#include "render/DrawList.h"
#include "render/Lod.h"
#include "render/LodMeshes.h"
#include "render/SurfaceMaps.h"
#include "scene/Transform.h"

namespace shadelab::render {

Renderer::Renderer() : Renderer(embeddedShaderSources()) {}

Renderer::Renderer(std::unique_ptr<ShaderSources> sources) : programs_(std::move(sources)) {}

Renderer::CachedMesh& Renderer::cachedMesh(const std::shared_ptr<const geometry::MeshData>& mesh) {
    CachedMesh& cached = meshes_[mesh.get()];
    const bool wrongOffset = mistakes_.normalOffsetThreeBytes;
    if (!cached.gpu || cached.source.lock() != mesh ||
        cached.normalOffsetThreeBytes != wrongOffset) {
        cached = CachedMesh{};
        cached.gpu = std::make_unique<GpuMesh>(*mesh, wrongOffset);
        cached.source = mesh;
        cached.normalOffsetThreeBytes = wrongOffset;
        cached.bounds = boundingSphere(*mesh);
    }
    return cached;
}

const GpuMesh& Renderer::gpuMesh(const std::shared_ptr<const geometry::MeshData>& mesh,
                                 lighting::Shading shading) {
    CachedMesh& cached = cachedMesh(mesh);
    if (shading != lighting::Shading::Flat || gl::capabilities().geometryShaders) {
        return *cached.gpu;
    }
    if (!cached.faced) {
        cached.faced = std::make_unique<GpuMesh>(GpuMesh::faced(*mesh));
    }
    return *cached.faced;
}

const GpuMesh& Renderer::levelOfDetail(const scene::Object& object, const BoundingSphere& world,
                                       const scene::CameraState& camera, int viewportHeight) {
    CachedMesh& cached = cachedMesh(object.mesh);
    if (!cached.levelsBuilt) {
        // Built the first time the object is seen with LOD on: a render at full detail never
        // pays for them.
        cached.levels = coarserLevels(object.meshLabel);
        cached.levelsBuilt = true;
    }
    const int level =
        chooseLevel(projectedRadiusPixels(world, camera.eye, camera.projection, viewportHeight),
                    static_cast<int>(cached.levels.size()) + 1);
    const lighting::Shading shading = object.material.shading;
    if (level == 0) {
        return gpuMesh(object.mesh, shading);
    }
    const auto coarse = cached.levels[static_cast<std::size_t>(level - 1)];
    return gpuMesh(coarse, shading);
}

void Renderer::render(scene::Scene& scene, RenderTarget& target, double timeSeconds) {
    target.bind();
    scene.camera.setAspectRatio(target.aspectRatio());

    // Each model matrix once a frame, parents before children. Lights carried by objects
    // follow them first, so the shared buffer takes this frame's lights (nothing is uploaded
    // when none moved).
    const std::vector<glm::mat4> world = scene.worldMatrices(timeSeconds);
    scene.placeAttachedLights(world);
    // The shadow maps that need it, before the frame's own target is cleared (the pass
    // leaves the target bound as it found it). Nothing at all without a casting light.
    stats_ = FrameStats{};
    shadowsOn_ = options_.shadows &&
                 shadows_.update(scene, world, scene.camera.state(), programs_.sources(),
                                 [this](const std::shared_ptr<const geometry::MeshData>& mesh)
                                     -> const GpuMesh& { return gpuMesh(mesh); });
    stats_.shadowLayers = shadowsOn_ ? shadows_.layersDrawnLastUpdate() : 0;

    const bool srgb = scene.colorSpace == scene::ColorSpace::Srgb;
    // The clear colour goes through the same output transform as the shaded pixels.
    const glm::dvec3 clear = lighting::toDisplay(glm::dvec3(scene.background), srgb);
    glClearColor(static_cast<float>(clear.r), static_cast<float>(clear.g),
                 static_cast<float>(clear.b), 1.0f);
    if (mistakes_.depthTestDisabled) {
        glDisable(GL_DEPTH_TEST); // teaching path (a): the forgotten depth test
    } else {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    std::size_t uniformsBefore = 0;
    programs_.forEach([&](LightingProgram& p) { uniformsBefore += p.uniformUploads(); });
    const std::size_t buffersBefore = shared_.cameraUploads() + shared_.lightUploads();
    display_ = scene.display;

    // One upload per change for every program, before any of them draws.
    shared_.observe(scene.camera, scene.lights);
    shared_.bind();
    if (shadowsOn_) {
        shadows_.bind();
    }
    if (options_.naive) {
        drawNaive(scene, world, srgb);
    } else {
        drawSorted(scene, world, srgb, target.height());
    }
    std::size_t uniformsAfter = 0;
    programs_.forEach([&](LightingProgram& p) { uniformsAfter += p.uniformUploads(); });
    stats_.uniformUploads = uniformsAfter - uniformsBefore;
    stats_.bufferUploads = shared_.cameraUploads() + shared_.lightUploads() - buffersBefore;

    // Last, so the sky costs only the pixels that no object covered.
    if (scene.sky) {
        sky_.draw(programs_.sources(), *scene.sky, scene.camera.state(), srgb, skyAnchor_,
                  textures_);
    }
}

ShaderVariant Renderer::variant(const scene::Object& object, bool instanced) const {
    const bool textured = static_cast<bool>(object.texture);
    ShaderVariant v = instanced ? instancedVariant(textured) : shaderVariantOf(mistakes_, textured);
    v.shadows = shadowsOn_;
    v.maps = mapBitsOf(object); // render/SurfaceMaps.h: maps and emission
    return v;
}

void Renderer::setSurface(LightingProgram& program, const scene::Object& object, bool srgb) {
    program.setOutputSrgb(srgb);
    program.setDisplayTransform(display_);
    program.setMaterial(object.material);
    if (object.texture) {
        program.setTexture(textures_.surface(object.texture), object.texture.uvScale);
    }
    bindSurfaceMaps(program, textures_, object);
}

void Renderer::drawObject(LightingProgram& program, const scene::Object& object,
                          const glm::mat4& model, const GpuMesh& mesh, bool srgb) {
    setSurface(program, object, srgb);
    program.setModelMatrix(model);
    mesh.draw();
    ++stats_.drawCalls;
    stats_.triangles += static_cast<std::size_t>(mesh.indexCount()) / 3;
}

void Renderer::drawNaive(const scene::Scene& scene, const std::vector<glm::mat4>& world,
                         bool srgb) {
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const scene::Object& object = scene.objects[i];
        if (!object.mesh) {
            continue; // a group: it only carries its children
        }
        ++stats_.objects;
        LightingProgram& program =
            programs_.get(object.material.model, object.material.shading, variant(object, false));
        program.use();
        ++stats_.programSwitches;
        drawObject(program, object, world[i], gpuMesh(object.mesh, object.material.shading), srgb);
    }
}

void Renderer::drawSorted(const scene::Scene& scene, const std::vector<glm::mat4>& world, bool srgb,
                          int viewportHeight) {
    const scene::CameraState& camera = scene.camera.state();
    const ViewFrustum frustum(camera.projection * camera.view);
    bounds_.resize(scene.objects.size());
    MaterialIds materials;
    // With the depth test switched off (a pitfall), the back faces showing is the lesson.
    const bool cullFaces = options_.cullBackFaces && !mistakes_.depthTestDisabled;
    std::vector<DrawItem> items;
    items.reserve(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const scene::Object& object = scene.objects[i];
        if (!object.mesh) {
            continue;
        }
        ++stats_.objects;
        CachedBounds& bounds = bounds_[i];
        if (bounds.mesh != object.mesh.get() || bounds.model != world[i]) {
            bounds.mesh = object.mesh.get();
            bounds.model = world[i];
            bounds.world = transformSphere(cachedMesh(object.mesh).bounds, world[i]);
        }
        if (!frustum.intersects(bounds.world)) {
            ++stats_.culled;
            continue;
        }
        const bool textured = static_cast<bool>(object.texture);
        DrawItem item;
        item.program =
            &programs_.get(object.material.model, object.material.shading, variant(object, false));
        item.material = materials.of(object.material);
        item.texture = textured ? &textures_.surface(object.texture) : nullptr;
        item.mesh = options_.levelOfDetail
                        ? &levelOfDetail(object, bounds.world, camera, viewportHeight)
                        : &gpuMesh(object.mesh, object.material.shading);
        item.distance = glm::length(bounds.world.centre - camera.eye);
        // A mirroring transform turns the winding round, and from inside a closed solid its
        // back faces are what shows: both are drawn two-sided.
        item.cullBackFaces = cullFaces && item.distance > bounds.world.radius &&
                             glm::determinant(glm::mat3(world[i])) > 0.0f &&
                             isClosedMesh(object.meshLabel);
        item.object = i;
        items.push_back(item);
    }
    sortDrawItems(items);

    // The teaching paths keep one draw per object: the pitfalls figures show the course's code.
    const bool instancing = options_.instancing && !mistakes_.any();
    const LightingProgram* current = nullptr;
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW); // meshes wind counter-clockwise seen from outside
    bool culling = false;
    glDisable(GL_CULL_FACE);
    for (std::size_t first = 0; first < items.size();) {
        std::size_t end = first + 1; // one past the run of draws that can be one instanced draw
        while (instancing && end < items.size() &&
               drawTogether(items[first], items[end], scene.objects)) {
            ++end;
        }
        const DrawItem& item = items[first];
        const scene::Object& object = scene.objects[item.object];
        LightingProgram& program =
            end - first > 1 ? programs_.get(object.material.model, object.material.shading,
                                            variant(object, true))
                            : *item.program;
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
            drawInstanced(program, scene, items, first, end, world, srgb);
        } else {
            drawObject(program, object, world[item.object], *item.mesh, srgb);
        }
        first = end;
    }
}

void Renderer::drawInstanced(LightingProgram& program, const scene::Scene& scene,
                             const std::vector<DrawItem>& items, std::size_t first, std::size_t end,
                             const std::vector<glm::mat4>& world, bool srgb) {
    setSurface(program, scene.objects[items[first].object], srgb);
    instanceData_.clear();
    for (std::size_t i = first; i < end; ++i) {
        const glm::mat4& model = world[items[i].object];
        instanceData_.push_back({model, scene::normalMatrix(model)});
    }
    instances_.draw(*items[first].mesh, instanceData_);
    ++stats_.drawCalls;
    stats_.instanced += end - first;
    stats_.triangles +=
        static_cast<std::size_t>(items[first].mesh->indexCount()) / 3 * (end - first);
}

io::Image renderOffscreen(Renderer& renderer, scene::Scene& scene, scene::ImageSize size,
                          double timeSeconds, int samples) {
    FramebufferTarget target(size.width, size.height, samples);
    renderer.render(scene, target, timeSeconds);
    return target.readBack();
}

} // namespace shadelab::render
