// SPDX-License-Identifier: MIT
// Reading the files a scene names (see AssetReader.h).

#include "scene/loader/AssetReader.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <system_error>

#include "geometry/RegularFile.h"
#include "scene/Text.h"

namespace shadelab::scene::loader {
namespace {

struct EmbeddedAsset {
    const char* name;
    const unsigned char* bytes;
    std::size_t size;
};

#include "EmbeddedAssets.inc" // defines embeddedAssets[], made by cmake/EmbedBinary.cmake

} // namespace

namespace {

const std::map<std::string, std::vector<std::uint8_t>>& allEmbedded() {
    static const std::map<std::string, std::vector<std::uint8_t>> assets = [] {
        std::map<std::string, std::vector<std::uint8_t>> map;
        for (const EmbeddedAsset& asset : embeddedAssets) {
            map.emplace(asset.name,
                        std::vector<std::uint8_t>(asset.bytes, asset.bytes + asset.size));
        }
        return map;
    }();
    return assets;
}

bool isBuiltin(const std::string& name) {
    return name.rfind(builtinPrefix, 0) == 0;
}

std::filesystem::path& lazyFolder() {
    static std::filesystem::path folder = "/builtin";
    return folder;
}

// The lazy files read so far: read once, kept as the embedded ones are.
std::map<std::string, std::vector<std::uint8_t>>& fetched() {
    static std::map<std::string, std::vector<std::uint8_t>> files;
    return files;
}

bool isLazy(const std::string& relativePath) {
    const std::vector<std::string>& names = lazyAssetNames();
    return std::find(names.begin(), names.end(), relativePath) != names.end();
}

} // namespace

AssetNotFetched::AssetNotFetched(const std::string& relativePath)
    : std::runtime_error("the built-in file " + relativePath + " is not fetched yet"),
      path_(relativePath) {}

const std::vector<std::string>& lazyAssetNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> list;
        for (const char* name : lazyAssets) {
            if (*name != '\0') {
                list.emplace_back(name);
            }
        }
        return list;
    }();
    return names;
}

void setLazyAssetFolder(std::filesystem::path folder) {
    lazyFolder() = std::move(folder);
    fetched().clear();
}

std::vector<std::string> lazyAssetsMissing(std::string_view text) {
    std::vector<std::string> missing;
    for (const std::string& name : lazyAssetNames()) {
        std::error_code ec;
        if (text.find(name) != std::string_view::npos &&
            !std::filesystem::is_regular_file(lazyFolder() / name, ec)) {
            missing.push_back(name);
        }
    }
    return missing;
}

const std::vector<std::uint8_t>* embeddedAsset(const std::string& relativePath) {
    if (const auto it = allEmbedded().find(relativePath); it != allEmbedded().end()) {
        return &it->second;
    }
    if (!isLazy(relativePath)) {
        return nullptr;
    }
    if (const auto it = fetched().find(relativePath); it != fetched().end()) {
        return &it->second;
    }
    try {
        const std::string bytes =
            geometry::readRegularFile(lazyFolder() / relativePath, maxAssetBytes);
        auto& kept = fetched()[relativePath];
        kept.assign(bytes.begin(), bytes.end());
        return &kept;
    } catch (const geometry::FileReadError&) {
        throw AssetNotFetched(relativePath);
    }
}

std::vector<std::string> embeddedAssetNames() {
    std::vector<std::string> names = lazyAssetNames();
    for (const auto& [name, bytes] : allEmbedded()) {
        names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::filesystem::path AssetReader::resolve(const Validator& check, const Node& fileNode) const {
    const std::string name = check.string(fileNode);
    if (name.empty()) {
        check.fail(fileNode, "must not be empty; give the path of a PNG or JPEG file");
    }
    if (isBuiltin(name)) {
        return std::filesystem::path(name.substr(builtinPrefix.size())).lexically_normal();
    }
    std::filesystem::path file(name);
    if (source_ == AssetSource::Embedded) {
        return file.lexically_normal();
    }
    if (file.is_relative()) {
        file = base_ / file;
    }
    return file.lexically_normal();
}

std::string AssetReader::keyOf(const Validator& check, const Node& fileNode) const {
    const std::filesystem::path file = resolve(check, fileNode);
    if (source_ == AssetSource::Embedded || isBuiltin(check.string(fileNode))) {
        return "embedded:" + file.generic_string();
    }
    std::error_code ec;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
    return "file:" + (ec ? file.string() : canonical.string());
}

AssetReader::Asset AssetReader::read(const Validator& check, const Node& fileNode,
                                     const std::string& what) const {
    const std::filesystem::path file = resolve(check, fileNode);
    Asset asset{keyOf(check, fileNode), {}};
    if (isBuiltin(check.string(fileNode))) {
        const std::vector<std::uint8_t>* bytes = embeddedAsset(file.generic_string());
        if (bytes == nullptr) {
            std::vector<std::string> names;
            for (const std::string& name : embeddedAssetNames()) {
                names.push_back(std::string(builtinPrefix) + name);
            }
            check.fail(fileNode,
                       what + " " + inQuotes(check.string(fileNode)) + " is not a built-in file; " +
                           suggestion(check.string(fileNode), names, "the built-in files"));
        }
        asset.bytes = *bytes;
        return asset;
    }
    if (source_ == AssetSource::Embedded) {
        const std::vector<std::uint8_t>* bytes = embeddedAsset(file.generic_string());
        if (bytes == nullptr) {
            check.fail(fileNode, what + " not found among the built-in scenes' files: " +
                                     file.generic_string());
        }
        asset.bytes = *bytes;
        return asset;
    }
    // One bounded read of a regular file (geometry/RegularFile.h): no FIFO can hang it, no
    // file can grow past the cap while it is read, and each refusal says what is true.
    std::string bytes;
    try {
        bytes = geometry::readRegularFile(file, maxAssetBytes);
    } catch (const geometry::FileReadError& error) {
        using Reason = geometry::FileReadError::Reason;
        const std::string shown = printableWord(file.string(), 256);
        switch (error.reason()) {
        case Reason::NotFound:
            check.fail(fileNode, what + " not found: " + shown +
                                     "; check the path, which is relative to the scene file's "
                                     "folder");
        case Reason::NotRegular:
            check.fail(fileNode, what + " " + shown + " " + error.what() +
                                     "; give the path of a PNG or JPEG file");
        case Reason::TooLarge:
            check.fail(fileNode, what + " " + shown + " is larger than " +
                                     std::to_string(maxAssetBytes / (1024 * 1024)) +
                                     " MiB; use a smaller image");
        default:
            check.fail(fileNode, "cannot read " + what + " " + shown + ": " + error.what() +
                                     "; check the path");
        }
    }
    asset.bytes.assign(bytes.begin(), bytes.end());
    return asset;
}

} // namespace shadelab::scene::loader
