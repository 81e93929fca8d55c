// SPDX-License-Identifier: MIT
#pragma once
// Shared by the hostile-input tests: a scratch directory, and the one-line error of a scene.
// Time and memory are not asserted here: CTest runs each case under bounded.sh, which kills
// it past its time or address-space bound (tests/hostile/CMakeLists.txt).

#include <filesystem>
#include <string>

namespace shadelab::hostile {

class ScratchDir {
public:
    ScratchDir();
    ~ScratchDir();
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    const std::filesystem::path& path() const { return dir_; }
    std::filesystem::path write(const std::string& name, const std::string& contents) const;

private:
    std::filesystem::path dir_;
};

// A valid scene around one objects line (and optional extra top-level members).
std::string sceneWith(const std::string& objects, const std::string& extra = "",
                      const std::string& camera = R"({"eye": [0, 0, 5], "target": [0, 0, 0]})");

// The SceneError message of parsing `text` as "bad.json" in `base`, or "" (and a failure)
// when it loads.
std::string loadError(const std::string& text, const std::filesystem::path& base = ".");

// Checks that `message` starts with `prefix`, holds every fragment, and is one printable line:
// no newline, no ESC, no other control character.
void expectMessage(const std::string& message, const std::string& prefix,
                   std::initializer_list<std::string> fragments);

} // namespace shadelab::hostile
