// Exact shadow rays (see ShadowRays.h).

#include "reference/ShadowRays.h"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace shadelab::reference {
namespace {

std::vector<WorldTriangle> casterTriangles(const scene::Scene& scene,
                                           const std::vector<glm::mat4>& models) {
    std::vector<WorldTriangle> triangles;
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const scene::Object& object = scene.objects[o];
        if (!object.mesh || !object.castsShadows) {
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
    : bvh_(casterTriangles(scene, models)) {}

bool ShadowRays::blockedTowards(const glm::dvec3& P, const glm::dvec3& position) const {
    const glm::dvec3 toLight = position - P;
    const double d = glm::length(toLight);
    if (d <= 0.0) {
        return false;
    }
    const double start = startOf(P);
    return bvh_.anyHit(P, toLight / d, start, d - start);
}

bool ShadowRays::blockedAlong(const glm::dvec3& P, const glm::dvec3& towardsLight) const {
    return bvh_.anyHit(P, glm::normalize(towardsLight), startOf(P),
                       std::numeric_limits<double>::infinity());
}

} // namespace shadelab::reference
