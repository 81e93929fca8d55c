// SPDX-License-Identifier: MIT
#pragma once
// The wording shared by the loader's error messages: how numbers, quoted words, lists, JSON
// values, ranges and "did you mean" hints are written, so every message says them alike.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace shadelab::scene::loader {

// The shortest text that reads back as the same double: 0.5, 1e+30, 3.
std::string formatNumber(double value);

// 'text'
std::string inQuotes(std::string_view text);

// 'a', 'b', 'c' (the first 24, then "and N more")
std::string joinQuoted(const std::vector<std::string>& items);

// "did you mean 'x'? valid ones are: ..." as the hint after an unknown word; `what` names the
// options, e.g. "valid keys here".
std::string suggestion(std::string_view word, const std::vector<std::string>& options,
                       std::string_view what);

// What a JSON value is, for "expected X, got Y": "a string (\"abc\")", "the number 2", ...
std::string typeName(const nlohmann::json& value);

// "must be >= 0", "must be in [0, 1]" or "must be > 0 and <= 1"; max may be infinity.
std::string rangeText(double min, bool minExclusive, double max);

} // namespace shadelab::scene::loader
