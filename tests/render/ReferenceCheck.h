// SPDX-License-Identifier: MIT
#pragma once
// The GPU against the CPU reference, on interior pixels (3x3 neighbourhood on one object), and
// on the open sky. Targets from the core issue: >= 99.5% of them within 2/255, none over 8/255.
//
// With SHADELAB_TEST_IMAGES=DIR set, each check also writes DIR/LABEL-gpu.png and
// DIR/LABEL-reference.png, to look at what was compared.

#include <string>

#include "reference/ImageCompare.h"
#include "scene/Scene.h"

namespace shadelab::testing {

inline constexpr scene::ImageSize referenceTestSize{128, 96};
inline constexpr double minFractionWithin2 = 0.995;
inline constexpr int maxAllowedDifference = 8;

struct ReferenceCheck {
    reference::Comparison objects;
    reference::Comparison sky;
};

// Renders both, compares, and EXPECTs the targets on the objects (and on the sky, where the
// scene has one). Returns the figures for further checks.
ReferenceCheck expectMatchesReference(scene::Scene& scene, scene::ImageSize size,
                                      const std::string& label, double timeSeconds = 0.0);

} // namespace shadelab::testing
