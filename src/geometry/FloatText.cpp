// SPDX-License-Identifier: MIT
#include "geometry/FloatText.h"

#include <charconv>

// libstdc++ (GCC 11+) announces floating-point <charconv> with this macro; libc++ 13 does not.
#if defined(__cpp_lib_to_chars)

namespace shadelab::geometry {

ParsedDouble parseDouble(const char* first, const char* last) {
    ParsedDouble out;
    const auto result = std::from_chars(first, last, out.value);
    out.end = result.ptr;
    out.error = result.ec;
    return out;
}

std::string shortestText(double value) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

} // namespace shadelab::geometry

#else

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace shadelab::geometry {

// strtod reads the "C" locale's numbers in the browser (emscripten has no other); it also
// takes what from_chars refuses (spaces, "+", hex), so those are refused first.
ParsedDouble parseDouble(const char* first, const char* last) {
    ParsedDouble out;
    out.end = first;
    const std::string text(first, last);
    if (text.empty() || text[0] == ' ' || text[0] == '+' || text[0] == '\t' ||
        text.find_first_of("xX") != std::string::npos) {
        out.error = std::errc::invalid_argument;
        return out;
    }
    char* end = nullptr;
    errno = 0;
    out.value = std::strtod(text.c_str(), &end);
    if (end == text.c_str()) {
        out.error = std::errc::invalid_argument;
        return out;
    }
    out.end = first + (end - text.c_str());
    if (errno == ERANGE && std::isinf(out.value)) {
        out.error = std::errc::result_out_of_range;
    }
    return out;
}

std::string shortestText(double value) {
    char buffer[64];
    for (int precision = 1; precision <= 17; ++precision) {
        std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
        if (std::strtod(buffer, nullptr) == value) {
            break;
        }
    }
    return buffer;
}

} // namespace shadelab::geometry

#endif
