// SPDX-License-Identifier: MIT
// Reading textures and the sky (see TextureReader.h).

#include "scene/loader/TextureReader.h"

#include <algorithm>
#include <cstdint>

#include "io/ImageDecode.h"
#include "io/PngFile.h"
#include "scene/loader/JsonPaths.h"
#include "scene/loader/Messages.h"

namespace shadelab::scene::loader {
namespace {

// The one member of an object that must have exactly one of `kinds`, e.g. a texture's "file"
// or "checker"; fails with the valid kinds otherwise.
std::string onlyKind(const Validator& check, const Node& node,
                     const std::vector<std::string>& kinds, const std::string& what,
                     const std::string& example) {
    check.requireObject(node, what + ", e.g. " + example);
    if (node.value.size() != 1) {
        check.fail(node, "must have exactly one of " + joinQuoted(kinds) + ", e.g. " + example);
    }
    const std::string key = node.value.begin().key();
    if (std::find(kinds.begin(), kinds.end(), key) == kinds.end()) {
        check.failKey(node, key,
                      "unknown " + what + " type " + inQuotes(key) + "; " +
                          suggestion(key, kinds, "valid types"));
    }
    return key;
}

} // namespace

std::shared_ptr<const Texture> TextureReader::find(const std::string& key) const {
    const auto it = files_.find(key);
    return it == files_.end() ? nullptr : it->second;
}

std::shared_ptr<const Texture> TextureReader::readFile(const Validator& check, const Node& fileNode,
                                                       const std::string& what) {
    const std::string key = assets_.keyOf(check, fileNode);
    if (auto known = find(key)) {
        return known;
    }
    const AssetReader::Asset asset = assets_.read(check, fileNode, what);
    return decodeNamed(check, fileNode, key, asset.bytes, check.string(fileNode), what);
}

std::shared_ptr<const Texture> TextureReader::decodeNamed(const Validator& check, const Node& at,
                                                          const std::string& key,
                                                          const std::vector<std::uint8_t>& bytes,
                                                          const std::string& name,
                                                          const std::string& what) {
    if (auto known = find(key)) {
        return known;
    }
    try {
        const io::ImageInfo info = io::imageInfo(bytes);
        if (info.width > maxTextureDimension || info.height > maxTextureDimension) {
            check.fail(at, what + " " + name + " is " + std::to_string(info.width) + "x" +
                               std::to_string(info.height) + ", more than " +
                               std::to_string(maxTextureDimension) +
                               " pixels on a side; scale it down");
        }
        // Charged from the header, before the pixels are decoded (scene/Budget.h).
        check.charge(at, Resource::Texels,
                     static_cast<std::uint64_t>(info.width) *
                         static_cast<std::uint64_t>(info.height));
        auto texture = std::make_shared<const Texture>(Texture{name, io::decodeImage(bytes)});
        files_.emplace(key, texture);
        return texture;
    } catch (const io::IoError& error) {
        check.fail(at, "cannot read " + what + " " + name + ": " + error.what() +
                           "; give a valid PNG or JPEG file");
    }
}

std::shared_ptr<const Texture> TextureReader::adopt(const std::string& key, Texture texture) {
    auto kept = std::make_shared<const Texture>(std::move(texture));
    files_.emplace(key, kept);
    return kept;
}

std::shared_ptr<const Texture> TextureReader::readChecker(const Validator& check,
                                                          const Node& node) const {
    check.requireObject(node, "a checker, e.g. {\"squares\": [8, 8], \"colors\": [1, 0]}");
    check.checkKeys(node, {"squares", "colors"}, " in a checker");
    CheckerDesc desc;
    if (check.has(node, "squares")) {
        const Node squares = check.member(node, "squares");
        if (!squares.value.is_array() || squares.value.size() != 2) {
            check.wrongType(squares, "an array of 2 integers [along u, along v]");
        }
        for (std::size_t i = 0; i < 2; ++i) {
            desc.squares[static_cast<int>(i)] =
                static_cast<int>(check.integer(check.element(squares, i), 1, maxCheckerSquares));
        }
    }
    if (check.has(node, "colors")) {
        const Node colors = check.member(node, "colors");
        if (!colors.value.is_array() || colors.value.size() != 2) {
            check.wrongType(colors, "an array of 2 colours, e.g. [[1, 1, 1], [0.1, 0.1, 0.1]]");
        }
        for (std::size_t i = 0; i < 2; ++i) {
            desc.colors[i] = check.color(check.element(colors, i), 0.0, 1.0);
        }
    }
    // Up to 8 texels a square, fewer for many squares, so the image stays within 2048 pixels.
    const int most = std::max(desc.squares.x, desc.squares.y);
    desc.texelsPerSquare = std::clamp(2048 / most, 1, 8);
    // Every checker is an image of its own; each is charged before it is made.
    check.charge(node, Resource::Texels,
                 static_cast<std::uint64_t>(desc.squares.x * desc.texelsPerSquare) *
                     static_cast<std::uint64_t>(desc.squares.y * desc.texelsPerSquare));
    return makeChecker(desc);
}

// The keys a texture object may have beside its one source ("file" or "checker").
const std::vector<std::string> samplingKeys{"filter", "anisotropy", "wrap"};

Sampling TextureReader::readSampling(const Validator& check, const Node& node) const {
    Sampling sampling;
    if (check.has(node, "filter")) {
        sampling.filter = check.choice(check.member(node, "filter"),
                                       std::vector<std::pair<std::string, TextureFilter>>{
                                           {"nearest", TextureFilter::Nearest},
                                           {"linear", TextureFilter::Linear},
                                           {"trilinear", TextureFilter::Trilinear},
                                           {"anisotropic", TextureFilter::Anisotropic}},
                                       "filter");
    }
    if (check.has(node, "anisotropy")) {
        const Node value = check.member(node, "anisotropy");
        // Only anisotropic filtering reads it; elsewhere it would be silently ignored.
        if (sampling.filter != TextureFilter::Anisotropic) {
            check.fail(value, "\"anisotropy\" needs \"filter\": \"anisotropic\"; add that "
                              "filter or remove the key");
        }
        sampling.anisotropy = check.ranged(value, 1.0, false, 16.0);
    }
    if (check.has(node, "wrap")) {
        sampling.wrap = check.choice(
            check.member(node, "wrap"),
            std::vector<std::pair<std::string, TextureWrap>>{{"repeat", TextureWrap::Repeat},
                                                             {"clamp", TextureWrap::Clamp},
                                                             {"mirror", TextureWrap::Mirror}},
            "wrap");
    }
    return sampling;
}

SurfaceTexture TextureReader::readTexture(const Validator& check, const Node& node) {
    const std::string example = "{\"file\": \"textures/wood.png\"} or {\"checker\": {}}";
    check.requireObject(node, "texture, e.g. " + example);
    std::vector<std::string> keys{"file", "checker"};
    keys.insert(keys.end(), samplingKeys.begin(), samplingKeys.end());
    for (const auto& item : node.value.items()) {
        if (std::find(keys.begin(), keys.end(), item.key()) == keys.end()) {
            check.failKey(node, item.key(),
                          "unknown texture type " + inQuotes(item.key()) + "; " +
                              suggestion(item.key(), keys, "valid keys here"));
        }
    }
    const bool file = check.has(node, "file"), checker = check.has(node, "checker");
    if (file == checker) {
        check.fail(node, "must have exactly one of \"file\" or \"checker\", e.g. " + example);
    }
    SurfaceTexture texture;
    texture.sampling = readSampling(check, node);
    texture.texture = file ? readFile(check, check.member(node, "file"), "texture")
                           : readChecker(check, check.member(node, "checker"));
    return texture;
}

glm::vec2 TextureReader::readUvScale(const Validator& check, const Node& node) const {
    if (!node.value.is_array() || node.value.size() != 2) {
        check.wrongType(node, "an array of 2 numbers [su, sv]");
    }
    return {check.ranged(check.element(node, 0), 0.0, true, unbounded),
            check.ranged(check.element(node, 1), 0.0, true, unbounded)};
}

Sky TextureReader::readSky(const Validator& check, const Node& node) {
    const std::string kind = onlyKind(check, node, {"gradient", "cubemap", "dome"}, "sky",
                                      "{\"gradient\": {\"zenith\": [0.1, 0.3, 0.8]}}");
    const Node body = check.member(node, kind);
    Sky sky;
    if (kind == "gradient") {
        sky.kind = Sky::Kind::Gradient;
        check.requireObject(body, "a gradient, e.g. {\"zenith\": [0.1, 0.3, 0.8], \"horizon\": "
                                  "[0.8, 0.85, 0.9], \"nadir\": 0.2}");
        check.checkKeys(body, {"zenith", "horizon", "nadir"}, " in a gradient sky");
        if (check.has(body, "zenith")) {
            sky.zenith = check.color(check.member(body, "zenith"), 0.0, 1.0);
        }
        if (check.has(body, "horizon")) {
            sky.horizon = check.color(check.member(body, "horizon"), 0.0, 1.0);
        }
        if (check.has(body, "nadir")) {
            sky.nadir = check.color(check.member(body, "nadir"), 0.0, 1.0);
        }
    } else if (kind == "dome") {
        sky.kind = Sky::Kind::Dome;
        check.requireObject(body, "a dome, e.g. {\"file\": \"sky/dome.png\"}");
        check.checkKeys(body, {"file"}, " in a dome sky");
        const Node file = check.require(body, "file", "add \"file\": an equirectangular image");
        sky.dome = readFile(check, file, "dome image");
        const io::Image& image = sky.dome->image;
        if (image.width() != 2 * image.height()) {
            // Valid, but the dome maps 360 degrees across and 180 down: anything but 2:1
            // stretches the picture one way.
            check.warn(file, "dome image " + check.string(file) + " is " +
                                 std::to_string(image.width()) + "x" +
                                 std::to_string(image.height()) +
                                 ", not 2:1; a dome spans 360 degrees across and 180 down, so "
                                 "it is stretched; use an equirectangular image twice as wide "
                                 "as high");
        }
    } else {
        sky.kind = Sky::Kind::Cubemap;
        const std::vector<std::string> faces{"px", "nx", "py", "ny", "pz", "nz"};
        check.requireObject(body, "six faces, e.g. {\"px\": \"sky/px.png\", \"nx\": ...}");
        check.checkKeys(body, faces, " in a cubemap sky");
        int side = 0;
        std::string firstFace;
        for (std::size_t i = 0; i < faces.size(); ++i) {
            const Node face = check.require(body, faces[i],
                                            "add \"" + faces[i] +
                                                "\": the image of that face; a "
                                                "cubemap needs all six: px, nx, py, ny, pz, nz");
            sky.faces[i] = readFile(check, face, "cubemap face");
            const io::Image& image = sky.faces[i]->image;
            if (image.width() != image.height()) {
                check.fail(face, "the cubemap face " + sky.faces[i]->label + " is " +
                                     std::to_string(image.width()) + "x" +
                                     std::to_string(image.height()) +
                                     "; every face must be square");
            }
            if (i == 0) {
                side = image.width();
                firstFace = sky.faces[i]->label;
            } else if (image.width() != side) {
                check.fail(face, "the cubemap face " + sky.faces[i]->label + " is " +
                                     std::to_string(image.width()) + "x" +
                                     std::to_string(image.height()) + " but " + firstFace + " is " +
                                     std::to_string(side) + "x" + std::to_string(side) +
                                     "; all six faces must be the same size");
            }
        }
    }
    return sky;
}

} // namespace shadelab::scene::loader
