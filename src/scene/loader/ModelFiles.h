// SPDX-License-Identifier: MIT
#pragma once
// The files that a model names (an OBJ's material libraries, the images those name): every one
// is opened through this one function, which keeps it inside the model's folder. On disk that
// is geometry::readFileInside (no absolute path, no "..", no symbolic link, only a regular file
// within a size cap); for a model compiled into the binary, the embedded file of that relative
// path. A refusal is a geometry::FileReadError whose reason the caller words.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::scene::loader {

struct ModelFile {
    std::string key;            // "file:" and the path, or "embedded:" and the name
    std::filesystem::path path; // relative to the model's folder, normalised, for messages
    std::vector<std::uint8_t> bytes;
};

// `relative` as the model wrote it, with '/' separators, against `folder`: the model file's
// folder on disk, or its folder among the embedded files when `embedded`.
ModelFile readModelFile(const std::filesystem::path& folder, bool embedded,
                        const std::filesystem::path& relative, std::size_t maxBytes);

} // namespace shadelab::scene::loader
