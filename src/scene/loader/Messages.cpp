// SPDX-License-Identifier: MIT
// The wording shared by the loader's error messages (see Messages.h).

#include "scene/loader/Messages.h"

#include <array>
#include <charconv>
#include <cmath>
#include <optional>

#include <nlohmann/json.hpp>

#include "geometry/FloatText.h"
#include "scene/Suggestions.h"
#include "scene/Text.h"

namespace shadelab::scene::loader {

using nlohmann::json;

std::string formatNumber(double value) {
    return geometry::shortestText(value);
}

std::string inQuotes(std::string_view text) {
    // Quoted words come from the file: cut and escaped, so a message stays one short line.
    return "'" + printableWord(text) + "'";
}

std::string joinQuoted(const std::vector<std::string>& items) {
    // A file can define thousands of named materials; the list stays a readable line.
    constexpr std::size_t shown = 24;
    std::string out;
    for (std::size_t i = 0; i < items.size() && i < shown; ++i) {
        out += (i == 0 ? "" : ", ") + inQuotes(items[i]);
    }
    if (items.size() > shown) {
        out += " and " + std::to_string(items.size() - shown) + " more";
    }
    return out;
}

std::string suggestion(std::string_view word, const std::vector<std::string>& options,
                       std::string_view what) {
    // SCENE_FORMAT.md promises the nearest valid word for every unknown one, even a far one;
    // the full list follows, for when the nearest is not what was meant. A word too long to be
    // a slip gets only the list (Suggestions.h).
    std::string hint;
    if (const std::optional<Suggestion> best = suggest(word, options)) {
        hint = "did you mean " + inQuotes(best->word) + "? ";
        if (!best->note.empty()) {
            hint += "(" + best->note + ") ";
        }
    }
    return hint + std::string(what) + " are: " + joinQuoted(options);
}

std::string typeName(const json& value) {
    switch (value.type()) {
    case json::value_t::null:
        return "null";
    case json::value_t::boolean:
        return value.get<bool>() ? "true" : "false";
    case json::value_t::string: {
        // Cut between characters: a cut inside one is invalid UTF-8, which dump() refuses.
        const std::string text = truncateUtf8(value.get<std::string>(), 40);
        return "a string (" + json(text).dump(-1, ' ', false, json::error_handler_t::replace) + ")";
    }
    case json::value_t::array:
        return "an array of " + std::to_string(value.size()) +
               (value.size() == 1 ? " element" : " elements");
    case json::value_t::object:
        return "an object";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
        return "the number " + formatNumber(value.get<double>());
    default:
        return "an unsupported value";
    }
}

std::string rangeText(double min, bool minExclusive, double max) {
    const std::string low = (minExclusive ? "> " : ">= ") + formatNumber(min);
    if (std::isinf(max)) {
        return "must be " + low;
    }
    if (!minExclusive) {
        return "must be in [" + formatNumber(min) + ", " + formatNumber(max) + "]";
    }
    return "must be " + low + " and <= " + formatNumber(max);
}

} // namespace shadelab::scene::loader
