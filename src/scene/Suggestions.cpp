// SPDX-License-Identifier: MIT
#include "scene/Suggestions.h"

#include <algorithm>
#include <limits>

namespace shadelab::scene {
namespace {

std::string lower(std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) {
        return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    });
    return out;
}

// Words from other tools and textbooks for what the format spells differently. Spelling
// distance cannot find these ("shininess" is far from "h"), so they are looked up first. Each
// lists its meanings in order of preference; the first that is a candidate is suggested, so
// "intensity" is 'color' on a light and 'rd' in a material.
struct Synonym {
    std::string_view word;
    std::vector<std::string_view> meanings;
    std::string_view note;
};

const std::vector<Synonym>& synonyms() {
    static const std::vector<Synonym> table{
        {"shininess", {"h"}, "the shininess exponent is called 'h'"},
        {"exponent", {"h"}, "the shininess exponent is called 'h'"},
        {"intensity", {"color", "rd"}, ""},
        {"colour", {"color", "rd"}, ""},
        {"diffuse", {"rd"}, "the diffuse reflectance is 'rd'"},
        {"specular", {"rs"}, "the specular reflectance is 'rs'"},
        {"ambient", {"ra"}, "the ambient reflectance of a material is 'ra'"},
        {"position", {"eye"}, "a camera's position is its 'eye'"},
        {"lookat", {"target"}, ""},
        {"angle", {"degrees"}, ""},
        {"radians", {"degrees"}, "angles are written in degrees"},
        {"color", {"rd"}, "a material's diffuse colour is 'rd'"},
        {"spotlight", {"spot"}, ""},
        {"pointlight", {"point"}, ""},
        {"sun", {"directional"}, "a light from one direction, like the sun's, is 'directional'"},
        {"fov", {"fovY"}, ""},
        {"ggx", {"cook-torrance"}, "write \"model\": \"cook-torrance\", \"distribution\": \"ggx\""},
        {"beckmann",
         {"cook-torrance"},
         "write \"model\": \"cook-torrance\", \"distribution\": \"beckmann\""},
        {"blinn-phong", {"blinn"}, ""},
        {"smooth",
         {"gouraud", "phong"},
         "smooth shading is 'gouraud' (per vertex) or 'phong' (per pixel)"},
        {"pixel", {"phong"}, "per-pixel shading is 'phong'"},
        {"vertex", {"gouraud"}, "per-vertex shading is 'gouraud'"},
    };
    return table;
}

std::optional<Suggestion> synonymFor(std::string_view word,
                                     const std::vector<std::string>& candidates) {
    const std::string key = lower(word);
    for (const Synonym& synonym : synonyms()) {
        // A slip in a synonym is still that synonym ("shinyness"), for words long enough
        // that one edit does not turn one into another.
        const bool same = synonym.word == key ||
                          (synonym.word.size() >= 6 && editDistance(key, synonym.word) <= 1);
        if (!same) {
            continue;
        }
        for (std::string_view meaning : synonym.meanings) {
            if (std::find(candidates.begin(), candidates.end(), meaning) != candidates.end()) {
                return Suggestion{std::string(meaning), std::string(synonym.note)};
            }
        }
    }
    return std::nullopt;
}

// The one rule for "close": at most half of the longer word's characters are edited, ignoring
// the "--" of an option (which every candidate shares, so it would make any two look alike).
bool isClose(std::string_view word, std::string_view candidate, std::size_t distance) {
    const auto core = [](std::string_view w) {
        return w.size() - std::min<std::size_t>(w.find_first_not_of('-'), w.size());
    };
    return distance * 2 <= std::max(core(word), core(candidate));
}

} // namespace

std::size_t editDistance(std::string_view a0, std::string_view b0) {
    const std::string a = lower(a0);
    const std::string b = lower(b0);
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) {
        d[i][0] = i;
    }
    for (std::size_t j = 0; j <= b.size(); ++j) {
        d[0][j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[a.size()][b.size()];
}

std::optional<Suggestion> suggest(std::string_view word,
                                  const std::vector<std::string>& candidates) {
    if (candidates.empty() || word.size() > maxSuggestedWordBytes) {
        return std::nullopt;
    }
    if (std::optional<Suggestion> synonym = synonymFor(word, candidates)) {
        return synonym;
    }
    const std::string* best = nullptr;
    std::size_t bestDistance = std::numeric_limits<std::size_t>::max();
    for (const std::string& candidate : candidates) {
        // A candidate longer than the cap is never a mistyping of a short word worth the time.
        if (candidate.size() > maxSuggestedWordBytes) {
            continue;
        }
        const std::size_t distance = editDistance(word, candidate);
        if (distance < bestDistance) {
            bestDistance = distance;
            best = &candidate;
        }
    }
    // A guess more than half rewritten is no guess: "frobnicate" is not "tonemap", and
    // "dodecahedron" is not "sphere". Then the caller's list is the whole answer.
    if (best == nullptr || !isClose(word, *best, bestDistance)) {
        return std::nullopt;
    }
    return Suggestion{*best, ""};
}

std::string nearestWord(std::string_view word, const std::vector<std::string>& candidates) {
    const std::optional<Suggestion> s = suggest(word, candidates);
    return s ? s->word : std::string();
}

} // namespace shadelab::scene
