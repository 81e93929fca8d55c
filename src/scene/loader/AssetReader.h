// SPDX-License-Identifier: MIT
#pragma once
// The bytes of a file that a scene names (a texture image), found relative to the scene file's
// folder on disk, or, for a built-in scene, among the files compiled into the binary
// (scenes/textures/), so the binary needs no data directory.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

enum class AssetSource { Disk, Embedded };

// A scene file may name a file compiled into the binary as "builtin:textures/ground.png" (the
// path relative to scenes/), wherever the scene file lies: what a saved built-in scene writes,
// so it never names a file inside the source or build tree (SCENE_FORMAT.md's texture paths).
inline constexpr std::string_view builtinPrefix = "builtin:";

// The largest file a scene may name, checked before it is read: far above any texture a
// course uses, and small enough that a device node or a huge file cannot exhaust memory.
inline constexpr std::uintmax_t maxAssetBytes = 64u * 1024u * 1024u;

class AssetReader {
public:
    AssetReader(std::filesystem::path baseDirectory, AssetSource source)
        : base_(std::move(baseDirectory)), source_(source) {}

    struct Asset {
        std::string key; // the canonical path (or embedded name): equal keys, same file
        std::vector<std::uint8_t> bytes;
    };

    // Reads the file that the string at `fileNode` names. Fails at that node, saying what is
    // true: not found, not a regular file, too large, unreadable.
    Asset read(const Validator& check, const Node& fileNode, const std::string& what) const;

    // The key read() would give, without reading: so a shared file is read only once.
    std::string keyOf(const Validator& check, const Node& fileNode) const;

private:
    std::filesystem::path resolve(const Validator& check, const Node& fileNode) const;

    std::filesystem::path base_;
    AssetSource source_;
};

// The files compiled into the binary, by their path relative to scenes/ ("textures/x.png").
// A built-in file that this build fetches when first needed (lazyAssetNames()) is read from
// the lazy folder; one not there yet throws AssetNotFetched.
const std::vector<std::uint8_t>* embeddedAsset(const std::string& relativePath);
// Their paths, sorted, for messages.
std::vector<std::string> embeddedAssetNames();

// The built-in files a build leaves out of itself, fetched when a scene first names them: the
// page's large images (docs/web.md, "Size and speed"). None on the desktop.
const std::vector<std::string>& lazyAssetNames();
// Where the fetched ones lie, each as FOLDER/PATH ("/builtin/textures/earth.png").
void setLazyAssetFolder(std::filesystem::path folder);
// Those of lazyAssetNames() that `text` (a scene file) names and the lazy folder lacks.
std::vector<std::string> lazyAssetsMissing(std::string_view text);

// A built-in file of lazyAssetNames() was asked for before it was fetched: its user (the page)
// fetches it into the lazy folder and loads the scene again.
class AssetNotFetched : public std::runtime_error {
public:
    explicit AssetNotFetched(const std::string& relativePath);
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

} // namespace shadelab::scene::loader
