// SPDX-License-Identifier: MIT
#pragma once
// Reading a material's "texture" and "uvScale", and the scene's "sky". Every image is decoded
// here, at load time, so a missing or corrupt file is reported at its place in the scene file.
// Materials that name the same file share one Texture, and so one GL texture object.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scene/Texture.h"
#include "scene/loader/AssetReader.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

// The largest texture side accepted, checked from the file's header before it is decoded.
inline constexpr int maxTextureDimension = 8192;
// The most checker squares along u or v.
inline constexpr int maxCheckerSquares = 1024;

class TextureReader {
public:
    explicit TextureReader(AssetReader assets) : assets_(std::move(assets)) {}

    // A material's "texture" (or a map): {"file": ...} or {"checker": {...}}, with optional
    // "filter", "anisotropy" and "wrap". The uv scale is left at 1 (the material's own key).
    SurfaceTexture readTexture(const Validator& check, const Node& node);
    // A material's "uvScale": [su, sv], each > 0.
    glm::vec2 readUvScale(const Validator& check, const Node& node) const;
    // The top-level "sky": {"gradient": ...}, {"cubemap": ...} or {"dome": ...}.
    Sky readSky(const Validator& check, const Node& node);
    // An image that a model names (an MTL's map_Kd), already read: decoded as a texture file
    // is, with the same checks and budget, and shared with every other use of `key`. Errors
    // are located at `at` and name the image as `name`.
    std::shared_ptr<const Texture> decodeNamed(const Validator& check, const Node& at,
                                               const std::string& key,
                                               const std::vector<std::uint8_t>& bytes,
                                               const std::string& name, const std::string& what);
    // Keeps `texture` (an image made from a decoded one, such as a glTF roughness map) under
    // `key`, so that later uses share it; the caller has charged its texels.
    std::shared_ptr<const Texture> adopt(const std::string& key, Texture texture);
    // The texture already decoded under `key`, if any: so a shared image is read only once.
    std::shared_ptr<const Texture> find(const std::string& key) const;

private:
    std::shared_ptr<const Texture> readFile(const Validator& check, const Node& fileNode,
                                            const std::string& what);
    std::shared_ptr<const Texture> readChecker(const Validator& check, const Node& node) const;
    Sampling readSampling(const Validator& check, const Node& node) const;

    AssetReader assets_;
    std::map<std::string, std::shared_ptr<const Texture>> files_; // by AssetReader key
};

} // namespace shadelab::scene::loader
