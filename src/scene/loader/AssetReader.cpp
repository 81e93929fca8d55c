// Reading the files a scene names (see AssetReader.h).

#include "scene/loader/AssetReader.h"

#include <fstream>
#include <iterator>
#include <map>
#include <system_error>

namespace shadelab::scene::loader {
namespace {

struct EmbeddedAsset {
    const char* name;
    const unsigned char* bytes;
    std::size_t size;
};

#include "EmbeddedAssets.inc" // defines embeddedAssets[], made by cmake/EmbedBinary.cmake

} // namespace

const std::vector<std::uint8_t>* embeddedAsset(const std::string& relativePath) {
    static const std::map<std::string, std::vector<std::uint8_t>> assets = [] {
        std::map<std::string, std::vector<std::uint8_t>> map;
        for (const EmbeddedAsset& asset : embeddedAssets) {
            map.emplace(asset.name,
                        std::vector<std::uint8_t>(asset.bytes, asset.bytes + asset.size));
        }
        return map;
    }();
    const auto it = assets.find(relativePath);
    return it == assets.end() ? nullptr : &it->second;
}

std::filesystem::path AssetReader::resolve(const Validator& check, const Node& fileNode) const {
    const std::string name = check.string(fileNode);
    if (name.empty()) {
        check.fail(fileNode, "must not be empty; give the path of a PNG or JPEG file");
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
    if (source_ == AssetSource::Embedded) {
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
    if (source_ == AssetSource::Embedded) {
        const std::vector<std::uint8_t>* bytes = embeddedAsset(file.generic_string());
        if (bytes == nullptr) {
            check.fail(fileNode, what + " not found among the built-in scenes' files: " +
                                     file.generic_string());
        }
        asset.bytes = *bytes;
        return asset;
    }
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(file, ec);
    if (!std::filesystem::exists(status)) {
        check.fail(fileNode, what + " not found: " + file.string() +
                                 "; check the path, which is relative to the scene file's folder");
    }
    if (!std::filesystem::is_regular_file(status)) {
        check.fail(fileNode, what + " " + file.string() +
                                 " is not a regular file; give the path of a PNG or JPEG file");
    }
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (ec || size > maxAssetBytes) {
        check.fail(fileNode, what + " " + file.string() + " is larger than " +
                                 std::to_string(maxAssetBytes / (1024 * 1024)) +
                                 " MiB; use a smaller image");
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        check.fail(fileNode, "cannot read " + what + " " + file.string() +
                                 ": permission denied; check the file's permissions");
    }
    asset.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) {
        check.fail(fileNode, "cannot read " + what + " " + file.string() + ": read error");
    }
    return asset;
}

} // namespace shadelab::scene::loader
