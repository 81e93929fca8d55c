// SPDX-License-Identifier: MIT
#pragma once
// The catalogue of each model's classic mistakes for `shadelab grade` (docs/exercises.md,
// "The catalogue"). Each one is the CPU reference with the mistake in place
// (reference/ReferenceMistake.h), so a failing file that matches one by the project's bounds
// is named by it.

#include <span>
#include <string_view>

#include "lighting/Material.h"
#include "reference/ReferenceMistake.h"

namespace shadelab::grade {

struct Mistake {
    std::string_view name;   // the verdict's words: "specular without the facing guard"
    std::string_view models; // the built-in models whose catalogue holds it, space-separated
    std::string_view how;    // one line, as a student writes it, for docs and --json
    reference::ReferenceMistake (*inPlace)(lighting::ModelId model);
};

std::span<const Mistake> mistakeCatalogue();
// The mistakes of `model`'s catalogue, in the catalogue's order.
bool inCatalogueOf(const Mistake& mistake, std::string_view model);

} // namespace shadelab::grade
