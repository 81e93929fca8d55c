// SPDX-License-Identifier: MIT
#pragma once
// The scene-file loader for format 1 (docs/scene-format.md).
//
// Every validation rule of the format is enforced. A failure throws SceneError, whose message
// is one line: "FILE:LINE:COLUMN: PATH: what is wrong; how to fix it".

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "scene/ModelScene.h"
#include "scene/Scene.h"
#include "scene/loader/AssetReader.h"

namespace shadelab::scene {

class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Parses JSON text. `fileLabel` names it in messages; `baseDirectory` resolves mesh file paths,
// and texture paths too, which a built-in scene finds among the embedded files instead.
Scene parseScene(std::string_view json, const std::string& fileLabel,
                 const std::filesystem::path& baseDirectory,
                 loader::AssetSource assets = loader::AssetSource::Disk);

// Reads and parses a scene file.
Scene loadSceneFile(const std::filesystem::path& file);

// The scenes compiled into the binary (scenes/*.json).
struct BuiltinScene {
    std::string_view name; // the file's stem, e.g. "four-spheres"
    std::string_view json;
};
const std::vector<BuiltinScene>& builtinScenes();
Scene loadBuiltinScene(std::string_view name); // throws SceneError for an unknown name

// SCENE may be a path to a scene file, a model file (.obj, .gltf, .glb: its default scene,
// ModelScene.h) or the name of a built-in scene (docs/scene-format.md).
Scene loadScene(const std::string& pathOrName, const ModelSceneOptions& modelOptions = {});

// The largest texture or viewport size in pixels is checked by the renderer; the loader only
// requires 1 <= size. This is the ceiling the loader applies before any GL exists.
inline constexpr int maxImageDimension = 16384;

// The largest scene file read, in bytes. Parsing costs memory linear in the file, a few times
// its size; this keeps that bounded, with room for tens of thousands of objects.
inline constexpr std::size_t maxSceneFileBytes = 16u * 1024u * 1024u;

} // namespace shadelab::scene
