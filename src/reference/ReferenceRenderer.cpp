// SPDX-License-Identifier: MIT
#include "reference/ReferenceRenderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "lighting/Evaluate.h"
#include "reference/BlendLayers.h"
#include "reference/EnvironmentIntegrals.h"
#include "reference/Rasteriser.h"
#include "reference/ReferenceShading.h"
#include "reference/ShadowRays.h"
#include "reference/TextureSampling.h"
#include "reference/TriangleBvh.h"
#include "scene/BlendOrder.h"
#include "scene/Transform.h"

namespace shadelab::reference {
namespace {

using glm::dvec3;

struct PixelHit {
    double t = std::numeric_limits<double>::infinity(); // window depth of the nearest hit
    int object = -1;
    std::size_t triangle = 0; // index of the first of its three indices
    dvec3 barycentric{0.0};
    // Pixels from the centre to the nearest edge of its triangle, where the GPU may have
    // clipped that triangle; infinite otherwise.
    double edgeDistance = std::numeric_limits<double>::infinity();
};

// Every pixel within shadowBandPixels (Chebyshev distance) of a pixel on which another set of
// lights is blocked: there a filtered shadow map may legitimately differ from the exact rule.
void markShadowBoundaries(ReferenceImage& out) {
    const int width = out.image.width(), height = out.image.height();
    const auto at = [width](int x, int y) { return static_cast<std::size_t>(y * width + x); };
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::uint8_t mask = out.shadowed[at(x, y)];
            if (x + 1 < width && out.shadowed[at(x + 1, y)] == mask &&
                (y + 1 == height || out.shadowed[at(x, y + 1)] == mask)) {
                continue; // no boundary between this pixel and its right or lower neighbour
            }
            for (int dy = -shadowBandPixels; dy <= shadowBandPixels + 1; ++dy) {
                for (int dx = -shadowBandPixels; dx <= shadowBandPixels + 1; ++dx) {
                    const int px = x + dx, py = y + dy;
                    if (px >= 0 && py >= 0 && px < width && py < height) {
                        out.nearShadowBoundary[at(px, py)] = true;
                    }
                }
            }
        }
    }
}

} // namespace

ReferenceImage renderReference(const scene::Scene& scene, scene::ImageSize size,
                               double timeSeconds) {
    return renderReference(scene, size, timeSeconds, ReferenceMistake{});
}

