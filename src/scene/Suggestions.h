// SPDX-License-Identifier: MIT
#pragma once
// "Did you mean ...?": the nearest known word to a mistyped one, for every error message that
// names an unknown key, model, mesh, option or command.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::scene {

// Words longer than this get no suggestion: the edit distance costs time and memory that grow
// with the word, and no valid word is that long, so nothing useful would come of it.
inline constexpr std::size_t maxSuggestedWordBytes = 64;

// Edit distance with adjacent transpositions (optimal string alignment), case-insensitive:
// "materail" is one edit from "material", "FOVY" none from "fovY".
std::size_t editDistance(std::string_view a, std::string_view b);

struct Suggestion {
    std::string word; // one of the candidates
    std::string note; // why, for a synonym: "'ggx' is a distribution of 'cook-torrance'"; or ""
};

// The candidate meant by `word`: a well-known synonym first ("shininess" is 'h', "colour" is
// 'color'), when it is among the candidates; otherwise the nearest by edit distance, if it is
// close: at most half of the longer word edited. Nothing when no candidate is close, there are
// no candidates, or the word is longer than maxSuggestedWordBytes.
std::optional<Suggestion> suggest(std::string_view word,
                                  const std::vector<std::string>& candidates);

// suggest()'s word, or "" when it has none.
std::string nearestWord(std::string_view word, const std::vector<std::string>& candidates);

} // namespace shadelab::scene
