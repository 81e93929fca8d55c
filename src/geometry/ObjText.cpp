// Making OBJ text safe for tinyobjloader (see ObjText.h).

#include "geometry/ObjText.h"

#include "geometry/FloatText.h"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace shadelab::geometry {
namespace {

// Indices beyond this are refused: far more vertices than any file within the size limit has,
// and far from int's range, in which tinyobjloader's atoi and index arithmetic work.
constexpr long long maxIndex = 100'000'000;

[[noreturn]] void fail(std::size_t line, const std::string& what) {
    throw std::runtime_error("line " + std::to_string(line) + ": " + what);
}

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// The whitespace-separated tokens of one line, up to a comment.
std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i])) {
            ++i;
        }
        if (i >= line.size() || line[i] == '#') {
            break;
        }
        const std::size_t start = i;
        while (i < line.size() && !isSpace(line[i]) && line[i] != '#') {
            ++i;
        }
        out.push_back(line.substr(start, i - start));
    }
    return out;
}

// A word of the file as a message may show it: short and printable.
std::string shown(std::string_view word) {
    std::string out;
    for (char c : word.substr(0, 32)) {
        const auto u = static_cast<unsigned char>(c);
        out += u >= 0x20 && u < 0x7F ? c : '?';
    }
    return "'" + out + (word.size() > 32 ? "...'" : "'");
}

void appendNumber(std::string& out, std::string_view token, std::size_t line) {
    double value = 0.0;
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (!token.empty() && token.front() == '+') {
        ++first; // from_chars takes no plus sign; OBJ writers sometimes do
    }
    const ParsedDouble parsed = parseDouble(first, last);
    const char* end = parsed.end;
    const std::errc error = parsed.error;
    value = parsed.value;
    if (error == std::errc::result_out_of_range ||
        (error == std::errc() && end == last &&
         (!std::isfinite(value) || std::abs(value) > std::numeric_limits<float>::max()))) {
        fail(line, shown(token) + " is out of range; coordinates must be finite and below 3.4e38");
    }
    if (error != std::errc() || end != last) {
        fail(line, shown(token) + " is not a number");
    }
    out += ' ';
    out += shortestText(static_cast<double>(static_cast<float>(value)));
}

// "v x y z [w | r g b]" keeps x y z; "vn x y z"; "vt u [v [w]]" keeps u v.
void appendVector(std::string& out, const std::vector<std::string_view>& words, std::size_t keep,
                  std::size_t line) {
    if (words.size() < 1 + keep) {
        fail(line, "'" + std::string(words[0]) + "' needs " + std::to_string(keep) + " numbers");
    }
    out += words[0];
    for (std::size_t i = 1; i <= keep; ++i) {
        appendNumber(out, words[i], line);
    }
    out += '\n';
}

void appendIndex(std::string& out, std::string_view part, std::size_t line) {
    long long value = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (error != std::errc() || end != part.data() + part.size()) {
        fail(line, shown(part) + " is not a vertex index");
    }
    if (value == 0 || value > maxIndex || value < -maxIndex) {
        fail(line, "index " + shown(part) + " is out of range; OBJ indices count from 1 (or " +
                       "back from -1)");
    }
    out += std::to_string(value);
}

// "f v v v ...", each vertex v, v/vt, v//vn or v/vt/vn.
std::uint64_t appendFace(std::string& out, const std::vector<std::string_view>& words,
                         std::size_t line) {
    const std::size_t count = words.size() - 1;
    if (count < 3) {
        fail(line, "a face needs at least 3 vertices, got " + std::to_string(count));
    }
    if (count > maxPolygonVertices) {
        fail(line, "a face has " + std::to_string(count) + " vertices, more than the " +
                       std::to_string(maxPolygonVertices) +
                       " allowed; split the polygon or triangulate the model");
    }
    out += 'f';
    for (std::size_t i = 1; i < words.size(); ++i) {
        out += ' ';
        const std::string_view vertex = words[i];
        std::size_t start = 0;
        for (int part = 0; part < 3; ++part) {
            const std::size_t slash = vertex.find('/', start);
            const std::string_view piece =
                vertex.substr(start, slash == std::string_view::npos ? slash : slash - start);
            if (!piece.empty() || part == 0) {
                appendIndex(out, piece, line);
            }
            if (slash == std::string_view::npos) {
                break;
            }
            if (part == 2) {
                fail(line, shown(vertex) + " has too many '/'; write v, v/vt, v//vn or v/vt/vn");
            }
            out += '/';
            start = slash + 1;
        }
    }
    out += '\n';
    return count - 2;
}

} // namespace

ObjText sanitizeObj(std::string_view text) {
    ObjText result;
    result.text.reserve(text.size());
    std::size_t lineNumber = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t newline = text.find('\n', start);
        const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++lineNumber;
        const std::vector<std::string_view> words = tokens(line);
        if (words.empty()) {
            continue;
        }
        if (words[0] == "v") {
            appendVector(result.text, words, 3, lineNumber);
        } else if (words[0] == "vn") {
            appendVector(result.text, words, 3, lineNumber);
        } else if (words[0] == "vt") {
            appendVector(result.text, words, words.size() >= 3 ? 2 : 1, lineNumber);
        } else if (words[0] == "f") {
            result.triangles += appendFace(result.text, words, lineNumber);
        }
        // Anything else is dropped: materials, groups, smoothing, weights, lines, points,
        // free-form geometry. None of it changes the triangles shadelab draws.
    }
    return result;
}

} // namespace shadelab::geometry
