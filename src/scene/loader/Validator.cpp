// SPDX-License-Identifier: MIT
// Typed reads of the document and the position-carrying error messages (see Validator.h).

#include "scene/loader/Validator.h"

#include <algorithm>
#include <cmath>

#include "scene/SceneLoader.h"
#include "scene/loader/JsonPaths.h"

namespace shadelab::scene::loader {

Validator::Validator(std::string fileLabel, std::string_view text, Positions positions,
                     Budget budget)
    : label_(std::move(fileLabel)), lines_(text), positions_(std::move(positions)), meter_(budget) {
}

void Validator::failAt(std::size_t offset, const std::string& path,
                       const std::string& message) const {
    const auto [line, column] = lines_.lineColumn(offset);
    throw SceneError(label_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                     displayPath(path) + ": " + message);
}

void Validator::warn(const Node& node, const std::string& message) const {
    const auto [line, column] = lines_.lineColumn(positions_.valueOffset(node.at));
    warnings_.push_back(label_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                        displayPath(node.path) + ": " + message);
}

void Validator::fail(const Node& node, const std::string& message) const {
    failAt(positions_.valueOffset(node.at), node.path, message);
}

void Validator::failKey(const Node& object, std::string_view key,
                        const std::string& message) const {
    const std::optional<std::size_t> at = positions_.member(object.at, key);
    failAt(at ? positions_.keyOffset(*at) : positions_.valueOffset(object.at),
           memberPath(object.path, key), message);
}

void Validator::charge(const Node& node, Resource what, std::uint64_t amount) const {
    if (const std::optional<std::string> over = meter_.spend(what, amount)) {
        fail(node, *over);
    }
}

void Validator::wrongType(const Node& node, const std::string& expected) const {
    fail(node, "expected " + expected + ", got " + typeName(node.value));
}

Node Validator::member(const Node& object, std::string_view key) const {
    return Node{object.value.at(std::string(key)), memberPath(object.path, key),
                positions_.member(object.at, key).value_or(object.at)};
}

Node Validator::element(const Node& array, std::size_t index) const {
    return Node{array.value.at(index), elementPath(array.path, index),
                positions_.element(array.at, index).value_or(array.at)};
}

bool Validator::has(const Node& object, std::string_view key) const {
    return object.value.contains(std::string(key));
}

void Validator::requireObject(const Node& node, const std::string& what) const {
    if (!node.value.is_object()) {
        wrongType(node, what);
    }
}

void Validator::requireArray(const Node& node, const std::string& what) const {
    if (!node.value.is_array()) {
        wrongType(node, what);
    }
}

Node Validator::require(const Node& object, std::string_view key, const std::string& hint) const {
    if (!has(object, key)) {
        fail(object, "missing required key " + inQuotes(key) + "; " + hint);
    }
    return member(object, key);
}

void Validator::checkKeys(const Node& object, const std::vector<std::string>& allowed,
                          const std::string& context) const {
    for (const auto& item : object.value.items()) {
        if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
            failKey(object, item.key(),
                    "unknown key" + context + "; " +
                        suggestion(item.key(), allowed, "valid keys here"));
        }
    }
}

double Validator::number(const Node& node) const {
    if (!node.value.is_number()) {
        wrongType(node, "a number");
    }
    const double value = node.value.get<double>();
    if (!std::isfinite(value)) {
        fail(node, "must be a finite number, got " + formatNumber(value));
    }
    return value;
}

float Validator::toFloat(const Node& node) const {
    const double value = number(node);
    if (std::abs(value) > static_cast<double>(std::numeric_limits<float>::max())) {
        fail(node, "is too large, got " + formatNumber(value) + "; use a value below 3.4e38");
    }
    return static_cast<float>(value);
}

float Validator::ranged(const Node& node, double min, bool minExclusive, double max) const {
    // The range applies to the float the renderer will use, not the double that was written.
    const float value = toFloat(node);
    const double v = value;
    const bool tooLow = minExclusive ? !(v > min) : !(v >= min);
    if (tooLow || v > max) {
        fail(node,
             rangeText(min, minExclusive, max) + ", got " + formatNumber(node.value.get<double>()));
    }
    return value;
}

long long Validator::integer(const Node& node, long long min, long long max) const {
    if (!node.value.is_number()) {
        wrongType(node, "an integer");
    }
    const double value = node.value.get<double>();
    if (!std::isfinite(value) || std::floor(value) != value) {
        fail(node, "must be a whole number, got " + formatNumber(value));
    }
    if (value < static_cast<double>(min) || value > static_cast<double>(max)) {
        fail(node, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                       formatNumber(value));
    }
    return static_cast<long long>(value);
}

std::string Validator::string(const Node& node) const {
    if (!node.value.is_string()) {
        wrongType(node, "a string");
    }
    return node.value.get<std::string>();
}

bool Validator::boolean(const Node& node) const {
    if (!node.value.is_boolean()) {
        wrongType(node, "true or false");
    }
    return node.value.get<bool>();
}

glm::vec3 Validator::vec3(const Node& node) const {
    if (!node.value.is_array() || node.value.size() != 3) {
        wrongType(node, "an array of 3 numbers [x, y, z]");
    }
    return {toFloat(element(node, 0)), toFloat(element(node, 1)), toFloat(element(node, 2))};
}

glm::vec3 Validator::nonZeroVec3(const Node& node, const std::string& what) const {
    const glm::vec3 v = vec3(node);
    if (v == glm::vec3(0.0f)) {
        fail(node, "must not be zero; give " + what + " a non-zero length, e.g. [0, 1, 0]");
    }
    return v;
}

glm::vec3 Validator::color(const Node& node, double min, double max) const {
    if (node.value.is_number()) {
        const glm::vec3 grey(ranged(node, min, false, max));
        warnIf0To255(node, max, grey);
        return grey;
    }
    if (!node.value.is_array() || node.value.size() != 3) {
        wrongType(node, "a colour: [r, g, b] or one number");
    }
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        c[i] = ranged(element(node, static_cast<std::size_t>(i)), min, false, max);
    }
    warnIf0To255(node, max, c);
    return c;
}

void Validator::warnIf0To255(const Node& node, double max, const glm::vec3& c) const {
    // Only where the range lets such a value through (a light's colour, a reflectance).
    if (max <= 1.0 || !looksLike0To255(node.value)) {
        return;
    }
    std::string scaled;
    for (int i = 0; i < 3; ++i) {
        scaled += (i == 0 ? "" : ", ") + formatNumber(std::round(c[i] / 255.0 * 1000.0) / 1000.0);
    }
    const std::string key = node.path.substr(node.path.find_last_of(".]") + 1);
    warn(node, key + " looks like 0–255; colours are linear 0–1, so " + node.value.dump() +
                   " is far brighter than white; divide by 255, e.g. [" + scaled + "]");
}

bool looksLike0To255(const nlohmann::json& value) {
    // Integers within a byte, and one bright enough that neither a 0-1 colour nor a plausible
    // light intensity (2, 3) looks like it.
    if (!value.is_array() && !value.is_number()) {
        return false;
    }
    double largest = 0.0;
    for (const nlohmann::json& component :
         value.is_array() ? value : nlohmann::json::array({value})) {
        const double c = component.is_number() ? component.get<double>() : -1.0;
        if (!(c >= 0.0 && c <= 255.0) || std::floor(c) != c) {
            return false;
        }
        largest = std::max(largest, c);
    }
    return largest >= 16.0;
}

} // namespace shadelab::scene::loader
