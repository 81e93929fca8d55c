// SPDX-License-Identifier: MIT
#pragma once
// Where each shadow map looks (no GL): the light's view and projection, fitted to the objects
// that cast shadows. A directional light's orthographic map covers the casters that the
// camera's view can reach, with its window snapped to whole texels so that the map stays
// still while the camera moves (no "swimming"); a spot's perspective map covers its cone; a
// point light's six 90-degree faces form a cube around it.

#include <vector>

#include <glm/mat4x4.hpp>

#include "render/ViewFrustum.h"
#include "scene/Camera.h"
#include "scene/Lights.h"

namespace shadelab::render {

struct ShadowView {
    glm::mat4 matrix{1.0f}; // world -> the map's clip space (projection * view)
    // A texel's side in world units: at any depth (orthographic), or per unit of distance from
    // the light (perspective). The normal offset of the bias is measured in texels.
    float texelWorld = 0.0f;
    bool perspective = false;
    bool operator==(const ShadowView&) const = default;
};

// Shadow-casting objects as world bounding spheres.
using CasterBounds = std::vector<BoundingSphere>;

// One view for a directional light or a spot (or the flashlight), six for a point light, in
// the face order +x, -x, +y, -y, +z, -z that shaders/shadows.glsl picks from.
// `snapToTexels` is off only for the swimming pitfall.
std::vector<ShadowView> fitShadowViews(const scene::Light& light, const CasterBounds& casters,
                                       const scene::CameraState& camera, int mapSize,
                                       bool snapToTexels = true);

} // namespace shadelab::render
