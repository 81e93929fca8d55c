// SPDX-License-Identifier: MIT
#pragma once
// Doubles to and from text, locale-free, as std::from_chars / std::to_chars do them. Debian's
// emscripten ships libc++ 13, which has those only for integers, so the browser build takes a
// strtod / "%.17g" path with the same results (FloatText.cpp); the desktop keeps <charconv>.

#include <string>
#include <string_view>
#include <system_error>

namespace shadelab::geometry {

struct ParsedDouble {
    double value = 0.0;
    const char* end = nullptr; // one past the last character used
    std::errc error{};         // invalid_argument or result_out_of_range, as from_chars
};

// No leading whitespace or plus sign, as std::from_chars.
ParsedDouble parseDouble(const char* first, const char* last);
// The shortest text that reads back as the same double, as std::to_chars.
std::string shortestText(double value);

} // namespace shadelab::geometry
