// The wording shared by the loader's error messages (see Messages.h).

#include "scene/loader/Messages.h"

#include <array>
#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

#include "scene/Suggestions.h"

namespace shadelab::scene::loader {

using nlohmann::json;

std::string formatNumber(double value) {
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

std::string inQuotes(std::string_view text) {
    return "'" + std::string(text) + "'";
}

std::string joinQuoted(const std::vector<std::string>& items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) {
        out += (i == 0 ? "" : ", ") + inQuotes(items[i]);
    }
    return out;
}

std::string suggestion(std::string_view word, const std::vector<std::string>& options,
                       std::string_view what) {
    // SCENE_FORMAT.md promises the nearest valid word for every unknown one, even a far one;
    // the full list follows, for when the nearest is not what was meant.
    std::string hint;
    if (const std::string best = nearestWord(word, options); !best.empty()) {
        hint = "did you mean " + inQuotes(best) + "? ";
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
        std::string text = value.get<std::string>();
        if (text.size() > 40) {
            text = text.substr(0, 37) + "...";
        }
        return "a string (" + json(text).dump() + ")";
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
