// SPDX-License-Identifier: MIT
#include "ShadowScenes.h"

namespace shadelab::testing {
namespace {

std::string floorObject(const std::string& material) {
    return R"({"name": "floor", "mesh": "plane", "material": )" + material +
           R"(, "transform": [{"translate": [0, -1, 0]}, {"scale": 6}]})";
}

std::string sphereAt(const std::string& name, const std::string& at, const std::string& material,
                     const std::string& extra = "") {
    return R"({"name": ")" + name + R"(", "mesh": "sphere", "material": )" + material + extra +
           R"(, "transform": [{"translate": )" + at + "}]}";
}

} // namespace

std::string sunOverPlane(const std::string& material, const std::string& shadowMaps) {
    return R"({"camera": {"eye": [0, 6, 7], "target": [0, -0.5, 0], "fovY": 50},
"ambient": 0.15,
"lights": [{"type": "directional", "direction": [-0.5, -1, -0.3], "color": 0.9,
            "castsShadows": true}],
)" + (shadowMaps.empty() ? std::string() : "\"shadowMaps\": " + shadowMaps + ",\n") +
           R"("objects": [)" + floorObject(material) + ",\n" +
           sphereAt("resting", "[0, 0, 0]", material) + ",\n" +
           sphereAt("floating", "[-2.5, 1, 1]", material) + ",\n" +
           sphereAt("high", "[2.5, 2, -1]", material) + "]}";
}

std::string spotSphereOverSphere(const std::string& material) {
    return R"({"camera": {"eye": [0, 5, 8], "target": [0, 0, 0], "fovY": 45},
"ambient": 0.1,
"lights": [{"type": "spot", "position": [0.3, 7, 0.2], "direction": [0, -1, 0],
            "innerDegrees": 30, "outerDegrees": 38, "castsShadows": true}],
"objects": [)" +
           floorObject(material) + ",\n" + sphereAt("upper", "[0, 3, 0]", material) + ",\n" +
           R"({"name": "lower", "mesh": "sphere", "material": )" + material +
           R"(, "transform": [{"translate": [0.8, 0.5, 0.6]}, {"scale": 1.5}]}]})";
}

std::string pointAmongFourSpheres(const std::string& material) {
    return R"({"camera": {"eye": [0, 8, 5], "target": [0, -1, 0], "fovY": 60},
"ambient": 0.1,
"lights": [{"type": "point", "position": [0, 0.2, 0], "attenuation": [1, 0, 0.02],
            "castsShadows": true}],
"objects": [)" +
           floorObject(material) + ",\n" + sphereAt("east", "[2, 0, 0]", material) + ",\n" +
           sphereAt("west", "[-2, 0, 0]", material) + ",\n" +
           sphereAt("south", "[0, 0, 2]", material) + ",\n" +
           sphereAt("north", "[0, 0, -2]", material, R"(, "castsShadows": false)") + "]}";
}

std::string texturedGround(const std::string& material, const std::string& texture) {
    // The ground's material is `material` with the texture added.
    const std::string ground =
        R"({"name": "floor", "mesh": "plane", "material": )" +
        material.substr(0, material.rfind('}')) + R"(, "texture": {"file": ")" + texture +
        R"("}, "uvScale": [2, 2]}, "transform": [{"translate": [0, -1, 0]}, {"scale": 6}]})";
    return R"({"camera": {"eye": [0, 6, 7], "target": [0, -0.5, 0], "fovY": 50},
"ambient": 0.15,
"lights": [{"type": "directional", "direction": [-0.5, -1, -0.3], "color": 0.9,
            "castsShadows": true}],
"objects": [)" +
           ground + ",\n" + sphereAt("resting", "[0, 0, 0]", material) + ",\n" +
           sphereAt("floating", "[-2.5, 1, 1]", material) + "]}";
}

} // namespace shadelab::testing
