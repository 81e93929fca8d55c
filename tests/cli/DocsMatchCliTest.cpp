// SPDX-License-Identifier: MIT
// docs/scene-format.md and the README against the program (issue 31, point 7): every whole
// scene shown renders, and every documented message of the FILE:LINE:COL form is what the
// loader prints for a scene made to have that mistake, so the page and the program cannot
// drift apart. A message added to the page needs its case here; one whose words change on
// either side fails.

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "RunShadelab.h"

namespace shadelab::testing {
namespace {

const std::filesystem::path repository = SHADELAB_SOURCE_DIR;

struct Fenced {
    std::vector<std::string> jsonBlocks;
    std::vector<std::string> lines; // lines of the plain ``` blocks
};

Fenced fencedBlocks(const std::filesystem::path& page) {
    std::ifstream in(page);
    EXPECT_TRUE(in) << page;
    Fenced out;
    std::string line, block, kind;
    bool inside = false;
    while (std::getline(in, line)) {
        const std::string trimmed = line.substr(std::min(line.find_first_not_of(' '), line.size()));
        if (trimmed.rfind("```", 0) == 0) {
            if (inside && kind == "json") {
                out.jsonBlocks.push_back(block);
            }
            inside = !inside;
            kind = inside ? trimmed.substr(3) : "";
            block.clear();
            continue;
        }
        if (inside) {
            block += line + "\n";
            if (kind.empty()) {
                out.lines.push_back(trimmed);
            }
        }
    }
    return out;
}

// A scene made to have one documented mistake: its file as the page names it, its text, and
// the files it needs beside it (sandbox name <- repository path).
struct Case {
    std::string label;
    std::string scene;
    std::map<std::string, std::string> files;
};

std::vector<Case> cases() {
    const std::string camera = R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0]})";
    const std::string obj = "tests/data/obj-models/";
    const std::string gltf = "tests/data/gltf-models/";
    const std::map<std::string, std::string> vase{{"models/vase.obj", "scenes/models/vase.obj"}};
    const auto model = [&](const std::string& label, const std::string& file,
                           std::map<std::string, std::string> files) {
        return Case{label,
                    "{" + camera + ",\n \"objects\": [{\"mesh\": {\"file\": \"" + file +
                        "\"}, \"material\": {}}]}",
                    std::move(files)};
    };
    const std::string objects = "{" + camera + ",\n \"objects\": [\n";
    return {
        {"x.json",
         objects +
             R"(  {"material": {}, "mesh": {"file": "models/vase.obj", "normals": "smoth"}}]})",
         vase},
        {"x.json",
         objects +
             R"(  {"material": {}, "mesh": {"normals": "smooth", "file": "models/vase.obj", "creaseDegrees": 200}}]})",
         vase},
        {"x.json",
         objects +
             R"(  {"mesh": {"creaseDegrees": 30, "file": "models/vase.obj"}, "material": {}}]})",
         vase},
        model("escape.json", "escape.obj", {{"escape.obj", obj + "escape.obj"}}),
        model("absolute.json", "absolute.obj", {{"absolute.obj", obj + "absolute.obj"}}),
        model("bad-kd.json", "bad-kd.obj",
              {{"bad-kd.obj", obj + "bad-kd.obj"}, {"bad-kd.mtl", obj + "bad-kd.mtl"}}),
        model("m.json", "bad-bm.obj",
              {{"bad-bm.obj", obj + "bad-bm.obj"}, {"bad-bm.mtl", obj + "bad-bm.mtl"}}),
        model("m.json", "bad-option.obj",
              {{"bad-option.obj", obj + "bad-option.obj"},
               {"bad-option.mtl", obj + "bad-option.mtl"}}),
        model("m.json", "escape-map.obj",
              {{"escape-map.obj", obj + "escape-map.obj"},
               {"escape-map.mtl", obj + "escape-map.mtl"}}),
        model("m.json", "escape.gltf", {{"escape.gltf", gltf + "escape.gltf"}}),
        model("m.json", "bad-index.gltf", {{"bad-index.gltf", gltf + "bad-index.gltf"}}),
        model("m.json", "two-parents.gltf", {{"two-parents.gltf", gltf + "two-parents.gltf"}}),
        {"x.json",
         objects + "  {\"material\": {},\n   \"mesh\": {\"type\": \"sphere\", \"slices\": 4096, "
                   "\"stacks\": 4096}}]}",
         {}},
        {"scenes/x.json",
         R"({
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
  "objects": [
    {"mesh": "sphere", "material": {}},
    {"mesh": "sphere", "material": {}},
    {
      "mesh": "sphere",
      "material": {
        "model": "phong",
        "rd": 0.5,
        "rs": 0.5,
        "h": -3
      }
    }
  ]
})",
         {}},
        {"scenes/x.json",
         R"({
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
  "objects": [
    {
      "mesh": "sphere",
      "materail": {}
    }
  ]
})",
         {}},
        {"scenes/x.json",
         R"({
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
  "objects": [
    {"mesh": "sphere",
     "material": {"model": "phogn"}}
  ]
})",
         {}},
        {"scenes/x.json",
         R"({
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
  "materials": {"lecture-blue": {}, "red": {"rd": [1, 0, 0]}},
  "objects": [{"mesh": "sphere", "material": "lecture-blu"}]
})",
         {}},
        {"scenes/x.json",
         R"({
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "fovY": "60"},
  "objects": [{"mesh": "sphere", "material": {}}]
})",
         {}},
        {"scenes/x.json",
         R"({
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
  "format": 2,
  "objects": [{"mesh": "sphere", "material": {}}]
})",
         {}},
        {"scenes/x.json",
         R"({
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
  "objects": [
    {
      "material": {},
      "mesh":
        {"file": "models/missing.obj"}
    }
  ]
})",
         {}},
        {"scenes/x.json",
         R"({
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}
  "objects": []
})",
         {}},
        {"broken.json",
         R"({
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
  "objects": [
    {
      "mesh": "sphere",
      "material": {"model": "phong", "rd": 0.5, "rs": 0.5, "h": -3}
    }
  ]
})",
         {}},
    };
}

