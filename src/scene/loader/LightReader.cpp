// SPDX-License-Identifier: MIT
// Reading one light of the scene file (see LightReader.h).

#include "scene/loader/LightReader.h"

#include <algorithm>
#include <string_view>

#include "scene/LightTypeNames.h"
#include "scene/loader/JsonPaths.h"
#include "scene/loader/Messages.h"

namespace shadelab::scene::loader {
namespace {

struct LightKind {
    std::string_view name;
    LightType type;
    std::vector<std::string> keys; // every key a light of this kind may have
};

const std::vector<LightKind>& lightKinds() {
    static const std::vector<LightKind> kinds{
        {lightTypeName(LightType::Point),
         LightType::Point,
         {"type", "position", "color", "attenuation", "attachedTo", "castsShadows"}},
        {lightTypeName(LightType::Directional),
         LightType::Directional,
         {"type", "direction", "color", "castsShadows"}},
        {lightTypeName(LightType::Spot),
         LightType::Spot,
         {"type", "position", "direction", "color", "attenuation", "innerDegrees", "outerDegrees",
          "attachedTo", "castsShadows"}},
        {lightTypeName(LightType::Flashlight),
         LightType::Flashlight,
         {"type", "color", "attenuation", "innerDegrees", "outerDegrees", "castsShadows"}},
    };
    return kinds;
}

const LightKind& kindOf(LightType type) {
    for (const LightKind& kind : lightKinds()) {
        if (kind.type == type) {
            return kind;
        }
    }
    return lightKinds().front();
}

bool contains(const std::vector<std::string>& keys, const std::string& key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// An unknown key names the light types it belongs to, since a key of the wrong type is the
// usual mistake (a direction on a point light, a position on the flashlight).
void checkLightKeys(const Validator& check, const Node& node, const LightKind& kind) {
    for (const auto& item : node.value.items()) {
        if (contains(kind.keys, item.key())) {
            continue;
        }
        if (kind.type == LightType::Flashlight &&
            (item.key() == "position" || item.key() == "direction")) {
            check.failKey(node, item.key(),
                          "a flashlight has no " + inQuotes(item.key()) +
                              ": the camera carries it, at the eye, pointing at the target; "
                              "use a \"spot\" light for a fixed one");
        }
        std::vector<std::string> owners;
        for (const LightKind& other : lightKinds()) {
            if (contains(other.keys, item.key())) {
                owners.emplace_back(other.name);
            }
        }
        if (!owners.empty()) {
            std::string list;
            for (std::size_t i = 0; i < owners.size(); ++i) {
                list += (i == 0 ? "" : i + 1 == owners.size() ? " and " : ", ") + owners[i];
            }
            check.failKey(node, item.key(),
                          "unknown key for a " + std::string(kind.name) + " light; " +
                              inQuotes(item.key()) + " belongs to " + list +
                              " lights; valid keys here are: " + joinQuoted(kind.keys));
        }
        check.failKey(node, item.key(),
                      "unknown key; " + suggestion(item.key(), kind.keys, "valid keys here"));
    }
}

glm::vec3 readAttenuation(const Validator& check, const Node& att) {
    if (!att.value.is_array() || att.value.size() != 3) {
        check.wrongType(att, "an array of 3 numbers [kc, kl, kq]");
    }
    glm::vec3 k(0.0f);
    for (int i = 0; i < 3; ++i) {
        k[i] = check.ranged(check.element(att, static_cast<std::size_t>(i)), 0.0, false, unbounded);
    }
    if (k == glm::vec3(0.0f)) {
        check.fail(att, "kc, kl and kq must not all be 0; use [1, 0, 0] for no attenuation");
    }
    return k;
}

// The cone of LIGHTING.md: 0 <= inner <= outer < 90 and outer > 0.
void readCone(const Validator& check, const Node& node, Light& light) {
    if (check.has(node, "outerDegrees")) {
        const Node outer = check.member(node, "outerDegrees");
        // One range, stated once for every value it refuses: (0, 90), checked on the float
        // the renderer uses (89.99999999 rounds to 90).
        const double written = check.number(outer);
        if (!(written > 0.0 && written < 90.0 && static_cast<float>(written) < 90.0f)) {
            check.fail(outer, "must be > 0 and < 90, got " + formatNumber(written) +
                                  (written > 0.0 ? "; a cone of 90 degrees or more lights a "
                                                   "whole half-space, so use a point light"
                                                 : ""));
        }
        light.outerDegrees = static_cast<float>(written);
    }
    if (check.has(node, "innerDegrees")) {
        light.innerDegrees = check.ranged(check.member(node, "innerDegrees"), 0.0, false, 90.0);
    }
    if (light.innerDegrees > light.outerDegrees) {
        const Node at = check.has(node, "innerDegrees") ? check.member(node, "innerDegrees")
                                                        : check.member(node, "outerDegrees");
        check.fail(at, "innerDegrees " + formatNumber(light.innerDegrees) +
                           " is more than outerDegrees " + formatNumber(light.outerDegrees) +
                           "; the full-intensity cone lies inside the outer one, so make inner "
                           "<= outer (equal gives a hard edge)");
    }
}

} // namespace

Light readLight(const Validator& check, const Node& node) {
    check.requireObject(node,
                        "a light object, e.g. {\"type\": \"point\", \"position\": [0, 0, 0]}");
    const Node typeNode = check.require(
        node, "type", "add \"type\": \"point\", \"directional\", \"spot\" or \"flashlight\"");
    std::vector<std::pair<std::string, LightType>> options;
    for (const LightKind& kind : lightKinds()) {
        options.emplace_back(std::string(kind.name), kind.type);
    }
    const LightType type = check.choice<LightType>(typeNode, options, "light type");
    const LightKind& kind = kindOf(type);
    checkLightKeys(check, node, kind);

    Light light; // a spot's and a flashlight's cone defaults are Light's: 15 and 20 degrees
    light.type = type;
    if (check.has(node, "color")) {
        light.color = check.color(check.member(node, "color"), 0.0, unbounded);
    }
    // A light attached to an object sits at its origin unless told otherwise; the loader
    // resolves the name once the objects are read.
    const bool attached = check.has(node, "attachedTo");
    if (attached) {
        check.string(check.member(node, "attachedTo"));
    }
    if ((type == LightType::Point || type == LightType::Spot) &&
        (!attached || check.has(node, "position"))) {
        light.position = check.vec3(check.require(node, "position", "add \"position\": [x, y, z]"));
    }
    if (type == LightType::Directional) {
        light.direction = check.nonZeroVec3(
            check.require(node, "direction",
                          "add \"direction\": [x, y, z], the way the light travels"),
            "direction");
    }
    if (type == LightType::Spot) {
        light.direction = check.nonZeroVec3(
            check.require(node, "direction", "add \"direction\": [x, y, z], where the spot points"),
            "direction");
    }
    light.localPosition = light.position;
    light.localDirection = light.direction;
    if (light.isPositional() && check.has(node, "attenuation")) {
        light.attenuation = readAttenuation(check, check.member(node, "attenuation"));
    }
    if (light.hasCone()) {
        readCone(check, node, light);
    }
    if (check.has(node, "castsShadows")) {
        light.castsShadows = check.boolean(check.member(node, "castsShadows"));
    }
    return light;
}

} // namespace shadelab::scene::loader
