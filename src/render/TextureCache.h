#pragma once
// One GL texture object per scene texture, however many materials or frames use it. Entries
// are keyed by the scene::Texture they were made from, and a freed and reused address is
// detected, as the mesh cache does.

#include <array>
#include <map>
#include <memory>

#include "gl/Texture.h"
#include "scene/Texture.h"

namespace shadelab::render {

class TextureCache {
public:
    // A material's texture: repeat in u and v.
    const gl::Texture& surface(const std::shared_ptr<const scene::Texture>& texture);
    // An equirectangular sky: repeat around (u), clamped at the poles (v).
    const gl::Texture& dome(const std::shared_ptr<const scene::Texture>& texture);
    // Six faces, +x, -x, +y, -y, +z, -z.
    const gl::Texture& cube(const std::array<std::shared_ptr<const scene::Texture>, 6>& faces);

    std::size_t size() const { return textures_.size() + cubes_.size(); }

private:
    enum class Use { Surface, Dome };
    struct Entry {
        std::weak_ptr<const scene::Texture> source;
        std::unique_ptr<gl::Texture> texture;
    };
    const gl::Texture* find(const std::shared_ptr<const scene::Texture>& texture, Use use);
    std::map<std::pair<const scene::Texture*, Use>, Entry> textures_;
    struct CubeEntry {
        std::array<std::weak_ptr<const scene::Texture>, 6> faces;
        std::unique_ptr<gl::Texture> texture;
    };
    std::map<std::array<const scene::Texture*, 6>, CubeEntry> cubes_;
};

} // namespace shadelab::render