// The lines of the FILE:LINE:COL: form in a page's plain blocks, with the command's prefix
// ("shadelab render: error: ") taken off where it is shown.
std::set<std::string> documentedMessages(const std::filesystem::path& page) {
    const std::regex located(R"(^(shadelab render: error: )?([^ :]+\.json:[0-9]+:[0-9]+: .*)$)");
    std::set<std::string> out;
    for (const std::string& line : fencedBlocks(page).lines) {
        std::smatch match;
        if (std::regex_match(line, match, located)) {
            out.insert(match[2]);
        }
    }
    return out;
}

TEST(DocsMatch, EveryDocumentedMessageIsWhatTheLoaderPrints) {
    std::set<std::string> printed;
    for (const Case& c : cases()) {
        Sandbox sandbox;
        const std::filesystem::path folder = (sandbox.dir() / c.label).parent_path();
        std::filesystem::create_directories(folder);
        for (const auto& [name, source] : c.files) {
            std::filesystem::create_directories((folder / name).parent_path());
            std::filesystem::copy_file(repository / source, folder / name);
        }
        sandbox.write(c.label, c.scene);
        const RunResult r = sandbox.run({"render", c.label, "-o", "out.png"});
        EXPECT_EQ(r.exitCode, 1) << c.scene;
        const std::string prefix = "shadelab render: error: ";
        ASSERT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
        ASSERT_EQ(r.err.back(), '\n');
        printed.insert(r.err.substr(prefix.size(), r.err.size() - prefix.size() - 1));
    }
    std::set<std::string> documented;
    for (const char* page : {"docs/scene-format.md", "README.md"}) {
        const std::set<std::string> lines = documentedMessages(repository / page);
        documented.insert(lines.begin(), lines.end());
    }
    for (const std::string& line : documented) {
        EXPECT_EQ(printed.count(line), 1u) << "documented, but no case prints it:\n" << line;
    }
    for (const std::string& line : printed) {
        EXPECT_EQ(documented.count(line), 1u) << "printed by a case, but not documented:\n" << line;
    }
}

TEST(DocsMatch, EveryWholeSceneOnThePageRenders) {
    const Fenced page = fencedBlocks(repository / "docs/scene-format.md");
    Sandbox sandbox;
    // What the examples name beside them.
    std::filesystem::copy_file(repository / "tests/data/gltf-models/cube.glb",
                               sandbox.dir() / "cube.glb");
    int scenes = 0;
    for (const std::string& block : page.jsonBlocks) {
        if (block.rfind("{", 0) != 0 || block.find("\"objects\"") == std::string::npos ||
            block.find("\"camera\"") == std::string::npos) {
            continue; // a fragment: one object, one light, one key
        }
        ++scenes;
        sandbox.write("example.json", block);
        const RunResult r =
            sandbox.run({"render", "example.json", "--size", "64x36", "-o", "example.png"});
        EXPECT_EQ(r.exitCode, 0) << r.err << block;
        EXPECT_TRUE(std::filesystem::exists(sandbox.dir() / "example.png")) << block;
        std::filesystem::remove(sandbox.dir() / "example.png");
    }
    EXPECT_GE(scenes, 3);
}

} // namespace
} // namespace shadelab::testing
