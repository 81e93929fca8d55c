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

} // namespace

const gl::Texture* TextureCache::find(const std::shared_ptr<const scene::Texture>& texture,
                                      Use use) {
    const auto it = textures_.find({texture.get(), use});
    if (it == textures_.end() || it->second.source.lock() != texture) {
        return nullptr;
    }
    return it->second.texture.get();
}

const gl::Texture& TextureCache::surface(const std::shared_ptr<const scene::Texture>& texture) {
    if (const gl::Texture* cached = find(texture, Use::Surface)) {
        return *cached;
    }
    const std::vector<std::uint8_t> rows = bottomRowFirst(texture->image);
    Entry& entry = textures_[{texture.get(), Use::Surface}];
    entry = {texture, std::make_unique<gl::Texture>(
                          gl::Texture::srgb2D(texture->image.width(), texture->image.height(),
                                              rows.data(), gl::Wrap::Repeat, gl::Wrap::Repeat))};
    return *entry.texture;
}

const gl::Texture& TextureCache::dome(const std::shared_ptr<const scene::Texture>& texture) {
    if (const gl::Texture* cached = find(texture, Use::Dome)) {
        return *cached;
    }
    const std::vector<std::uint8_t> rows = bottomRowFirst(texture->image);
    Entry& entry = textures_[{texture.get(), Use::Dome}];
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
