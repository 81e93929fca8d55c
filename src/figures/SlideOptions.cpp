// SPDX-License-Identifier: MIT
#include "figures/SlideOptions.h"

#include "figures/MaterialOptions.h"

namespace shadelab::figures {

SlideOptions parseSlideOptions(const cli::Arguments& parsed) {
    SlideOptions options;
    if (const auto text = parsed.value("--theme")) {
        options.theme = cli::choice(*text, "--theme", {"dark", "light"}) == "light" ? Theme::Light
                                                                                    : Theme::Dark;
    }
    options.samples = cli::parseSamples(parsed.value("--samples"), 4);
    options.materials.preset = parsed.has("--preset");
    options.materials.edit = parseMaterialEdit(parsed);
    return options;
}

} // namespace shadelab::figures
