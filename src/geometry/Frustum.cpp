// SPDX-License-Identifier: MIT
#include "geometry/Frustum.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "geometry/Meshes.h"

namespace shadelab::geometry {
namespace {

void addCap(MeshData& mesh, int slices, float y, float radius, bool facesUp) {
    const glm::vec3 normal(0.0f, facesUp ? 1.0f : -1.0f, 0.0f);
    // Seen from outside, the top cap has -z up on the screen and the bottom cap +z (the cube's
    // rule), so the image is upright either way.
    auto uvAt = [&](float x, float z) {
        return glm::vec2((x + 1.0f) * 0.5f, facesUp ? (1.0f - z) * 0.5f : (1.0f + z) * 0.5f);
    };
    const auto centre = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.push_back({{0.0f, y, 0.0f}, normal, {1, 0, 0}, uvAt(0.0f, 0.0f)});
    for (int slice = 0; slice < slices; ++slice) {
        const double phi = 2.0 * std::numbers::pi * slice / slices;
        const auto x = static_cast<float>(std::sin(phi)), z = static_cast<float>(std::cos(phi));
        mesh.vertices.push_back({{radius * x, y, radius * z}, normal, {1, 0, 0}, uvAt(x, z)});
    }
    for (int slice = 0; slice < slices; ++slice) {
        const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(slice);
        const std::uint32_t b = centre + 1 + static_cast<std::uint32_t>((slice + 1) % slices);
        // Angle grows from +z towards +x: counter-clockwise seen from +y.
        if (facesUp) {
            mesh.indices.insert(mesh.indices.end(), {centre, a, b});
        } else {
            mesh.indices.insert(mesh.indices.end(), {centre, b, a});
        }
    }
}

} // namespace

MeshData makeFrustum(const FrustumDesc& desc) {
    if (desc.slices < 3 || !(desc.topY > desc.bottomY) || !(desc.bottomRadius > 0.0f) ||
        desc.topRadius < 0.0f) {
        throw std::invalid_argument("a frustum needs slices >= 3, topY > bottomY, a positive "
                                    "bottom radius and a top radius >= 0");
    }
    MeshData mesh;
    const float height = desc.topY - desc.bottomY;
    // The outward normal of r(y) = linear is proportional to (sin phi, slope, cos phi), where
    // slope = (rBottom - rTop) / height: a narrowing tube leans its normals up.
    const float slope = (desc.bottomRadius - desc.topRadius) / height;
    auto sideVertex = [&](double phi, float radius, float y, float v) {
        const auto s = static_cast<float>(std::sin(phi)), c = static_cast<float>(std::cos(phi));
        Vertex vertex;
        vertex.position = {radius * s, y, radius * c};
        vertex.normal = glm::normalize(glm::vec3(s, slope, c));
        vertex.uv = {static_cast<float>(phi / (2.0 * std::numbers::pi)), v};
        return vertex;
    };
    const bool apex = desc.topRadius == 0.0f;
    for (int slice = 0; slice <= desc.slices; ++slice) { // the seam column is duplicated
        const double phi = 2.0 * std::numbers::pi * slice / desc.slices;
        mesh.vertices.push_back(sideVertex(phi, desc.bottomRadius, desc.bottomY, 0.0f));
        if (apex) {
            // One apex per slice, at the slice's middle angle, so its normal is that slice's.
            // (The seam column needs none: no slice starts there.)
            if (slice < desc.slices) {
                const double middle = 2.0 * std::numbers::pi * (slice + 0.5) / desc.slices;
                mesh.vertices.push_back(sideVertex(middle, 0.0f, desc.topY, 1.0f));
            }
        } else {
            mesh.vertices.push_back(sideVertex(phi, desc.topRadius, desc.topY, 1.0f));
        }
    }
    for (int slice = 0; slice < desc.slices; ++slice) {
        const auto a = static_cast<std::uint32_t>(2 * slice); // bottom, this angle
        const std::uint32_t b = a + 2, c = a + 3, d = a + 1;  // bottom next, top next, top
        if (apex) {
            mesh.indices.insert(mesh.indices.end(), {a, b, d}); // d is this slice's apex
        } else {
            mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
        }
    }
    if (desc.capBottom) {
        addCap(mesh, desc.slices, desc.bottomY, desc.bottomRadius, false);
    }
    if (desc.capTop && !apex) {
        addCap(mesh, desc.slices, desc.topY, desc.topRadius, true);
    }
    computeTangentsFromUvs(mesh);
    return mesh;
}

} // namespace shadelab::geometry
