// SPDX-License-Identifier: MIT
// The viewer reads a model file again when it changes on disk (docs/viewer.md, "Model
// files"), as F5 reads the scene: the new file is parsed and compiled on the side and put in
// place only when all of it worked, so a mistake leaves the last good picture on screen.

#include <cstdio>
#include <exception>
#include <string>

#include "lighting/ModelFile.h"
#include "viewer/Viewer.h"

namespace shadelab::viewer {

bool Viewer::reloadChangedModelFiles() {
    const auto changed = modelFiles_.changed(session_->modelFiles());
    for (const auto& file : changed) {
        Failure failure;
        try {
            const auto next = lighting::loadModelFile(file->path, file->fileName);
            failure = session_->replaceModelFile(file.get(), next);
            if (!failure) {
                history_.changeMaterials(
                    [&](lighting::Material& m) { carryOver(m, file.get(), next); });
            }
        } catch (const std::exception& e) {
            failure = std::string(e.what());
        }
        report(failure);
        if (!failure) {
            error_.clear();
            std::printf("shadelab view: reloaded %s\n", file->fileName.c_str());
        }
    }
    return !changed.empty();
}

} // namespace shadelab::viewer
