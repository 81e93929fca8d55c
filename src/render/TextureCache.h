// SPDX-License-Identifier: MIT
#pragma once
// One GL texture object per scene texture, however many materials or frames use it. Entries
// are keyed by the scene::Texture they were made from, and a freed and reused address is
// detected, as the mesh cache does.

#include <array>
#include <map>
#include <memory>
#include <tuple>

#include "gl/Texture.h"
#include "scene/Texture.h"

namespace shadelab::render {

class TextureCache {
public:
    // A material's texture (or map), filtered and wrapped as its sampling says. The same
    // image under two samplings is two GL objects (rare: a filtering figure).
    const gl::Texture& surface(const scene::SurfaceTexture& texture);
    // A data map (normal, roughness, occlusion): the same, but its bytes are not sRGB.
    const gl::Texture& data(const scene::SurfaceTexture& texture);
    // An equirectangular sky: repeat around (u), clamped at the poles (v).
    const gl::Texture& dome(const std::shared_ptr<const scene::Texture>& texture);
    // Six faces, +x, -x, +y, -y, +z, -z.
    const gl::Texture& cube(const std::array<std::shared_ptr<const scene::Texture>, 6>& faces);

    std::size_t size() const { return textures_.size() + cubes_.size(); }

private:
    enum class Use { Surface, Data, Dome };
    const gl::Texture& image(const scene::SurfaceTexture& texture, Use use);
    struct Entry {
        std::weak_ptr<const scene::Texture> source;
        std::unique_ptr<gl::Texture> texture;
    };
    using Key = std::tuple<const scene::Texture*, Use, scene::Sampling>;
    const gl::Texture* find(const Key& key, const std::shared_ptr<const scene::Texture>& texture);
    std::map<Key, Entry> textures_;
    struct CubeEntry {
        std::array<std::weak_ptr<const scene::Texture>, 6> faces;
        std::unique_ptr<gl::Texture> texture;
    };
    std::map<std::array<const scene::Texture*, 6>, CubeEntry> cubes_;
};

} // namespace shadelab::render
