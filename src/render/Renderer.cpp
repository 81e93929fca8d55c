#include "render/Renderer.h"

#include "lighting/Evaluate.h"

namespace shadelab::render {

Renderer::Renderer() : Renderer(embeddedShaderSources()) {}

Renderer::Renderer(std::unique_ptr<ShaderSources> sources) : programs_(std::move(sources)) {}

const GpuMesh& Renderer::gpuMesh(const std::shared_ptr<const geometry::MeshData>& mesh) {
    CachedMesh& cached = meshes_[mesh.get()];
    const bool wrongOffset = mistakes_.normalOffsetThreeBytes;
    if (!cached.gpu || cached.source.lock() != mesh ||
        cached.normalOffsetThreeBytes != wrongOffset) {
        cached.gpu = std::make_unique<GpuMesh>(*mesh, wrongOffset);
        cached.source = mesh;
        cached.normalOffsetThreeBytes = wrongOffset;
    }
    return *cached.gpu;
}

void Renderer::render(scene::Scene& scene, RenderTarget& target, double timeSeconds) {
    target.bind();
    scene.camera.setAspectRatio(target.aspectRatio());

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

    // Each model matrix once a frame, parents before children.
    const std::vector<glm::mat4> world = scene.worldMatrices(timeSeconds);
    // Lights carried by objects follow them; nothing is uploaded when none moved.
    scene.placeAttachedLights(world);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const scene::Object& object = scene.objects[i];
        if (!object.mesh) {
            continue; // a group: it only carries its children
        }
        const bool textured = static_cast<bool>(object.texture);
        LightingProgram& program = programs_.get(object.material.model, object.material.shading,
                                                 shaderVariantOf(mistakes_, textured));
        program.observe(scene.camera, scene.lights);
        program.use();
        program.setOutputSrgb(srgb);
        program.setDisplayTransform(scene.display);
        program.setModelMatrix(world[i]);
        program.setMaterial(object.material);
        if (textured) {
            program.setTexture(textures_.surface(object.texture.texture), object.texture.uvScale);
        }
        gpuMesh(object.mesh).draw();
    }
    // Last, so the sky costs only the pixels that no object covered.
    if (scene.sky) {
        sky_.draw(programs_.sources(), *scene.sky, scene.camera.state(), srgb, skyAnchor_,
                  textures_);
    }
}

io::Image renderOffscreen(Renderer& renderer, scene::Scene& scene, scene::ImageSize size,
                          double timeSeconds, int samples) {
    FramebufferTarget target(size.width, size.height, samples);
    renderer.render(scene, target, timeSeconds);
    return target.readBack();
}

} // namespace shadelab::render
