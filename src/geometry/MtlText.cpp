// SPDX-License-Identifier: MIT
// Reading a material library (see MtlText.h).

#include "geometry/MtlText.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "geometry/FloatText.h"
#include "geometry/TextLines.h"

namespace shadelab::geometry {
namespace {

[[noreturn]] void fail(std::size_t line, const std::string& what) {
    throw std::runtime_error("line " + std::to_string(line) + ": " + what);
}

// MTL keys are written in mixed case by different exporters (map_Kd, map_kd, Map_Kd).
std::string lower(std::string_view word) {
    std::string out(word);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

std::optional<float> number(std::string_view word) {
    const char* first = word.data();
    const char* last = word.data() + word.size();
    if (!word.empty() && word.front() == '+') {
        ++first;
    }
    const ParsedDouble parsed = parseDouble(first, last);
    if (parsed.error != std::errc() || parsed.end != last || !std::isfinite(parsed.value) ||
        std::abs(parsed.value) > 3.0e38) {
        return std::nullopt;
    }
    return static_cast<float>(parsed.value);
}

float scalar(const std::vector<std::string_view>& words, std::size_t line) {
    const std::optional<float> value = words.size() == 2 ? number(words[1]) : std::nullopt;
    if (!value) {
        fail(line, "'" + std::string(words[0]) + "' needs one finite number");
    }
    return *value;
}

// "Kd r g b", or "Kd r" for a grey, as the format allows.
glm::vec3 colour(const std::vector<std::string_view>& words, std::size_t line) {
    const std::string what = "'" + std::string(words[0]) + "'";
    if (words.size() >= 2 && (lower(words[1]) == "spectral" || lower(words[1]) == "xyz")) {
        fail(line,
             what + " " + shownWord(words[1]) + " colours are not read; write the colour as r g b");
    }
    if (words.size() != 2 && words.size() != 4) {
        fail(line, what + " needs 3 numbers r g b (or 1 for a grey)");
    }
    glm::vec3 out{0.0f};
    for (std::size_t i = 1; i < words.size(); ++i) {
        const std::optional<float> value = number(words[i]);
        if (!value) {
            fail(line, what + ": " + shownWord(words[i]) + " is not a finite number");
        }
        out[static_cast<int>(i - 1)] = *value;
    }
    return words.size() == 2 ? glm::vec3(out.x) : out;
}

// The file a map statement names, after its options ("-s 2 2 1 -bm 0.5 wood.png"): each option
// takes a fixed number of values, except -o, -s and -t, which take one to three numbers.
std::string mapFile(std::string_view line, const std::vector<std::string_view>& words,
                    std::size_t lineNumber) {
    std::size_t i = 1;
    while (i < words.size() && words[i].size() > 1 && words[i][0] == '-') {
        const std::string option = lower(words[i]);
        ++i;
        if (option == "-o" || option == "-s" || option == "-t") {
            for (int k = 0; k < 3 && i < words.size() && number(words[i]); ++k) {
                ++i;
            }
        } else if (option == "-mm") {
            i += 2;
        } else if (option == "-blendu" || option == "-blendv" || option == "-bm" ||
                   option == "-boost" || option == "-cc" || option == "-clamp" ||
                   option == "-imfchan" || option == "-texres" || option == "-type") {
            i += 1;
        } else {
            fail(lineNumber,
                 "unknown option " + shownWord(option) + " of '" + std::string(words[0]) + "'");
        }
    }
    if (i >= words.size()) {
        fail(lineNumber, "'" + std::string(words[0]) + "' needs the name of an image file");
    }
    // The rest of the line, spaces included: file names may hold them.
    const auto at = static_cast<std::size_t>(words[i].data() - line.data());
    // afterFirstWord drops the statement itself, and the comment and spaces around the name.
    std::string file(afterFirstWord("map " + std::string(line.substr(at))));
    // Windows exporters write "textures\wood.png"; mainstream loaders read it as a folder.
    std::replace(file.begin(), file.end(), '\\', '/');
    return file;
}

bool isUnusedMap(const std::string& key) {
    return (key.rfind("map_", 0) == 0 && key != "map_kd") || key == "bump" || key == "norm" ||
           key == "disp" || key == "decal" || key == "refl";
}

} // namespace

std::vector<MtlMaterial> parseMtl(std::string_view text) {
    if (looksUtf16(text)) {
        throw std::runtime_error("the file is UTF-16 text; save it as UTF-8 (or ASCII) and try "
                                 "again");
    }
    std::vector<MtlMaterial> materials;
    forEachLine(text, [&](std::string_view line, std::size_t number) {
        const std::vector<std::string_view> words = lineWords(line);
        if (words.empty()) {
            return;
        }
        const std::string key = lower(words[0]);
        if (key == "newmtl") {
            materials.push_back({});
            materials.back().name = std::string(afterFirstWord(line));
            materials.back().line = number;
            return;
        }
        if (materials.empty()) {
            fail(number, "'" + std::string(words[0]) + "' comes before the first 'newmtl'");
        }
        MtlMaterial& m = materials.back();
        if (key == "ka") {
            m.ka = colour(words, number);
        } else if (key == "kd") {
            m.kd = colour(words, number);
        } else if (key == "ks") {
            m.ks = colour(words, number);
        } else if (key == "ns") {
            m.ns = scalar(words, number);
        } else if (key == "d") {
            // "d -halo 0.5" is a halo dissolve: the factor is the last word either way.
            m.opacity = scalar({words.front(), words.back()}, number);
        } else if (key == "tr") {
            m.opacity = 1.0f - scalar(words, number);
        } else if (key == "illum") {
            const float illum = scalar(words, number);
            if (!(illum >= 0.0f && illum <= 10.0f) || illum != std::floor(illum)) {
                fail(number, "'illum' must be a whole number from 0 to 10");
            }
            m.illum = static_cast<int>(illum);
        } else if (key == "map_kd") {
            m.mapKd = mapFile(line, words, number);
            m.mapKdLine = number;
        } else if (isUnusedMap(key) && std::find(m.unusedMaps.begin(), m.unusedMaps.end(),
                                                 std::string(words[0])) == m.unusedMaps.end()) {
            m.unusedMaps.emplace_back(words[0]);
        }
    });
    return materials;
}

} // namespace shadelab::geometry
