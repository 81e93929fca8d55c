// SPDX-License-Identifier: MIT
// shadelab models: every lighting model with its parameters and their defaults.

#include <cstdio>

#include "app/Commands.h"
#include "cli/Arguments.h"
#include "cli/ModelsListing.h"

namespace shadelab::app {

int modelsCommand(const Args& args) {
    const cli::Arguments parsed("models", args, {}, 0);
    if (parsed.wantsHelp()) {
        std::puts("usage: shadelab models\n\nLists the lighting models, what each computes, and "
                  "the material parameters it reads with their defaults, then every parameter "
                  "with its range and meaning. Use a name with 'render --model' or in a scene "
                  "file's \"model\" key.");
        return 0;
    }
    std::fputs(cli::modelsListing().c_str(), stdout);
    return 0;
}

} // namespace shadelab::app
