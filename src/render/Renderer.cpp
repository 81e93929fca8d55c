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

    for (const scene::Object& object : scene.objects) {
        LightingProgram& program = programs_.get(object.material.model, object.material.shading,
                                                 shaderVariantOf(mistakes_));
        program.observe(scene.camera, scene.lights);
        program.use();
        program.setOutputSrgb(srgb);
        program.setDisplayTransform(scene.display);
        program.setModelMatrix(object.transform.matrix(timeSeconds));
        program.setMaterial(object.material);
        gpuMesh(object.mesh).draw();
    }
}

io::Image renderOffscreen(Renderer& renderer, scene::Scene& scene, scene::ImageSize size,
                          double timeSeconds, int samples) {
    FramebufferTarget target(size.width, size.height, samples);
    renderer.render(scene, target, timeSeconds);
    return target.readBack();
}

} // namespace shadelab::render
