// Making OBJ text safe for tinyobjloader (see ObjText.h).

#include "geometry/ObjText.h"

#include "geometry/FloatText.h"

#include <algorithm>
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

enum class Number { Ok, OutOfRange, NotANumber };

// A float as written, or why it is none.
Number parseNumber(std::string_view token, float& value) {
    double parsed = 0.0;
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (!token.empty() && token.front() == '+') {
        ++first; // from_chars takes no plus sign; OBJ writers sometimes do
    }
    // parseDouble, not std::from_chars: the browser's libc++ has no floating-point charconv.
    const ParsedDouble result = parseDouble(first, last);
    const char* end = result.end;
    const std::errc error = result.error;
    parsed = result.value;
    if (error == std::errc::result_out_of_range ||
        (error == std::errc() && end == last &&
         (!std::isfinite(parsed) || std::abs(parsed) > std::numeric_limits<float>::max()))) {
        return Number::OutOfRange;
    }
    if (error != std::errc() || end != last) {
        return Number::NotANumber;
    }
    value = static_cast<float>(parsed);
    return Number::Ok;
}

void appendFloat(std::string& out, float value) {
    out += ' ';
    out += shortestText(static_cast<double>(static_cast<float>(value)));
}

// "v x y z [w | r g b]" keeps x y z: a position the file cannot do without, so a bad one is
// an error.
void appendPosition(std::string& out, const std::vector<std::string_view>& words,
                    std::size_t line) {
    if (words.size() < 4) {
        fail(line, "'v' needs 3 numbers");
    }
    out += 'v';
    for (std::size_t i = 1; i <= 3; ++i) {
        float value = 0.0f;
        const Number result = parseNumber(words[i], value);
        if (result == Number::OutOfRange) {
            fail(line,
                 shown(words[i]) + " is out of range; coordinates must be finite and below 3.4e38");
        }
        if (result == Number::NotANumber) {
            fail(line, shown(words[i]) + " is not a number");
        }
        appendFloat(out, value);
    }
    out += '\n';
}

// "vn x y z" or "vt u [v [w]]" (keeping u v). One that is not `keep` finite numbers is written
// as zeros, keeping the numbering, and returns false: the faces that use it do without.
bool appendAttribute(std::string& out, const std::vector<std::string_view>& words,
                     std::size_t keep) {
    float values[3] = {0.0f, 0.0f, 0.0f};
    bool good = words.size() >= 1 + keep;
    for (std::size_t i = 1; good && i <= keep; ++i) {
        good = parseNumber(words[i], values[i - 1]) == Number::Ok;
    }
    out += words[0];
    for (std::size_t i = 0; i < keep; ++i) {
        appendFloat(out, good ? values[i] : 0.0f);
    }
    out += '\n';
    return good;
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

// A UTF-16 file (with its byte-order mark, or ASCII with every other byte zero) reads as
// garbage byte by byte; saying so beats "no triangles".
bool looksUtf16(std::string_view text) {
    if (text.size() >= 2 &&
        ((text[0] == '\xFF' && text[1] == '\xFE') || (text[0] == '\xFE' && text[1] == '\xFF'))) {
        return true;
    }
    // Without a mark: in the first bytes, every other byte zero and the rest not.
    const std::size_t n = std::min<std::size_t>(text.size(), 64) & ~std::size_t{1};
    bool evenZero = n > 0, oddZero = n > 0, evenSet = n > 0, oddSet = n > 0;
    for (std::size_t i = 0; i < n; i += 2) {
        evenZero = evenZero && text[i] == '\0';
        evenSet = evenSet && text[i] != '\0';
        oddZero = oddZero && text[i + 1] == '\0';
        oddSet = oddSet && text[i + 1] != '\0';
    }
    return (evenZero && oddSet) || (oddZero && evenSet);
}

} // namespace

ObjText sanitizeObj(std::string_view text) {
    if (looksUtf16(text)) {
        throw std::runtime_error("the file is UTF-16 text; save it as UTF-8 (or ASCII) and try "
                                 "again");
    }
    if (text.starts_with("\xEF\xBB\xBF")) {
        text.remove_prefix(3); // a UTF-8 byte-order mark, as some Windows tools write
    }
    ObjText result;
    result.text.reserve(text.size());
    std::size_t lineNumber = 0;
    std::size_t start = 0;
    std::uint32_t normals = 0, uvs = 0;
    while (start < text.size()) {
        // A line ends at LF, CR (old Mac OS) or CRLF (Windows).
        const std::size_t newline = text.find_first_of("\r\n", start);
        const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        if (end < text.size() && text[end] == '\r' && start < text.size() && text[start] == '\n') {
            ++start;
        }
        ++lineNumber;
        const std::vector<std::string_view> words = tokens(line);
        if (words.empty()) {
            continue;
        }
        if (words[0] == "v") {
            appendPosition(result.text, words, lineNumber);
        } else if (words[0] == "vn") {
            if (!appendAttribute(result.text, words, 3)) {
                result.badNormals.push_back(normals);
            }
            ++normals;
        } else if (words[0] == "vt") {
            if (!appendAttribute(result.text, words, words.size() >= 3 ? 2 : 1)) {
                result.badUvs.push_back(uvs);
            }
            ++uvs;
        } else if (words[0] == "f") {
            result.triangles += appendFace(result.text, words, lineNumber);
            result.faceSizes.push_back(static_cast<std::uint32_t>(words.size() - 1));
            result.faceLines.push_back(lineNumber);
        }
        // Anything else is dropped: materials, groups, smoothing, weights, lines, points,
        // free-form geometry. None of it changes the triangles shadelab draws.
    }
    return result;
}

} // namespace shadelab::geometry
