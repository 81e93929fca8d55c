// SPDX-License-Identifier: MIT
#include <algorithm>

#include "scene/SceneLoader.h"

namespace shadelab::scene {
namespace {

struct EmbeddedFile {
    std::string_view fileName;
    std::string_view contents;
};

constexpr EmbeddedFile embeddedScenes[] = {
#include "EmbeddedScenes.inc"
};

} // namespace

const std::vector<BuiltinScene>& builtinScenes() {
    static const std::vector<BuiltinScene> scenes = [] {
        std::vector<BuiltinScene> list;
        for (const EmbeddedFile& file : embeddedScenes) {
            std::string_view stem = file.fileName.substr(0, file.fileName.rfind('.'));
            list.push_back({stem, file.contents});
        }
        std::sort(list.begin(), list.end(),
                  [](const BuiltinScene& a, const BuiltinScene& b) { return a.name < b.name; });
        return list;
    }();
    return scenes;
}

Scene loadBuiltinScene(std::string_view name) {
    for (const BuiltinScene& scene : builtinScenes()) {
        if (scene.name == name) {
            // Named after the file it was embedded from, so a message points at scenes/.
            return parseScene(scene.json, "built-in scenes/" + std::string(name) + ".json", ".",
                              loader::AssetSource::Embedded);
        }
    }
    std::string known;
    for (const BuiltinScene& scene : builtinScenes()) {
        known += (known.empty() ? "" : ", ") + std::string(scene.name);
    }
    throw SceneError("'" + std::string(name) +
                     "' is neither a scene file nor a built-in scene; built-in scenes are: " +
                     known + " (see `shadelab scenes`)");
}

} // namespace shadelab::scene
