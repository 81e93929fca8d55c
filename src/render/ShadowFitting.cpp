// SPDX-License-Identifier: MIT
// Fitting the shadow maps (see ShadowFitting.h).

#include "render/ShadowFitting.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace shadelab::render {
namespace {

// Any vector not parallel to `forward`, for lookAt.
glm::vec3 upFor(const glm::vec3& forward) {
    return std::abs(forward.y) < 0.99f * glm::length(forward) ? glm::vec3(0, 1, 0)
                                                              : glm::vec3(1, 0, 0);
}

// The sphere around the camera's view frustum: its radius does not change when the camera
// moves or turns, so a window of that size keeps its texel size from frame to frame.
BoundingSphere frustumSphere(const scene::CameraState& camera) {
    const glm::mat4 inverse = glm::inverse(camera.projection * camera.view);
    glm::vec3 corners[8];
    glm::vec3 centre(0.0f);
    for (int i = 0; i < 8; ++i) {
        const glm::vec4 p = inverse * glm::vec4(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f,
                                                i & 4 ? 1.0f : -1.0f, 1.0f);
        corners[i] = glm::vec3(p) / p.w;
        centre += corners[i] / 8.0f;
    }
    float radius = 0.0f;
    for (const glm::vec3& corner : corners) {
        radius = std::max(radius, glm::length(corner - centre));
    }
    return {centre, radius};
}

ShadowView fitDirectional(const scene::Light& light, const CasterBounds& casters,
                          const scene::CameraState& camera, int mapSize, bool snap) {
    const glm::vec3 forward = glm::normalize(light.direction);
    const glm::mat4 view = glm::lookAt(glm::vec3(0.0f), forward, upFor(forward));
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-lo);
    for (const BoundingSphere& s : casters) {
        const glm::vec3 c = glm::vec3(view * glm::vec4(s.centre, 1.0f));
        lo = glm::min(lo, c - s.radius);
        hi = glm::max(hi, c + s.radius);
    }
    if (casters.empty()) {
        lo = glm::vec3(-1.0f);
        hi = glm::vec3(1.0f);
    }
    // The window's side: the casters' extent, or the view's where that is smaller (the
    // casters the camera cannot see need no texels). Neither changes as the camera moves.
    const BoundingSphere seen = frustumSphere(camera);
    const float side =
        std::max(std::min(std::max(hi.x - lo.x, hi.y - lo.y), 2.0f * seen.radius), 1e-3f);
    const float texel = side / static_cast<float>(mapSize);
    // Centred on the view, kept over the casters, and moved only in whole texels.
    glm::vec2 centre(glm::vec3(view * glm::vec4(seen.centre, 1.0f)));
    const glm::vec2 casterLo(lo), casterHi(hi);
    for (int a = 0; a < 2; ++a) {
        const float half = 0.5f * side;
        centre[a] = casterHi[a] - casterLo[a] <= side
                        ? 0.5f * (casterLo[a] + casterHi[a])
                        : std::clamp(centre[a], casterLo[a] + half, casterHi[a] - half);
        if (snap) {
            centre[a] = std::round(centre[a] / texel) * texel;
        }
    }
    // Depth covers the casters only: a receiver nearer the light than all of them is lit, one
    // beyond them all compares at the far plane (shadows.glsl clamps it there).
    const float margin = 0.01f * (hi.z - lo.z) + 1e-3f;
    const glm::mat4 projection =
        glm::ortho(centre.x - 0.5f * side, centre.x + 0.5f * side, centre.y - 0.5f * side,
                   centre.y + 0.5f * side, -hi.z - margin, -lo.z + margin);
    return {projection * view, texel, false};
}

// The nearest and farthest a caster comes to `position`.
void depthRange(const glm::vec3& position, const CasterBounds& casters, float& near, float& far) {
    near = std::numeric_limits<float>::max();
    far = 0.0f;
    for (const BoundingSphere& s : casters) {
        const float d = glm::length(s.centre - position);
        near = std::min(near, d - s.radius);
        far = std::max(far, d + s.radius);
    }
    far = std::max(far * 1.01f, 1e-2f);
    near = std::clamp(near * 0.99f, far * 1e-4f, far * 0.5f);
}

ShadowView perspectiveView(const glm::vec3& position, const glm::vec3& forward, float fovY,
                           const glm::vec3& up, float near, float far, int mapSize) {
    const glm::mat4 view = glm::lookAt(position, position + forward, up);
    const glm::mat4 projection = glm::perspective(fovY, 1.0f, near, far);
    return {projection * view, 2.0f * std::tan(0.5f * fovY) / static_cast<float>(mapSize), true};
}

} // namespace

std::vector<ShadowView> fitShadowViews(const scene::Light& light, const CasterBounds& casters,
                                       const scene::CameraState& camera, int mapSize,
                                       bool snapToTexels) {
    if (light.type == scene::LightType::Directional) {
        return {fitDirectional(light, casters, camera, mapSize, snapToTexels)};
    }
    float near = 0.0f, far = 0.0f;
    depthRange(light.position, casters, near, far);
    if (light.hasCone()) {
        // The cone and a texel of margin, so PCF at its rim reads inside the map.
        const float fov =
            std::min(glm::radians(2.0f * light.outerDegrees + 2.0f), glm::radians(178.0f));
        const glm::vec3 forward = glm::normalize(light.direction);
        return {perspectiveView(light.position, forward, fov, upFor(forward), near, far, mapSize)};
    }
    // The cube's faces, as GL orders a cube map's; each up vector is that convention's.
    const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                              {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    std::vector<ShadowView> faces;
    for (int f = 0; f < 6; ++f) {
        faces.push_back(perspectiveView(light.position, axes[f], glm::radians(90.0f), ups[f], near,
                                        far, mapSize));
    }
    return faces;
}

} // namespace shadelab::render