ReferenceImage renderReference(const scene::Scene& scene, scene::ImageSize size, double timeSeconds,
                               const ReferenceMistake& mistake) {
    const int width = size.width, height = size.height;
    const scene::CameraState camera =
        scene::computeCameraState(scene.camera.desc(), size.aspectRatio());
    const glm::dmat4 viewProjection = glm::dmat4(camera.projection) * glm::dmat4(camera.view);
    const glm::dmat4 inverseViewProjection = glm::inverse(viewProjection);
    // Each object's model matrix at time t, once: shading, lights and visibility all use it.
    const std::vector<glm::mat4> models = scene.worldMatrices(timeSeconds);
    // Exact shadow rays, only where a light casts shadows: otherwise the old rule, exactly.
    const std::optional<ShadowRays> shadows =
        scene.castsShadows() ? std::optional<ShadowRays>(std::in_place, scene, models)
                             : std::nullopt;
    const std::optional<EnvironmentIntegrals> environment =
        scene.environmentLightOn()
            ? std::optional<EnvironmentIntegrals>(std::in_place, *scene.sky,
                                                  scene.environmentLight->intensity)
            : std::nullopt;
    const LightingContext ctx{placeLights(scene, models),
                              dvec3(camera.eye),
                              dvec3(scene.lights.ambient()),
                              shadows ? &*shadows : nullptr,
                              environment ? &*environment : nullptr,
                              mistake,
                              scene.term};
    const bool srgb = scene.colorSpace == scene::ColorSpace::Srgb;

    // Rays through pixel centres; row 0 is the top of the image.
    auto rayThrough = [&](double px, double py) {
        const double ndcX = 2.0 * px / width - 1.0;
        const double ndcY = 1.0 - 2.0 * py / height;
        const glm::dvec4 nearPoint = inverseViewProjection * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
        const glm::dvec4 farPoint = inverseViewProjection * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
        const dvec3 a = dvec3(nearPoint) / nearPoint.w, b = dvec3(farPoint) / farPoint.w;
        return PixelRay{a, glm::normalize(b - a)};
    };

    // Every object's vertices in world space, as the vertex stage computes them.
    std::vector<std::vector<WorldVertex>> worldVertices(scene.objects.size());
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const scene::Object& object = scene.objects[o];
        if (!object.mesh) {
            continue; // a group draws nothing
        }
        const glm::dmat4 model(models[o]);
        const glm::dmat3 normalMatrix(scene::normalMatrix(models[o]));
        const glm::dvec2 uvScale(scene.surfaceOf(object).texture.uvScale);
        for (const geometry::Vertex& v : object.mesh->vertices) {
            worldVertices[o].push_back({dvec3(model * glm::dvec4(dvec3(v.position), 1.0)),
                                        glm::normalize(normalMatrix * dvec3(v.normal)),
                                        glm::dmat3(model) * dvec3(v.tangent),
                                        glm::dvec2(v.uv) * uvScale});
        }
    }

    // Visibility of the opaque and masked objects (reference/Rasteriser.h: coverage decided
    // in window space, the way GL decides it). Blended ones are composed after shading.
    const glm::mat4 viewProjectionF = camera.projection * camera.view;
    std::vector<PixelHit> hits(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    bool anyBlended = false;
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const scene::Object& object = scene.objects[o];
        if (!object.mesh || scene::isBlended(scene, object)) {
            anyBlended = anyBlended || scene::isBlended(scene, object);
            continue;
        }
        const glm::mat4& model = models[o];
        std::vector<ScreenVertex> screen;
        screen.reserve(object.mesh->vertices.size());
        for (const geometry::Vertex& v : object.mesh->vertices) {
            screen.push_back(
                toWindow(viewProjectionF * (model * glm::vec4(v.position, 1.0f)), width, height));
        }
        const auto& indices = object.mesh->indices;
        const auto& verts = worldVertices[o];
        const scene::SurfaceMaterial& surface = scene.surfaceOf(object);
        const bool masked = surface.params.alphaMode == lighting::AlphaMode::Mask;
        for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
            const auto take = [&](const Fragment& f) {
                PixelHit& hit = hits[f.pixel];
                if (!(f.depth < hit.t)) {
                    return; // GL_LESS: the first of two equal depths stays
                }
                if (masked) {
                    const dvec3& b = f.barycentric;
                    const glm::dvec2 uv = b[0] * verts[indices[i]].uv +
                                          b[1] * verts[indices[i + 1]].uv +
                                          b[2] * verts[indices[i + 2]].uv;
                    if (isCutOut(surface, uv)) {
                        return; // discarded: neither colour nor depth is written
                    }
                }
                hit = {f.depth, static_cast<int>(o), i, f.barycentric, f.edgeDistance};
            };
            const ScreenVertex* s3[3] = {&screen[indices[i]], &screen[indices[i + 1]],
                                         &screen[indices[i + 2]]};
            if (s3[0]->inFront && s3[1]->inFront && s3[2]->inFront) {
                rasterise(s3, width, height, take);
            } else {
                // A triangle reaching behind the eye would need clipping; test its rays instead.
                castRays(rayThrough,
                         WorldTriangle{verts[indices[i]].position, verts[indices[i + 1]].position,
                                       verts[indices[i + 2]].position},
                         viewProjection, width, height, take);
            }
        }
    }

    // Shading, once per pixel for Phong; per vertex or per face for the others.
    ReferenceImage out{io::Image(width, height),
                       std::vector<int>(hits.size(), -1),
                       std::vector<bool>(hits.size(), false),
                       std::vector<std::uint8_t>(hits.size(), 0),
                       std::vector<bool>(hits.size(), false),
                       {}};
    const dvec3 background = lighting::toDisplay(dvec3(scene.background), srgb);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const PixelHit& hit = hits[static_cast<std::size_t>(y * width + x)];
            if (hit.object < 0) {
                if (scene.sky) {
                    const dvec3 d = rayThrough(x + 0.5, y + 0.5).direction;
                    out.image.set(x, y,
                                  quantise(lighting::toDisplay(skyColor(*scene.sky, d), srgb)));
                } else {
                    out.image.set(x, y, quantise(background));
                }
                continue;
            }
            const scene::Object& object = scene.objects[static_cast<std::size_t>(hit.object)];
            const auto& indices = object.mesh->indices;
            const auto& verts = worldVertices[static_cast<std::size_t>(hit.object)];
            const WorldVertex* v[3] = {&verts[indices[hit.triangle]],
                                       &verts[indices[hit.triangle + 1]],
                                       &verts[indices[hit.triangle + 2]]};
            const dvec3& b = hit.barycentric;
            const ShadedPixel shaded = shadePixel(ctx, scene.surfaceOf(object), v, b);
            out.image.set(x, y, quantise(shownColor(shaded, srgb)));
            out.shadowed[static_cast<std::size_t>(y * width + x)] = shaded.blocked;
            out.objectIds[static_cast<std::size_t>(y * width + x)] = hit.object;
            // In flat shading the colour jumps across every edge. A centre this close to the
            // edge of a clipped triangle is owned by whichever triangle the GPU's float
            // clipping and 1/256-pixel snapping favour, which no reference predicts exactly,
            // so it is not compared.
            out.edgeAmbiguous[static_cast<std::size_t>(y * width + x)] =
                scene.materialOf(object).shading == lighting::Shading::Flat &&
                hit.edgeDistance < flatEdgeMargin;
        }
    }
    if (anyBlended) {
        std::vector<double> opaqueDepth(hits.size());
        std::transform(hits.begin(), hits.end(), opaqueDepth.begin(),
                       [](const PixelHit& hit) { return hit.t; });
        blendLayers({scene, models, worldVertices, ctx, camera.view, viewProjectionF,
                     viewProjection, rayThrough, opaqueDepth, srgb},
                    out);
    }
    markShadowBoundaries(out);
    return out;
}

} // namespace shadelab::reference
