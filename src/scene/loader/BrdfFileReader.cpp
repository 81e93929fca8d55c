// SPDX-License-Identifier: MIT
// A material's model file (scene/loader/TextureReader.h, readModelFile): its bytes come through
// the AssetReader, so it is confined and capped as every file a scene names is.
#include <filesystem>
#include <string>

#include "scene/SceneLoader.h"
#include "scene/loader/TextureReader.h"

namespace shadelab::scene::loader {

std::shared_ptr<const lighting::ModelFile> TextureReader::readModelFile(const Validator& check,
                                                                        const Node& fileNode) {
    const std::string key = assets_.keyOf(check, fileNode);
    if (const auto it = modelFiles_.find(key); it != modelFiles_.end()) {
        return it->second;
    }
    const AssetReader::Asset asset = assets_.read(check, fileNode, "model file");
    // The file's own lines are named by a path the user can open from here.
    const std::string name =
        std::filesystem::path(key).lexically_proximate(std::filesystem::current_path()).string();
    try {
        const std::string text(asset.bytes.begin(), asset.bytes.end());
        auto file =
            std::make_shared<const lighting::ModelFile>(lighting::parseModelFile(text, name));
        modelFiles_.emplace(key, file);
        return file;
    } catch (const lighting::ModelFileError& e) {
        throw SceneError(e.what());
    }
}

} // namespace shadelab::scene::loader
