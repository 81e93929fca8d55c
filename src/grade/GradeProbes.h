// SPDX-License-Identifier: MIT
#pragma once
// The probe scenes of `shadelab grade` (docs/exercises.md, "The probes"): small scenes that
// each put one part of a lighting model under test, drawn in every shading mode.

#include <span>
#include <string_view>

#include "lighting/Material.h"
#include "scene/Scene.h"

namespace shadelab::grade {

struct Probe {
    std::string_view name; // "light-behind"
    std::string_view what; // one line for docs and --help
    std::string_view json; // a scene file, format 1
    float fixedH = 0.0f;   // > 0: h for this probe, on both sides (Test 2's h = 1)
};

std::span<const Probe> probes();
inline constexpr scene::ImageSize probeSize{96, 96};

// The probe's scene with every object's material `values`, in `shading`, its texture kept.
scene::Scene probeScene(const Probe& probe, const lighting::Material& values,
                        lighting::Shading shading);

} // namespace shadelab::grade
