// SPDX-License-Identifier: MIT
#include "render/TextureCache.h"

#include <cstdint>
#include <vector>

namespace shadelab::render {
namespace {

// A file's row 0 is the top of the picture, GL's row 0 is t = 0, the bottom (uv (0, 0) is
// the bottom-left corner, SCENE_FORMAT.md), so 2D textures go up bottom row first.
std::vector<std::uint8_t> bottomRowFirst(const io::Image& image) {
    const std::size_t rowBytes = static_cast<std::size_t>(image.width()) * 4;
    std::vector<std::uint8_t> flipped(image.bytes().size());
    for (int row = 0; row < image.height(); ++row) {
        const auto from = image.bytes().begin() +
                          static_cast<std::ptrdiff_t>(static_cast<std::size_t>(row) * rowBytes);
        std::copy(from, from + static_cast<std::ptrdiff_t>(rowBytes),
                  flipped.begin() +
                      static_cast<std::ptrdiff_t>(
                          static_cast<std::size_t>(image.height() - 1 - row) * rowBytes));
    }
    return flipped;
}

// The GL names of a texture's scene-file sampling.
gl::Wrap glWrap(scene::TextureWrap wrap) {
    switch (wrap) {
    case scene::TextureWrap::Repeat:
        return gl::Wrap::Repeat;
    case scene::TextureWrap::Clamp:
        return gl::Wrap::ClampToEdge;
    case scene::TextureWrap::Mirror:
        return gl::Wrap::MirroredRepeat;
    }
    return gl::Wrap::Repeat;
}

gl::Filtering glFiltering(const scene::Sampling& sampling) {
    static constexpr gl::Filter filters[] = {gl::Filter::Nearest, gl::Filter::Linear,
                                             gl::Filter::Trilinear, gl::Filter::Anisotropic};
    return {filters[static_cast<int>(sampling.filter)], sampling.anisotropy};
}

} // namespace

const gl::Texture* TextureCache::find(const Key& key,
                                      const std::shared_ptr<const scene::Texture>& texture) {
    const auto it = textures_.find(key);
    if (it == textures_.end() || it->second.source.lock() != texture) {
        return nullptr;
    }
    return it->second.texture.get();
}

const gl::Texture& TextureCache::surface(const scene::SurfaceTexture& surface) {
    return image(surface, Use::Surface);
}

const gl::Texture& TextureCache::data(const scene::SurfaceTexture& surface) {
    return image(surface, Use::Data);
}

const gl::Texture& TextureCache::image(const scene::SurfaceTexture& surface, Use use) {
    const std::shared_ptr<const scene::Texture>& texture = surface.texture;
    const Key key{texture.get(), use, surface.sampling};
    if (const gl::Texture* cached = find(key, texture)) {
        return *cached;
    }
    const std::vector<std::uint8_t> rows = bottomRowFirst(texture->image);
    const gl::Wrap wrap = glWrap(surface.sampling.wrap);
    Entry& entry = textures_[key];
    const auto make = use == Use::Data ? &gl::Texture::linear2D : &gl::Texture::srgb2D;
    entry = {texture, std::make_unique<gl::Texture>(make(texture->image.width(),
                                                         texture->image.height(), rows.data(), wrap,
                                                         wrap, glFiltering(surface.sampling)))};
    return *entry.texture;
}

const gl::Texture& TextureCache::dome(const std::shared_ptr<const scene::Texture>& texture) {
    const Key key{texture.get(), Use::Dome, scene::Sampling{}};
    if (const gl::Texture* cached = find(key, texture)) {
        return *cached;
    }
    const std::vector<std::uint8_t> rows = bottomRowFirst(texture->image);
    Entry& entry = textures_[key];
    entry = {texture, std::make_unique<gl::Texture>(gl::Texture::srgb2D(
                          texture->image.width(), texture->image.height(), rows.data(),
                          gl::Wrap::Repeat, gl::Wrap::ClampToEdge))};
    return *entry.texture;
}

const gl::Texture&
TextureCache::cube(const std::array<std::shared_ptr<const scene::Texture>, 6>& faces) {
    std::array<const scene::Texture*, 6> key{};
    for (std::size_t i = 0; i < 6; ++i) {
        key[i] = faces[i].get();
    }
    const auto it = cubes_.find(key);
    if (it != cubes_.end()) {
        bool same = true;
        for (std::size_t i = 0; i < 6; ++i) {
            same = same && it->second.faces[i].lock() == faces[i];
        }
        if (same) {
            return *it->second.texture;
        }
    }
    // Cube-map faces go up as the files store them: GL's cube-map convention puts t = 0 at
    // the top of each face as seen from inside the cube.
    std::array<const std::uint8_t*, 6> data{};
    CubeEntry entry;
    for (std::size_t i = 0; i < 6; ++i) {
        data[i] = faces[i]->image.bytes().data();
        entry.faces[i] = faces[i];
    }
    entry.texture =
        std::make_unique<gl::Texture>(gl::Texture::srgbCube(faces[0]->image.width(), data));
    return *(cubes_[key] = std::move(entry)).texture;
}

} // namespace shadelab::render
