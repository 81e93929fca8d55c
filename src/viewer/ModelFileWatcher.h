// SPDX-License-Identifier: MIT
#pragma once
// Which of the scene's model files have changed on disk (docs/viewer.md, "Model files"): the
// viewer asks every frame, and at rest every pollSeconds, and reads a changed file again.
// A file is known by its path and its modification time; one seen for the first time is only
// noted, so loading a scene reloads nothing. No GL here, so it is tested without a window.

#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "lighting/ModelFile.h"

namespace shadelab::viewer {

class ModelFileWatcher {
public:
    // How often an untouched window looks at its model files.
    static constexpr double pollSeconds = 0.25;

    // The files of `files` (each once, by path) whose modification time is not the one the
    // last call saw. A file that cannot be read now (deleted while being saved) is not a
    // change: the next look, once it is back, sees its new time. Files without a path on disk
    // (built in, or bare text) are never changed.
    std::vector<std::shared_ptr<const lighting::ModelFile>>
    changed(const std::vector<std::shared_ptr<const lighting::ModelFile>>& files);

private:
    std::map<std::filesystem::path, std::filesystem::file_time_type> seen_;
};

} // namespace shadelab::viewer
