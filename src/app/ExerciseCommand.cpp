// SPDX-License-Identifier: MIT
// shadelab exercise MODEL [-o FILE] [--force]: a starter model file for the exercise of writing
// MODEL (docs/exercises.md). It never overwrites a file unless asked, since that file may be a
// student's work.

#include <cstdio>
#include <filesystem>

#include "app/Commands.h"
#include "cli/Arguments.h"
#include "grade/ExerciseText.h"
#include "io/PngFile.h"
#include "lighting/Registry.h"
#include "scene/Text.h"

namespace shadelab::app {

// The grading core (grade/, docs/architecture.md) is this command's vocabulary.
using namespace grade;
namespace {

const char* exerciseHelp =
    "usage: shadelab exercise MODEL [-o FILE.brdf] [--force]\n"
    "\n"
    "Writes a starter model file for the exercise of writing MODEL's lighting: its parameters\n"
    "with the built-in's names, ranges and defaults, the formula as a comment, and a lighting()\n"
    "that returns vec3(0.0), to be written. shadelab grade FILE --against MODEL checks it.\n"
    "\n"
    "  MODEL       one of the built-in models (see shadelab models)\n"
    "  -o FILE     where to write it; default: the standard output\n"
    "  --force     overwrite FILE if it exists (it may be a student's work)\n";

} // namespace

int exerciseCommand(const Args& args) {
    const cli::Arguments parsed("exercise", args, {{"--output", "-o"}, {"--force", "", false}}, 1);
    if (parsed.wantsHelp()) {
        std::fputs(exerciseHelp, stdout);
        return 0;
    }
    if (parsed.positionals().empty()) {
        throw cli::UsageError("exercise: name the MODEL to write, e.g. shadelab exercise phong");
    }
    std::vector<std::string> names;
    for (const lighting::ModelInfo& m : lighting::models()) {
        names.emplace_back(m.name);
    }
    const std::string name = cli::choice(parsed.positionals()[0], "MODEL", names);
    const std::string text = exerciseStarter(*lighting::findModel(name));
    const auto output = parsed.value("--output");
    if (!output) {
        std::fputs(text.c_str(), stdout);
        return 0;
    }
    if (std::filesystem::exists(*output) && !parsed.has("--force")) {
        throw cli::UsageError("exercise: " + *output +
                              " exists; it may be a student's work (give --force to replace it)");
    }
    io::writeFileAtomically(*output, text);
    std::printf("shadelab: wrote the %s exercise -> %s\n", name.c_str(),
                scene::escapeControls(*output).c_str());
    return 0;
}

} // namespace shadelab::app
