// SPDX-License-Identifier: MIT
#include "render/MaterialBuffers.h"

#include "render/MaterialBlock.h"

namespace shadelab::render {

void MaterialBuffers::bind(const scene::MaterialTable& table, scene::MaterialId id) {
    if (slots_.size() <= id) {
        slots_.resize(static_cast<std::size_t>(id) + 1);
    }
    Slot& slot = slots_[id];
    // Versions are unique across tables (scene/MaterialTable.h), so a slot filled from another
    // scene, or from the table before an undo, can never pass for this entry.
    if (slot.version != table.version(id)) {
        const std::vector<std::byte> block = packMaterial(table[id].params);
        if (!slot.buffer) {
            slot.buffer = std::make_unique<gl::Buffer>(GL_UNIFORM_BUFFER, block.data(),
                                                       block.size(), GL_DYNAMIC_DRAW);
        } else {
            // Fresh storage, so draws still queued with the old values need not be waited for.
            slot.buffer->replace(block.data(), block.size(), GL_DYNAMIC_DRAW);
        }
        slot.version = table.version(id);
        ++uploads_;
    }
    glBindBufferBase(GL_UNIFORM_BUFFER, materialBlockBinding, slot.buffer->id());
}

} // namespace shadelab::render
