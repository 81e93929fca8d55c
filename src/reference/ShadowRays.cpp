// SPDX-License-Identifier: MIT
// Exact shadow rays (see ShadowRays.h).

#include "reference/ShadowRays.h"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "reference/BlendLayers.h"

namespace shadelab::reference {
namespace {

bool isMasked(const scene::Scene& scene, const scene::Object& object) {
    return scene.materialOf(object).alphaMode == lighting::AlphaMode::Mask;
}

// The triangles of the casters that are not masks (`masked` false), or of those that are.
std::vector<WorldTriangle> casterTriangles(const scene::Scene& scene,
                                           const std::vector<glm::mat4>& models,
                                           bool masked = false) {
    std::vector<WorldTriangle> triangles;
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const scene::Object& object = scene.objects[o];
        if (!object.mesh || !object.castsShadows || isMasked(scene, object) != masked) {
            continue;
        }
        // The same double-precision world positions the reference shades at.
        const glm::dmat4 model(models[o]);
        std::vector<glm::dvec3> world;
        world.reserve(object.mesh->vertices.size());
        for (const geometry::Vertex& v : object.mesh->vertices) {
            world.emplace_back(model * glm::dvec4(glm::dvec3(v.position), 1.0));
        }
        const auto& indices = object.mesh->indices;
        for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
            triangles.push_back({world[indices[i]], world[indices[i + 1]], world[indices[i + 2]]});
        }
    }
    return triangles;
}

// The surface P lies on meets the ray at t = 0 (to rounding): only hits clearly beyond it
// count. Relative to the point's size, since its rounding is.
double startOf(const glm::dvec3& P) {
    return 1e-9 * (1.0 + std::abs(P.x) + std::abs(P.y) + std::abs(P.z));
}

} // namespace

ShadowRays::ShadowRays(const scene::Scene& scene, const std::vector<glm::mat4>& models)
    : bvh_(casterTriangles(scene, models)) {
    // The masks' triangles in the same order casterTriangles gives them, with their uvs.
    const std::vector<WorldTriangle> world = casterTriangles(scene, models, true);
    std::size_t next = 0;
    for (const scene::Object& object : scene.objects) {
        if (!object.mesh || !object.castsShadows || !isMasked(scene, object)) {
            continue;
        }
        const scene::SurfaceMaterial& surface = scene.surfaceOf(object);
        const glm::dvec2 scale(surface.texture.uvScale);
        const auto& indices = object.mesh->indices;
        const auto& vertices = object.mesh->vertices;
        for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
            masked_.push_back({world[next++],
                               {glm::dvec2(vertices[indices[i]].uv) * scale,
                                glm::dvec2(vertices[indices[i + 1]].uv) * scale,
                                glm::dvec2(vertices[indices[i + 2]].uv) * scale},
                               &surface});
        }
    }
}

bool ShadowRays::maskedHit(const glm::dvec3& P, const glm::dvec3& direction, double tMin,
                           double tMax) const {
    for (const MaskedTriangle& m : masked_) {
        double t = 0.0;
        glm::dvec3 b;
        if (intersectTriangle(P, direction, m.world, t, b) && t > tMin && t < tMax &&
            !isCutOut(*m.surface, b[0] * m.uv[0] + b[1] * m.uv[1] + b[2] * m.uv[2])) {
            return true;
        }
    }
    return false;
}

bool ShadowRays::blockedTowards(const glm::dvec3& P, const glm::dvec3& position) const {
    const glm::dvec3 toLight = position - P;
    const double d = glm::length(toLight);
    if (d <= 0.0) {
        return false;
    }
    const double start = startOf(P);
    return bvh_.anyHit(P, toLight / d, start, d - start) ||
           maskedHit(P, toLight / d, start, d - start);
}

bool ShadowRays::blockedAlong(const glm::dvec3& P, const glm::dvec3& towardsLight) const {
    const glm::dvec3 direction = glm::normalize(towardsLight);
    const double infinity = std::numeric_limits<double>::infinity();
    return bvh_.anyHit(P, direction, startOf(P), infinity) ||
           maskedHit(P, direction, startOf(P), infinity);
}

} // namespace shadelab::reference
