// Reading one light of the scene file (see LightReader.h).

#include "scene/loader/LightReader.h"

#include <algorithm>

#include "scene/loader/JsonPaths.h"
#include "scene/loader/Messages.h"

namespace shadelab::scene::loader {

Light readLight(const Validator& check, const Node& node) {
    check.requireObject(node,
                        "a light object, e.g. {\"type\": \"point\", \"position\": [0, 0, 0]}");
    const Node typeNode = check.require(node, "type", "add \"type\": \"point\" or \"directional\"");
    const LightType type = check.choice<LightType>(
        typeNode, {{"point", LightType::Point}, {"directional", LightType::Directional}},
        "light type");
    const std::vector<std::string> pointKeys{"type", "position", "color", "attenuation"};
    const std::vector<std::string> directionalKeys{"type", "direction", "color"};
    const auto& allowed = type == LightType::Point ? pointKeys : directionalKeys;
    const auto& other = type == LightType::Point ? directionalKeys : pointKeys;
    for (const auto& item : node.value.items()) {
        if (std::find(allowed.begin(), allowed.end(), item.key()) != allowed.end()) {
            continue;
        }
        if (std::find(other.begin(), other.end(), item.key()) != other.end()) {
            check.failKey(node, item.key(),
                          "unknown key for a " +
                              std::string(type == LightType::Point ? "point" : "directional") +
                              " light; " + inQuotes(item.key()) + " belongs to " +
                              (type == LightType::Point ? "directional" : "point") +
                              " lights; valid keys here are: " + joinQuoted(allowed));
        }
        check.failKey(node, item.key(),
                      "unknown key; " + suggestion(item.key(), allowed, "valid keys here"));
    }
    Light light;
    light.type = type;
    if (check.has(node, "color")) {
        light.color = check.color(check.member(node, "color"), 0.0, unbounded);
    }
    if (type == LightType::Point) {
        light.position = check.vec3(check.require(node, "position", "add \"position\": [x, y, z]"));
        if (check.has(node, "attenuation")) {
            const Node att = check.member(node, "attenuation");
            if (!att.value.is_array() || att.value.size() != 3) {
                check.wrongType(att, "an array of 3 numbers [kc, kl, kq]");
            }
            for (int i = 0; i < 3; ++i) {
                light.attenuation[i] = check.ranged(check.element(att, static_cast<std::size_t>(i)),
                                                    0.0, false, unbounded);
            }
            if (light.attenuation == glm::vec3(0.0f)) {
                check.fail(att,
                           "kc, kl and kq must not all be 0; use [1, 0, 0] for no attenuation");
            }
        }
    } else {
        light.direction = check.nonZeroVec3(
            check.require(node, "direction",
                          "add \"direction\": [x, y, z], the way the light travels"),
            "direction");
    }
    return light;
}

} // namespace shadelab::scene::loader
