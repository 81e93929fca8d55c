// SPDX-License-Identifier: MIT
#include "reference/BlendLayers.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "lighting/Evaluate.h"
#include "lighting/Parameters.h"
#include "reference/TextureSampling.h"
#include "scene/BlendOrder.h"

namespace shadelab::reference {
namespace {

using glm::dvec3;

// The covered part lets t of what is behind through, for a model that reads Strauss's t.
double transmittance(const lighting::Material& m) {
    return lighting::modelReads(m.model, "transparency")
               ? std::clamp(static_cast<double>(m.transparency), 0.0, 1.0)
               : 0.0;
}

// One fragment over the pixel, as glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA) does with the
// premultiplied output of alpha.glsl, in the 8-bit target: each layer is rounded, as the
// GPU's blend writes an RGBA8 value every time.
io::Rgba over(const io::Rgba& behind, const dvec3& shown, double a, double transmitted) {
    const dvec3 dst = dvec3(behind.r, behind.g, behind.b) / 255.0;
    const dvec3 result = a * shown + (1.0 - a * (1.0 - transmitted)) * dst;
    return quantise(glm::clamp(result, 0.0, 1.0));
}

// The blended layers so far at a pixel, as a key that changes wherever one starts or ends.
std::uint64_t addLayer(std::uint64_t key, std::size_t object) {
    return key * 1000003u + object + 1u;
}

} // namespace

double surfaceAlpha(const scene::SurfaceMaterial& surface, const glm::dvec2& uv) {
    double a = surface.params.opacity;
    if (surface.texture) {
        a *= sampleAlpha(surface.texture.texture->image, uv, surface.texture.sampling);
    }
    return std::clamp(a, 0.0, 1.0);
}

bool isCutOut(const scene::SurfaceMaterial& surface, const glm::dvec2& uv) {
    return surface.params.alphaMode == lighting::AlphaMode::Mask &&
           surfaceAlpha(surface, uv) < static_cast<double>(surface.params.alphaCutoff);
}

glm::dvec3 shownColor(const ShadedPixel& shaded, bool srgb) {
    // Emission joins the displayed colour (shaders/surface.frag, the maps section).
    const dvec3 shown = glm::clamp(glm::clamp(shaded.color, 0.0, 1.0) + shaded.emitted, 0.0, 1.0);
    return lighting::toDisplay(shown, srgb);
}

io::Rgba quantise(const glm::dvec3& c) {
    return io::Rgba{static_cast<std::uint8_t>(std::lround(255.0 * c.r)),
                    static_cast<std::uint8_t>(std::lround(255.0 * c.g)),
                    static_cast<std::uint8_t>(std::lround(255.0 * c.b)), 255};
}

void blendLayers(const BlendFrame& frame, ReferenceImage& out) {
    const int width = out.image.width(), height = out.image.height();
    out.layerKeys.assign(out.objectIds.size(), 0);
    for (const std::size_t o : scene::blendOrder(frame.scene, frame.models, frame.view)) {
        const scene::Object& object = frame.scene.objects[o];
        const scene::SurfaceMaterial& surface = frame.scene.surfaceOf(object);
        const glm::mat4& model = frame.models[o];
        const bool mirrored = glm::determinant(glm::mat3(model)) < 0.0f;
        const auto& verts = frame.worldVertices[o];
        const auto& indices = object.mesh->indices;
        std::vector<ScreenVertex> screen;
        screen.reserve(object.mesh->vertices.size());
        for (const geometry::Vertex& v : object.mesh->vertices) {
            screen.push_back(toWindow(frame.viewProjection * (model * glm::vec4(v.position, 1.0f)),
                                      width, height));
        }
        // Back faces first, then front faces (render/Transparency.h): front is the side whose
        // winding faces the eye, turned round by a mirroring matrix, as glFrontFace does.
        for (const bool frontPass : {false, true}) {
            for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
                const WorldVertex* v[3] = {&verts[indices[i]], &verts[indices[i + 1]],
                                           &verts[indices[i + 2]]};
                const dvec3 normal =
                    glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position);
                const bool front =
                    (glm::dot(normal, frame.ctx.eye - v[0]->position) > 0.0) != mirrored;
                if (front != frontPass) {
                    continue;
                }
                const auto take = [&](const Fragment& f) {
                    if (!(f.depth < frame.opaqueDepth[f.pixel])) {
                        return; // GL_LESS against the opaque picture; no depth is written
                    }
                    const glm::dvec2 uv = f.barycentric[0] * v[0]->uv +
                                          f.barycentric[1] * v[1]->uv + f.barycentric[2] * v[2]->uv;
                    const ShadedPixel shaded = shadePixel(frame.ctx, surface, v, f.barycentric);
                    const int x = static_cast<int>(f.pixel % static_cast<std::size_t>(width));
                    const int y = static_cast<int>(f.pixel / static_cast<std::size_t>(width));
                    out.image.set(x, y,
                                  over(out.image.at(x, y), shownColor(shaded, frame.srgb),
                                       surfaceAlpha(surface, uv), transmittance(surface.params)));
                    out.objectIds[f.pixel] = static_cast<int>(o);
                    out.layerKeys[f.pixel] = addLayer(out.layerKeys[f.pixel], o);
                };
                const ScreenVertex* s3[3] = {&screen[indices[i]], &screen[indices[i + 1]],
                                             &screen[indices[i + 2]]};
                if (s3[0]->inFront && s3[1]->inFront && s3[2]->inFront) {
                    rasterise(s3, width, height, take);
                } else {
                    castRays(frame.rayThrough,
                             WorldTriangle{v[0]->position, v[1]->position, v[2]->position},
                             frame.viewProjectionDouble, width, height, take);
                }
            }
        }
    }
}

} // namespace shadelab::reference
