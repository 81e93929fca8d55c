// SPDX-License-Identifier: MIT
// shadelab: the lighting and shading models of a computer-graphics course, rendered headless
// to PNG or in an interactive window. This file only dispatches to the subcommands.

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/Commands.h"
#include "app/MemoryPolicy.h"
#include "cli/Arguments.h"
#include "figures/FigureCommands.h"
#include "scene/Text.h"
#include "viewer/ViewCommand.h"

namespace {

struct Command {
    const char* name;
    const char* summary;
    int (*run)(const shadelab::app::Args&);
};

const std::vector<Command>& commandTable() {
    using namespace shadelab::app;
    static const std::vector<Command> table{
        {"render", "render a scene to a PNG file, headless", renderCommand},
        {"animate", "render a scene over time to numbered PNGs, a GIF or an MP4", animateCommand},
        {"scenes", "list the built-in scenes", scenesCommand},
        {"pick", "say which object is seen at a pixel, and where", pickCommand},
        {"models", "list the lighting models, their parameters and defaults", modelsCommand},
        {"view", "open the interactive viewer (needs a display)", shadelab::viewer::viewCommand},
        {"compare", "render a grid of lighting models x shading modes to one PNG",
         shadelab::figures::compareCommand},
        {"sweep", "render one model with one parameter at several values, in a row",
         shadelab::figures::sweepCommand},
        {"plot", "plot cos^h shininess curves or a BRDF lobe (SVG or PNG)",
         shadelab::figures::plotCommand},
        {"pitfalls", "render the lecture's classic mistakes beside their fixes",
         shadelab::figures::pitfallsCommand},
        {"bench", "measure frame times (Google Benchmark)", benchCommand},
    };
    return table;
}

void printHelp() {
    std::printf("shadelab: classic lighting and shading models, rendered and checked\n\n"
                "usage: shadelab COMMAND [OPTIONS]\n\ncommands:\n");
    for (const Command& c : commandTable()) {
        std::printf("  %-10s %s\n", c.name, c.summary);
    }
    std::printf("\nexamples:\n"
                "  shadelab render                          the lecture's four spheres -> "
                "four-spheres.png\n"
                "  shadelab render four-spheres --model blinn --shading gouraud -o blinn.png\n"
                "  shadelab render scenes/triangle.json --size 320x240\n"
                "  shadelab animate triangle --to 7.2 --fps 25 -o triangle.gif\n\n"
                "Run 'shadelab COMMAND --help' for a command's options.\n"
                "Also: shadelab --version (the version, the GL renderer, the licences);\n"
                "      shadelab completion bash (a bash completion script).\n");
}

} // namespace

int main(int argc, char** argv) {
    shadelab::app::keepFreedMemoryForReuse();
    const std::vector<std::string> all(argv + 1, argv + argc);
    if (all.empty() || all[0] == "--help" || all[0] == "-h" || all[0] == "help") {
        printHelp();
        return all.empty() ? 2 : 0;
    }
    const std::vector<std::string> rest(all.begin() + 1, all.end());
    if (all[0] == "--version" || all[0] == "-V" || all[0] == "version") {
        return shadelab::app::versionCommand(rest);
    }
    if (all[0] == "completion") {
        std::vector<std::string> names;
        for (const Command& c : commandTable()) {
            names.push_back(c.name);
        }
        return shadelab::app::completionCommand(rest, names);
    }
    for (const Command& c : commandTable()) {
        if (all[0] == c.name) {
            try {
                return c.run(rest);
            } catch (const shadelab::cli::UsageError& e) {
                // Every error reads "shadelab COMMAND: error: ...", a usage mistake as much as a
                // scene's; helpers shared by several commands cannot know which one they serve,
                // and some name it themselves ("render: unknown option"), so it is set here.
                // A message may name a subcommand too ("plot lobe: --model ..."); that name
                // stays before "error:".
                std::string message = e.what();
                std::string name = c.name;
                const std::size_t colon = message.find(':');
                if (message.rfind(name, 0) == 0 && colon != std::string::npos &&
                    (message[name.size()] == ':' || message[name.size()] == ' ') &&
                    message.find_first_of("'\"", name.size()) > colon) {
                    name = message.substr(0, colon);
                    message.erase(0, message.find_first_not_of(' ', colon + 1));
                }
                std::fprintf(stderr, "shadelab %s: error: %s\n", name.c_str(),
                             shadelab::scene::escapeControls(message).c_str());
                return 2;
            } catch (const std::exception& e) {
                // Messages quote input (names, paths, words); whatever they hold, the terminal
                // gets one line of printable text.
                std::fprintf(stderr, "shadelab %s: error: %s\n", c.name,
                             shadelab::scene::escapeControls(e.what()).c_str());
                return 1;
            }
        }
    }
    std::vector<std::string> names;
    for (const Command& c : commandTable()) {
        names.push_back(c.name);
    }
    const std::string best = shadelab::cli::nearest(all[0], names);
    const std::string hint = best.empty() ? "" : "did you mean '" + best + "'? ";
    std::fprintf(stderr, "shadelab: error: unknown command '%s'; %s(see shadelab --help)\n",
                 shadelab::scene::printableWord(all[0]).c_str(), hint.c_str());
    return 2;
}
