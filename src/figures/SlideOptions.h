// SPDX-License-Identifier: MIT
#pragma once
// The options that every slide figure (compare, sweep) reads the same way: --theme,
// --samples (4 by default), --preset and the material options.

#include "cli/Arguments.h"
#include "figures/CellMaterials.h"
#include "figures/ContactSheet.h"

namespace shadelab::figures {

struct SlideOptions {
    Theme theme = Theme::Dark;
    int samples = 4; // MSAA
    MaterialRecipe materials;
};

// Throws UsageError naming the option for a bad value.
SlideOptions parseSlideOptions(const cli::Arguments& parsed);

} // namespace shadelab::figures
