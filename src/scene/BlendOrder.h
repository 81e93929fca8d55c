// SPDX-License-Identifier: MIT
#pragma once
// The order in which blended objects are drawn (docs/lighting.md, "Transparency"): after every
// opaque one, back to front by view depth. The renderer and the CPU reference both take their
// order from here, so the test holds the GPU to the order it was asked to draw in.

#include <cstddef>
#include <vector>

#include <glm/mat4x4.hpp>

#include "scene/Scene.h"

namespace shadelab::scene {

// Whether the object is drawn in the blended pass: a mesh whose alphaMode is blend.
bool isBlended(const Scene& scene, const Object& object);

// The blended objects' indices, farthest first. An object's depth is that of its mesh's
// bounding-box centre, carried by its world matrix, along the view (-z in view space); equal
// depths keep scene order.
std::vector<std::size_t> blendOrder(const Scene& scene, const std::vector<glm::mat4>& world,
                                    const glm::mat4& view);

} // namespace shadelab::scene
