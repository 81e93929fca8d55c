// SPDX-License-Identifier: MIT
#pragma once
// The materials of the scene on the GPU: one MaterialBlock uniform buffer per entry of the
// scene's MaterialTable (render/MaterialBlock.h has the layout), uploaded when the entry's
// version is not the one the buffer holds. A frame in which no material changed uploads
// nothing, however many materials a program draws; a draw only binds its material's buffer
// to the block's binding, which every program reads.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "gl/Buffer.h"
#include "scene/MaterialTable.h"

namespace shadelab::render {

class MaterialBuffers {
public:
    // Binds the buffer of `id` (uploaded first if its version changed) to materialBlockBinding.
    // Needs a current GL context.
    void bind(const scene::MaterialTable& table, scene::MaterialId id);

    // Block uploads so far (FrameStats counts them per frame).
    std::size_t uploads() const { return uploads_; }
    // Buffers held: one per material id drawn so far.
    std::size_t size() const { return slots_.size(); }

private:
    struct Slot {
        std::unique_ptr<gl::Buffer> buffer;
        std::uint64_t version = 0; // 0: nothing uploaded yet (versions start at 1)
    };
    std::vector<Slot> slots_; // by material id
    std::size_t uploads_ = 0;
};

} // namespace shadelab::render
