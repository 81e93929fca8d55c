// SPDX-License-Identifier: MIT
// Reading a material library (see MtlText.h).

#include "geometry/MtlText.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/TextLines.h"

namespace shadelab::geometry {
namespace {

[[noreturn]] void fail(std::size_t line, const std::string& what) {
    throw std::runtime_error("line " + std::to_string(line) + ": " + what);
}

float scalar(const std::vector<std::string_view>& words, std::size_t line) {
    const std::optional<float> value = words.size() == 2 ? mtlNumber(words[1]) : std::nullopt;
    if (!value) {
        fail(line, "'" + std::string(words[0]) + "' needs one finite number");
    }
    return *value;
}

// "Kd r g b", or "Kd r" for a grey, as the format allows.
glm::vec3 colour(const std::vector<std::string_view>& words, std::size_t line) {
    const std::string what = "'" + std::string(words[0]) + "'";
    if (words.size() >= 2 && (lowerWord(words[1]) == "spectral" || lowerWord(words[1]) == "xyz")) {
        fail(line,
             what + " " + shownWord(words[1]) + " colours are not read; write the colour as r g b");
    }
    if (words.size() != 2 && words.size() != 4) {
        fail(line, what + " needs 3 numbers r g b (or 1 for a grey)");
    }
    glm::vec3 out{0.0f};
    for (std::size_t i = 1; i < words.size(); ++i) {
        const std::optional<float> value = mtlNumber(words[i]);
        if (!value) {
            fail(line, what + ": " + shownWord(words[i]) + " is not a finite number");
        }
        out[static_cast<int>(i - 1)] = *value;
    }
    return words.size() == 2 ? glm::vec3(out.x) : out;
}

// Keeps `map` in `slot`; a map it replaces that names another file is listed as not drawn.
void keep(MtlMap map, MtlMap& slot, std::vector<MtlMap>& replaced) {
    if (slot && slot.file != map.file) {
        replaced.push_back(std::move(slot));
    }
    slot = std::move(map);
}

bool isUnusedMap(const std::string& key) {
    return (key.rfind("map_", 0) == 0 && key != "map_kd" && key != "map_ks" && key != "map_ns" &&
            key != "map_d" && key != "map_bump") ||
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
        const std::string key = lowerWord(words[0]);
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
            keep(parseMtlMap(line, words, number), m.mapKd, m.replaced);
        } else if (key == "map_ks") {
            keep(parseMtlMap(line, words, number), m.mapKs, m.replaced);
        } else if (key == "map_ns") {
            keep(parseMtlMap(line, words, number), m.mapNs, m.replaced);
        } else if (key == "map_d") {
            keep(parseMtlMap(line, words, number), m.mapD, m.replaced);
        } else if (key == "norm") {
            keep(parseMtlMap(line, words, number), m.bump, m.replaced);
        } else if (key == "map_bump" || key == "bump") {
            // `norm` names a normal map for certain; a bump map beside it is not drawn.
            MtlMap map = parseMtlMap(line, words, number);
            if (lowerWord(m.bump.statement) == "norm") {
                if (map.file != m.bump.file) {
                    m.replaced.push_back(std::move(map));
                }
            } else {
                keep(std::move(map), m.bump, m.replaced);
            }
        } else if (isUnusedMap(key) && std::find(m.unusedMaps.begin(), m.unusedMaps.end(),
                                                 std::string(words[0])) == m.unusedMaps.end()) {
            m.unusedMaps.emplace_back(words[0]);
        }
    });
    return materials;
}

} // namespace shadelab::geometry
