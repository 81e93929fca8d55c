#pragma once
// "Did you mean ...?": the nearest known word to a mistyped one, for every error message that
// names an unknown key, model, mesh, option or command.

#include <string>
#include <string_view>
#include <vector>

namespace shadelab::scene {

// Edit distance with adjacent transpositions (optimal string alignment), case-insensitive:
// "materail" is one edit from "material", "FOVY" none from "fovY".
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate nearest to `word`; empty only when there are no candidates.
std::string nearestWord(std::string_view word, const std::vector<std::string>& candidates);

} // namespace shadelab::scene
