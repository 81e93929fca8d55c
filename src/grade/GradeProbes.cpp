// SPDX-License-Identifier: MIT
// The probes (GradeProbes.h). Each is small, 96 x 96 pixels, so that a file grades in a few
// seconds on a software rasteriser, and each lights its objects so that its own mistakes show.

#include "grade/GradeProbes.h"

#include "lighting/Parameters.h"
#include "scene/SceneLoader.h"

namespace shadelab::grade {
namespace {

constexpr Probe probeTable[] = {
    {"four-spheres", "the lecture's scene: a light at the origin among four spheres, from above",
     R"({"ambient": 1, "camera": {"eye": [0, 5.6, 0], "target": [0, 0, 0], "up": [0, 0, -1]},
        "lights": [{"type": "point", "position": [0, 0, 0]}],
        "objects": [
          {"mesh": "sphere", "material": {}, "transform": [{"translate": [2, 0, 0]}]},
          {"mesh": "sphere", "material": {}, "transform": [{"translate": [-2, 0, 0]}]},
          {"mesh": "sphere", "material": {}, "transform": [{"translate": [0, 0, 2]}]},
          {"mesh": "sphere", "material": {}, "transform": [{"translate": [0, 0, -2]}]}]})"},
    {"light-behind", "the lecture's Test 2: the light straight behind the sphere, h = 1",
     R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
        "lights": [{"type": "point", "position": [0, 0, -5]}],
        "objects": [{"mesh": "sphere", "material": {}}]})",
     1.0f},
    {"grazing-plane",
     "a plane lit at a grazing angle, seen low from the light's side, and a second light just "
     "below its horizon, opposite: reflect(L, N)'s wrong highlight and the facing guard",
     R"({"camera": {"eye": [2.6, 0.55, 0.3], "target": [-1, 0, 0], "up": [0, 1, 0]},
        "lights": [{"type": "directional", "direction": [-1, -0.12, 0.2]},
                   {"type": "directional", "direction": [1, 0.03, 0], "color": 0.8}],
        "objects": [{"mesh": "plane", "material": {}, "transform": [{"scale": 3}]}]})"},
    {"scaled-sphere", "a sphere squashed 1.6 x 0.6 x 1 and turned: the normal matrix",
     R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
        "lights": [{"type": "point", "position": [2.5, 3, 4]}],
        "objects": [{"mesh": "sphere", "material": {},
                     "transform": [{"rotate": {"axis": [0, 0, 1], "degrees": 30}},
                                   {"scale": [1.6, 0.6, 1]}]}]})"},
    {"two-lights", "a red and a blue point light with attenuation, either side of a sphere",
     R"({"camera": {"eye": [0, 0, 4.5], "target": [0, 0, 0]},
        "lights": [{"type": "point", "position": [-2.5, 1.5, 2], "color": [1, 0.3, 0.2],
                    "attenuation": [0.4, 0.2, 0.1]},
                   {"type": "point", "position": [2.5, -1, 1.5], "color": [0.2, 0.4, 1],
                    "attenuation": [0.3, 0.1, 0.15]}],
        "objects": [{"mesh": "sphere", "material": {}}]})"},
    {"spot", "a spot light's soft-edged cone on a floor and a sphere",
     R"({"camera": {"eye": [0, 3, 4], "target": [0, 0, 0]},
        "lights": [{"type": "spot", "position": [0.5, 3, 1], "direction": [-0.2, -1, -0.3],
                    "innerDegrees": 18, "outerDegrees": 30, "attenuation": [0.6, 0.1, 0.02]}],
        "objects": [{"mesh": "plane", "material": {}, "transform": [{"scale": 3}]},
                    {"mesh": "sphere", "material": {},
                     "transform": [{"translate": [0, 0.7, 0]}, {"scale": 0.7}]}]})"},
    {"textured-sphere", "a sphere with a checker texture: rd times the texel",
     R"({"camera": {"eye": [0, 0, 4], "target": [0, 0, 0]},
        "lights": [{"type": "point", "position": [2, 2.5, 4]}],
        "objects": [{"mesh": "sphere",
                     "material": {"texture": {"checker": {"squares": [8, 4],
                                  "colors": [[1, 0.9, 0.6], [0.2, 0.3, 0.5]]}}}}]})"},
};

} // namespace

std::span<const Probe> probes() {
    return probeTable;
}

scene::Scene probeScene(const Probe& probe, const lighting::Material& values,
                        lighting::Shading shading) {
    scene::Scene scene = scene::parseScene(probe.json, std::string(probe.name), ".");
    scene.name = probe.name;
    scene.changeEveryMaterial([&](lighting::Material& m) {
        m = values;
        m.shading = shading;
        if (probe.fixedH > 0.0f) {
            m.h = probe.fixedH;
        }
    });
    return scene;
}

} // namespace shadelab::grade
