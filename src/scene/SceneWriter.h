// SPDX-License-Identifier: MIT
#pragma once
// Writes a Scene back as a format-1 scene file (the viewer's Ctrl+S), which the loader reads
// back to the same picture.
//
// The writer starts from the JSON the scene was loaded from (its file, or the built-in scene's
// text) and writes the current camera, ambient, lights and every object's material over it.
// So meshes, transforms and any key it does not itself know (a sky, a newer light's cone) are
// kept exactly as written, and only what the viewer can change is rewritten.

#include <optional>
#include <string>

#include "scene/Scene.h"

namespace shadelab::scene {

// The scene file's text. `size`, when given, replaces "size" (the window's framebuffer, so
// that `render` of the file makes the picture the window shows). Every relative file path
// becomes one that works from anywhere: a built-in scene's images become "builtin:" names of
// the files compiled into the binary (loader/AssetReader.h); every other path (a file scene's
// images, any OBJ mesh) becomes absolute. Throws SceneError when the scene's source JSON cannot
// be read, or its objects no longer match the scene's. `builtinFolder` is where a built-in
// scene's OBJ paths are made absolute against (the repository's scenes/, where its models lie
// on disk); without it, the working directory. `savedFile`, where the text will be written,
// names the scene after the file ("name" is its stem) and makes those paths relative to its
// folder instead of absolute, so the scene and its files can be moved or sent together.
std::string sceneToJson(const Scene& scene, std::optional<ImageSize> size = std::nullopt,
                        const std::optional<std::filesystem::path>& builtinFolder = std::nullopt,
                        const std::optional<std::filesystem::path>& savedFile = std::nullopt);

// sceneToJson(scene, size, nullopt, file) written to `file` atomically (no partial file on a
// failure; io::IoError names the file and why): render's and view's --save-scene.
void writeSceneFile(const Scene& scene, const std::filesystem::path& file,
                    std::optional<ImageSize> size = std::nullopt);

} // namespace shadelab::scene
