// SPDX-License-Identifier: MIT
// Reading the files a model names, inside its folder (see ModelFiles.h).

#include "scene/loader/ModelFiles.h"

#include "geometry/RegularFile.h"
#include "scene/loader/AssetReader.h"

namespace shadelab::scene::loader {

ModelFile readModelFile(const std::filesystem::path& folder, bool embedded,
                        const std::filesystem::path& relative, std::size_t maxBytes) {
    using geometry::FileReadError;
    ModelFile file{{}, relative.lexically_normal(), {}};
    if (!embedded) {
        const std::string bytes = geometry::readFileInside(folder, relative, maxBytes);
        file.key = "file:" + (folder / file.path).lexically_normal().string();
        file.bytes.assign(bytes.begin(), bytes.end());
        return file;
    }
    // The same rules as on disk, so a model behaves the same built in and copied out.
    file.path = geometry::confinedPath(relative);
    const std::string name = (folder / file.path).lexically_normal().generic_string();
    const std::vector<std::uint8_t>* bytes = embeddedAsset(name);
    if (bytes == nullptr) {
        throw FileReadError(FileReadError::Reason::NotFound,
                            "is not among the built-in files; add it under scenes/models/");
    }
    if (bytes->size() > maxBytes) {
        throw FileReadError(FileReadError::Reason::TooLarge, "is too large");
    }
    file.key = "embedded:" + name;
    file.bytes = *bytes;
    return file;
}

} // namespace shadelab::scene::loader
