// SPDX-License-Identifier: MIT
#include "reference/MapShading.h"

#include <glm/geometric.hpp>

#include "lighting/Evaluate.h"
#include "lighting/Maps.h"
#include "reference/TextureSampling.h"

namespace shadelab::reference {
namespace {

using glm::dvec3;

// +1 where the triangle's uvs wind the way its normal says (u, v, N right-handed), -1 where
// they are mirrored: the sign the GPU takes from screen-space derivatives. Degenerate uvs: +1.
double uvHandedness(const WorldVertex* const v[3], const dvec3& N) {
    const dvec3 e1 = v[1]->position - v[0]->position, e2 = v[2]->position - v[0]->position;
    const glm::dvec2 d1 = v[1]->uv - v[0]->uv, d2 = v[2]->uv - v[0]->uv;
    const double uvWinding = d1.x * d2.y - d1.y * d2.x;
    return uvWinding * glm::dot(glm::cross(e1, e2), N) >= 0.0 ? 1.0 : -1.0;
}

} // namespace

bool hasLightingMaps(const scene::SurfaceMaterial& surface) {
    const scene::SurfaceMaps& m = surface.maps;
    return surface.params.shading == lighting::Shading::Phong &&
           (m.normal || m.specular || m.roughness || m.occlusion);
}

MappedPoint applyLightingMaps(const scene::SurfaceMaterial& surface, const WorldVertex* const v[3],
                              const glm::dvec2& uv, const dvec3& N, const dvec3& T) {
    const scene::SurfaceMaps& maps = surface.maps;
    MappedPoint out{surface.params, N, 1.0};
    if (maps.specular) {
        lighting::applySpecularMap(
            out.material, sampleSurface(maps.specular.texture->image, uv, maps.specular.sampling));
    }
    if (maps.roughness) {
        lighting::applyRoughnessMap(
            out.material, sampleData(maps.roughness.texture->image, uv, maps.roughness.sampling).r);
    }
    if (maps.occlusion) {
        out.occlusion = sampleData(maps.occlusion.texture->image, uv, maps.occlusion.sampling).r;
    }
    if (maps.normal) {
        dvec3 n = sampleData(maps.normal.texture->image, uv, maps.normal.sampling) * 2.0 - 1.0;
        n.x *= surface.params.normalStrength;
        n.y *= surface.params.normalStrength;
        // The frame of makeSurfacePoint: T orthogonalised against N, B = cross(N, T).
        const lighting::SurfacePoint frame = lighting::makeSurfacePoint(N, T, N);
        out.N = glm::normalize(frame.T * n.x + uvHandedness(v, N) * frame.B * n.y + N * n.z);
    }
    return out;
}

dvec3 emittedAt(const scene::SurfaceMaterial& surface, const glm::dvec2& uv) {
    const dvec3 emissive(surface.params.emissive);
    const scene::SurfaceTexture& map = surface.maps.emissive;
    return map ? emissive * sampleSurface(map.texture->image, uv, map.sampling) : emissive;
}

} // namespace shadelab::reference
