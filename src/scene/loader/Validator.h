// SPDX-License-Identifier: MIT
#pragma once
// Reading typed values out of the parsed document, and the one way to report a problem with
// one: "FILE:LINE:COLUMN: PATH: problem; hint", at the position the parser recorded for PATH.
// The section readers (camera, lights, materials, meshes, transforms) are built on these checks.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "scene/Budget.h"
#include "scene/loader/Messages.h"
#include "scene/loader/PositionedJson.h"

namespace shadelab::scene::loader {

// The upper bound of a range that has none.
inline constexpr double unbounded = std::numeric_limits<double>::infinity();

// A value of the document together with its path, so every check can say where it failed.
struct Node {
    const nlohmann::json& value;
    std::string path;   // for messages
    std::size_t at = 0; // its entry in Positions, for the line and column
};

// Every check either returns the value or throws SceneError; none returns a bad value.
// Keeps a view of the text, which must outlive it.
class Validator {
public:
    Validator(std::string fileLabel, std::string_view text, Positions positions,
              Budget budget = Budget::fromEnvironment());

    // -- errors --------------------------------------------------------------------------------
    [[noreturn]] void failAt(std::size_t offset, const std::string& path,
                             const std::string& message) const;
    // At the node's value.
    [[noreturn]] void fail(const Node& node, const std::string& message) const;
    // At the key `key` of `object`, for a message about the key itself.
    [[noreturn]] void failKey(const Node& object, std::string_view key,
                              const std::string& message) const;
    // "expected EXPECTED, got WHAT IT IS".
    [[noreturn]] void wrongType(const Node& node, const std::string& expected) const;

    // -- warnings ------------------------------------------------------------------------------
    // A value that is valid but almost surely not what was meant (a colour written 0-255): the
    // scene still loads, and the line, located like an error, goes to Scene::loadWarnings.
    void warn(const Node& node, const std::string& message) const;
    const std::vector<std::string>& warnings() const { return warnings_; }

    // -- structure -----------------------------------------------------------------------------
    Node member(const Node& object, std::string_view key) const;
    Node element(const Node& array, std::size_t index) const;
    bool has(const Node& object, std::string_view key) const;
    void requireObject(const Node& node, const std::string& what) const;
    void requireArray(const Node& node, const std::string& what) const;
    // The member `key`, which must exist; `hint` says how to add it.
    Node require(const Node& object, std::string_view key, const std::string& hint) const;
    // Every key of the object must be in `allowed`; `context` (" in the camera") ends the
    // message.
    void checkKeys(const Node& object, const std::vector<std::string>& allowed,
                   const std::string& context) const;

    // -- values --------------------------------------------------------------------------------
    double number(const Node& node) const; // finite
    float toFloat(const Node& node) const; // finite and within float's range
    float ranged(const Node& node, double min, bool minExclusive, double max) const;
    long long integer(const Node& node, long long min, long long max) const;
    std::string string(const Node& node) const;
    bool boolean(const Node& node) const;
    glm::vec3 vec3(const Node& node) const;
    glm::vec3 nonZeroVec3(const Node& node, const std::string& what) const;
    // A colour: [r, g, b] or one number for a grey, each component in [min, max]. Where max
    // allows more than 1, one that looksLike0To255 gets a warning.
    glm::vec3 color(const Node& node, double min, double max) const;
    // A string naming one of `options`; `what` names them in the message, e.g. "light type".
    template <typename T>
    T choice(const Node& node, const std::vector<std::pair<std::string, T>>& options,
             const std::string& what) const {
        const std::string name = string(node);
        std::vector<std::string> names;
        for (const auto& [optionName, value] : options) {
            if (optionName == name) {
                return value;
            }
            names.push_back(optionName);
        }
        fail(node, "unknown " + what + " " + inQuotes(name) + "; " +
                       suggestion(name, names, "valid " + what + "s"));
    }

    // -- budget (Budget.h) -----------------------------------------------------------------
    // Counts `amount` of `what` against the scene's budget; over it, fails at `node` with a
    // message that names the budget and how to raise it. Call it before allocating.
    void charge(const Node& node, Resource what, std::uint64_t amount) const;
    const Budget& budget() const { return meter_.budget(); }

private:
    std::string label_;
    LineMap lines_;
    Positions positions_;
    // What the scene has asked for so far: the one thing reading a scene accumulates, so it is
    // mutable in an otherwise read-only checker.
    void warnIf0To255(const Node& node, double max, const glm::vec3& c) const;

    mutable BudgetMeter meter_;
    mutable std::vector<std::string> warnings_; // warn()'s lines, in the order found
};

// [200, 0, 0] or [255, 200, 100]: whole numbers within a byte, one of them at least 16.
bool looksLike0To255(const nlohmann::json& value);

} // namespace shadelab::scene::loader
