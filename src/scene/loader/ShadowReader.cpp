// SPDX-License-Identifier: MIT
// Reading the shadow keys of the scene file (see ShadowReader.h).

#include "scene/loader/ShadowReader.h"

#include <string>

#include "scene/loader/Messages.h"

namespace shadelab::scene::loader {

ShadowMaps readShadowMaps(const Validator& check, const Node& node) {
    check.requireObject(node, "an object, e.g. {\"size\": 2048, \"filter\": \"pcf\", "
                              "\"radius\": 1.5}");
    check.checkKeys(node, {"size", "filter", "radius"}, " in \"shadowMaps\"");
    ShadowMaps maps;
    if (check.has(node, "size")) {
        const Node size = check.member(node, "size");
        maps.size = static_cast<int>(check.integer(size, 256, 8192));
        if ((maps.size & (maps.size - 1)) != 0) {
            int below = 256;
            while (below * 2 < maps.size) {
                below *= 2;
            }
            check.fail(size, "must be a power of two, got " + std::to_string(maps.size) + "; use " +
                                 std::to_string(below) + " or " + std::to_string(below * 2));
        }
    }
    if (check.has(node, "filter")) {
        maps.filter = check.choice<ShadowFilter>(
            check.member(node, "filter"),
            {{"pcf", ShadowFilter::Pcf}, {"hard", ShadowFilter::Hard}}, "shadow filter");
    }
    if (check.has(node, "radius")) {
        maps.radius = check.ranged(check.member(node, "radius"), 0.0, false, 8.0);
    }
    return maps;
}

EnvironmentLight readEnvironmentLight(const Validator& check, const Node& node, bool hasSky) {
    check.requireObject(node, "an object, e.g. {\"intensity\": 1}");
    check.checkKeys(node, {"intensity"}, " in \"environmentLight\"");
    if (!hasSky) {
        check.fail(node, "needs a sky to light the scene with; add \"sky\": {\"gradient\": {}} "
                         "or remove \"environmentLight\"");
    }
    EnvironmentLight light;
    if (check.has(node, "intensity")) {
        light.intensity = check.ranged(check.member(node, "intensity"), 0.0, false,
                                       static_cast<double>(maxEnvironmentIntensity));
    }
    return light;
}

void checkShadowLightCount(const Validator& check, const Node& list,
                           const std::vector<Light>& lights) {
    std::size_t casting = 0;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        if (!lights[i].castsShadows) {
            continue;
        }
        if (++casting > maxShadowLights) {
            const Node light = check.element(list, i);
            check.fail(check.member(light, "castsShadows"),
                       "light " + std::to_string(i) + " is the " + std::to_string(casting) +
                           "th light that casts shadows; at most " +
                           std::to_string(maxShadowLights) +
                           " may, so set \"castsShadows\": false on one of them");
        }
    }
}

} // namespace shadelab::scene::loader
