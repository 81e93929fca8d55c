// SPDX-License-Identifier: MIT
// Hostile input through the command line, as a user meets it: the built binary in a sandbox
// directory (tests/cli/RunShadelab.h). Items 1, 3, 4, 8 and --version. The whole suite runs
// under bounded.sh (CMakeLists.txt), which bounds every subprocess too.

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "RunShadelab.h"

namespace shadelab::testing {
namespace {

std::string sceneNamed(const std::string& nameJson, const std::string& transform = "[]") {
    return R"({"name": )" + nameJson +
           R"(, "size": [16, 16], "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
              "objects": [{"name": "spinner", "mesh": "sphere", "material": {}, "transform": )" +
           transform + "}]}\n";
}

bool printable(const std::string& text) {
    return std::none_of(text.begin(), text.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return (u < 0x20 && c != '\n') || u == 0x7F;
    });
}

TEST(CliHostile, ANameThatIsAPathStaysInTheWorkingDirectory) {
    for (const auto& [name, file] : std::vector<std::pair<std::string, std::string>>{
             {R"("../escaped")", "_._escaped.png"},
             {R"("/tmp/shadelab-absolute")", "_tmp_shadelab-absolute.png"},
             {R"("\u001b[2Jred\nline")", "__2Jred_line.png"}}) {
        Sandbox sandbox;
        sandbox.write("s.json", sceneNamed(name));
        const RunResult r = sandbox.run({"render", "s.json"});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        EXPECT_EQ(sandbox.files(), (std::vector<std::string>{file, "s.json"}));
        EXPECT_TRUE(printable(r.out)) << r.out;
        EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    }
    EXPECT_FALSE(std::filesystem::exists("/tmp/shadelab-absolute.png"));
}

TEST(CliHostile, ControlCharactersInAnErrorAreEscaped) {
    Sandbox sandbox;
    sandbox.write("s.json", R"({"name": 5, "\u001b]0;pwned\u0007": 1})");
    const RunResult r = sandbox.run({"render", "s.json", "-o", "out.png"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(printable(r.err)) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliHostile, NonFiniteTimeIsRefusedWithNoFile) {
    Sandbox sandbox;
    sandbox.write(
        "s.json",
        sceneNamed(R"("spin")", R"([{"spin": {"axis": [0, 1, 0], "degreesPerSecond": 45}}])"));
    const RunResult r = sandbox.run({"render", "s.json", "--time", "1e308", "-o", "out.png"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err.rfind("shadelab render: error: s.json: objects[0] ('spinner'): the model "
                          "matrix at t = 1e+308 s is not finite",
                          0),
              0u)
        << r.err;
    EXPECT_EQ(sandbox.files(), std::vector<std::string>{"s.json"});
}

TEST(CliHostile, CameraAtTheFloatLimitIsRefusedWithNoFile) {
    Sandbox sandbox;
    sandbox.write("s.json", R"({"camera": {"eye": [3e38, 0, 3e38], "target": [0, 0, 0]},
                                "objects": [{"mesh": "sphere", "material": {}}]})");
    const RunResult r = sandbox.run({"render", "s.json", "-o", "out.png"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(
        r.err.rfind("shadelab render: error: s.json: camera: the view matrix is not finite", 0), 0u)
        << r.err;
    EXPECT_EQ(sandbox.files(), std::vector<std::string>{"s.json"});
}

TEST(CliHostile, DeepNestingAndHugeKeysFailFastInOneLine) {
    Sandbox sandbox;
    sandbox.write("deep.json", std::string(100000, '['));
    RunResult r = sandbox.run({"render", "deep.json"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err.rfind("shadelab render: error: deep.json:1:65: [0][0]", 0), 0u) << r.err;

    sandbox.write("key.json", "{\"" + std::string(5 * 1024 * 1024, 'k') + "\": 1}");
    r = sandbox.run({"render", "key.json"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_LT(r.err.size(), 1000u);
    EXPECT_EQ(r.err.find("did you mean"), std::string::npos);
}

TEST(CliHostile, VersionIsPrintedNotSuggested) {
    Sandbox sandbox;
    const RunResult r = sandbox.run({"--version"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out.rfind("shadelab 1.", 0), 0u) << r.out; // the release of CHANGELOG.md
    EXPECT_EQ(r.err, "");
}

TEST(CliHostile, AHugeUnknownCommandGetsNoSuggestion) {
    Sandbox sandbox;
    const RunResult r = sandbox.run({std::string(100000, 'r')});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err.substr(0, 200);
    EXPECT_LT(r.err.size(), 300u);
}

} // namespace
} // namespace shadelab::testing
