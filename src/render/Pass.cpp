// SPDX-License-Identifier: MIT
#include "render/Pass.h"

#include "gl/Api.h"

namespace shadelab::render {

void Pass::begin(const PassClear& clear, const gl::RenderState& state) {
    // The cache knows nothing yet, so this first apply sets the whole state.
    state_ = state;
    cache_.apply(state);
    this->clear(clear);
}

Pass::~Pass() {
    glBindVertexArray(0);
    if (changes_ != nullptr) {
        *changes_ += cache_.changes();
    }
}

void Pass::setState(const gl::RenderState& state) {
    state_ = state;
    cache_.apply(state);
}

void Pass::clear(const PassClear& clear) {
    GLbitfield mask = 0;
    if (clear.color) {
        glClearColor(clear.color->r, clear.color->g, clear.color->b, clear.color->a);
        mask |= GL_COLOR_BUFFER_BIT;
    }
    if (clear.depth) {
        mask |= GL_DEPTH_BUFFER_BIT;
    }
    if (mask == 0) {
        return;
    }
    // glClear honours the depth mask: a pass that does not write depth still clears it.
    const gl::RenderState drawn = state_;
    if (clear.depth && !drawn.depthWrite) {
        gl::RenderState writing = drawn;
        writing.depthWrite = true;
        cache_.apply(writing);
    }
    glClear(mask);
    cache_.apply(drawn);
}

} // namespace shadelab::render
