// SPDX-License-Identifier: MIT
// Making OBJ text safe for tinyobjloader (see ObjText.h).

#include "geometry/ObjText.h"

#include "geometry/FloatText.h"
#include "geometry/TextLines.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace shadelab::geometry {
namespace {

// Indices beyond this are refused: far more vertices than any file within the size limit has,
// and far from int's range, in which tinyobjloader's atoi and index arithmetic work.
constexpr long long maxIndex = 100'000'000;

[[noreturn]] void fail(std::size_t line, const std::string& what) {
    throw std::runtime_error("line " + std::to_string(line) + ": " + what);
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
            fail(line, shownWord(words[i]) +
                           " is out of range; coordinates must be finite and below 3.4e38");
        }
        if (result == Number::NotANumber) {
            fail(line, shownWord(words[i]) + " is not a number");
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
        fail(line, shownWord(part) + " is not a vertex index");
    }
    if (value == 0 || value > maxIndex || value < -maxIndex) {
        fail(line, "index " + shownWord(part) + " is out of range; OBJ indices count from 1 (or " +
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
                fail(line,
                     shownWord(vertex) + " has too many '/'; write v, v/vt, v//vn or v/vt/vn");
            }
            out += '/';
            start = slash + 1;
        }
    }
    out += '\n';
    return count - 2;
}

// A directive's name (TextLines.h: it may hold spaces), within maxObjNameBytes.
std::string restOfLine(std::string_view line, std::string_view directive, std::size_t lineNumber) {
    const std::string_view name = afterFirstWord(line);
    if (name.size() > maxObjNameBytes) {
        fail(lineNumber, "the " + std::string(directive) + " name is " +
                             std::to_string(name.size()) + " bytes long, more than the " +
                             std::to_string(maxObjNameBytes) + " allowed; shorten it");
    }
    return std::string(name);
}

// The parts in order of first appearance, and the one the faces now go to.
class PartTracker {
public:
    void name(std::string value) {
        current_.name = std::move(value);
        changed_ = true;
    }
    void material(std::string value) {
        current_.material = std::move(value);
        changed_ = true;
    }
    // Looked up only after a change, so a million faces in one part cost no string work.
    std::uint32_t index(ObjText& out) {
        if (!changed_) {
            return last_;
        }
        changed_ = false;
        std::string key = current_.name + '\0' + current_.material;
        const auto [it, added] =
            indices_.try_emplace(std::move(key), static_cast<std::uint32_t>(out.parts.size()));
        if (added) {
            out.parts.push_back(current_);
        }
        last_ = it->second;
        return last_;
    }

private:
    ObjPartKey current_;
    bool changed_ = true;
    std::uint32_t last_ = 0;
    std::unordered_map<std::string, std::uint32_t> indices_;
};

void addLibrary(ObjText& out, std::string file, std::size_t line) {
    if (file.empty()) {
        fail(line, "'mtllib' needs the name of a material file");
    }
    for (const ObjLibrary& known : out.libraries) {
        if (known.file == file) {
            return;
        }
    }
    out.libraries.push_back({std::move(file), line});
}

} // namespace

ObjText sanitizeObj(std::string_view text) {
    if (looksUtf16(text)) {
        throw std::runtime_error("the file is UTF-16 text; save it as UTF-8 (or ASCII) and try "
                                 "again");
    }
    ObjText result;
    result.text.reserve(text.size());
    std::uint32_t normals = 0, uvs = 0;
    PartTracker parts;
    forEachLine(text, [&](std::string_view line, std::size_t lineNumber) {
        const std::vector<std::string_view> words = lineWords(line);
        if (words.empty()) {
            return;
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
            result.faceParts.push_back(parts.index(result));
        } else if (words[0] == "o" || words[0] == "g") {
            parts.name(restOfLine(line, words[0], lineNumber));
        } else if (words[0] == "usemtl") {
            parts.material(restOfLine(line, words[0], lineNumber));
        } else if (words[0] == "mtllib") {
            addLibrary(result, restOfLine(line, words[0], lineNumber), lineNumber);
        }
        // Anything else is dropped: smoothing groups, weights, lines, points, free-form
        // geometry. None of it changes the triangles shadelab draws.
    });
    return result;
}

} // namespace shadelab::geometry
