// SPDX-License-Identifier: MIT
// shadelab scenes: the built-in scenes, with their size and what they contain.

#include <cstdio>

#include "app/Commands.h"
#include "cli/Arguments.h"
#include "scene/SceneLoader.h"

namespace shadelab::app {

int scenesCommand(const Args& args) {
    const cli::Arguments parsed("scenes", args, {}, 0);
    if (parsed.wantsHelp()) {
        std::puts("usage: shadelab scenes\n\nLists the scenes built into the binary. Their JSON "
                  "twins live in scenes/; render one with 'shadelab render NAME'.");
        return 0;
    }
    for (const scene::BuiltinScene& builtin : scene::builtinScenes()) {
        const scene::Scene s = scene::loadBuiltinScene(builtin.name);
        std::printf("%-14s %4dx%-4d %3zu object(s), %2zu light(s)  %s\n",
                    std::string(builtin.name).c_str(), s.size.width, s.size.height,
                    s.objects.size(), s.lights.lights().size(), s.description.c_str());
        // Objects that say what they show (the materials scene's), one line each.
        for (const scene::Object& object : s.objects) {
            if (!object.description.empty()) {
                std::printf("%-14s   %s: %s\n", "", object.name.c_str(),
                            object.description.c_str());
            }
        }
    }
    return 0;
}

} // namespace shadelab::app
