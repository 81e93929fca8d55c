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
    // The key is "file:" and the canonical path, or "embedded:" and the built-in's name.
    constexpr std::string_view onDisk = "file:";
    const std::string_view rest = std::string_view(key).substr(key.find(':') + 1);
    const std::filesystem::path path =
        key.starts_with(onDisk)
            ? std::filesystem::path(rest)
            : std::filesystem::path(std::string(builtinPrefix) + std::string(rest));
    // The file's own lines are named by a path the user can open from here.
    const std::string name =
        key.starts_with(onDisk) ? path.lexically_proximate(std::filesystem::current_path()).string()
                                : path.string();
    try {
        const std::string text(asset.bytes.begin(), asset.bytes.end());
        lighting::ModelFile parsed = lighting::parseModelFile(text, name);
        parsed.path = path;
        auto file = std::make_shared<const lighting::ModelFile>(std::move(parsed));
        modelFiles_.emplace(key, file);
        return file;
    } catch (const lighting::ModelFileError& e) {
        throw SceneError(e.what());
    }
}

} // namespace shadelab::scene::loader
