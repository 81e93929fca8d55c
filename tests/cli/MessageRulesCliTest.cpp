// SPDX-License-Identifier: MIT
// The command line's messages follow the scene file's rules: "shadelab COMMAND: error: ...",
// a guess only when one is close, and a usage line that names every option the help explains.

#include <algorithm>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "RunShadelab.h"

namespace shadelab::testing {
namespace {

int lines(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(MessageRulesCli, UsageErrorsSayErrorLikeSceneErrors) {
    Sandbox sandbox;
    const RunResult option = sandbox.run({"render", "--sise", "8x8"});
    EXPECT_EQ(option.exitCode, 2);
    EXPECT_EQ(option.err.rfind("shadelab render: error: unknown option --sise; did you mean "
                               "--size? (see shadelab render --help)",
                               0),
              0u)
        << option.err;
    const RunResult value = sandbox.run({"render", "--model", "phogn"});
    EXPECT_EQ(value.err.rfind("shadelab render: error: --model 'phogn'", 0), 0u) << value.err;
    const RunResult command = sandbox.run({"rendr"});
    EXPECT_EQ(command.err.rfind("shadelab: error: unknown command 'rendr'", 0), 0u) << command.err;
    const RunResult scene = sandbox.run({"render", "nosuchscene.json"});
    EXPECT_EQ(scene.err.rfind("shadelab render: error: ", 0), 0u) << scene.err;
    EXPECT_EQ(sandbox.files(), std::vector<std::string>{});
}

TEST(MessageRulesCli, AFarOptionGetsNoGuess) {
    Sandbox sandbox;
    const RunResult r = sandbox.run({"render", "--frobnicate"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("unknown option --frobnicate"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST(MessageRulesCli, AByteColourIsWarnedAboutAndStillRenders) {
    Sandbox sandbox;
    sandbox.write("bytes.json", R"({"camera": {"eye": [0, 0, 4], "target": [0, 0, 0]},
"lights": [{"type": "point", "position": [2, 2, 2]}],
"objects": [{"mesh": "sphere", "material": {"rd": [200, 0, 0]}}]})");
    const RunResult r = sandbox.run({"render", "bytes.json", "--size", "32x24", "-o", "b.png"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.rfind("shadelab render: warning: bytes.json:3:", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("objects[0].material.rd: rd looks like 0–255; colours are linear 0–1"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(sandbox.files(), (std::vector<std::string>{"b.png", "bytes.json"}));
}

// Every "--option" that a command's help explains also appears in its usage lines (the text
// before the first blank line), so the usage line is never a partial list.
TEST(MessageRulesCli, EveryUsageLineNamesEveryOption) {
    Sandbox sandbox;
    for (const char* command :
         {"render", "animate", "pick", "view", "compare", "sweep", "pitfalls"}) {
        const RunResult help = sandbox.run({command, "--help"});
        ASSERT_EQ(help.exitCode, 0) << command;
        const std::size_t blank = help.out.find("\n\n");
        const std::string usage = help.out.substr(0, blank);
        std::istringstream rest(help.out.substr(blank));
        std::string line;
        while (std::getline(rest, line)) {
            // An option's own line: two spaces, then "--name". A line listing a family of
            // options ("--rd, --rs, --h, ...": every material parameter) is named in the usage
            // by an example and "...".
            if (line.rfind("  --", 0) != 0 || line.find(", --") != std::string::npos ||
                line.find(',') < line.find(' ', 2)) {
                continue;
            }
            const std::string option = line.substr(2, line.find_first_of(" =", 2) - 2);
            EXPECT_NE(usage.find(option), std::string::npos)
                << "shadelab " << command << " --help explains " << option
                << " but its usage line omits it:\n"
                << usage;
        }
    }
}

} // namespace
} // namespace shadelab::testing
