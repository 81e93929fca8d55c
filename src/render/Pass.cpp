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
    if (clear.stencil) {
        glClearStencil(0);
        mask |= GL_STENCIL_BUFFER_BIT;
    }
    if (mask == 0) {
        return;
    }
    // glClear honours the depth, stencil and colour masks: a pass that does not write them
    // still clears them.
    const gl::RenderState drawn = state_;
    gl::RenderState writing = drawn;
    writing.depthWrite = writing.depthWrite || clear.depth;
    writing.colorWrite = writing.colorWrite || clear.color.has_value();
    if (clear.stencil) {
        writing.stencil = gl::Stencil::Mark;
    }
    if (!(writing == drawn)) {
        cache_.apply(writing);
    }
    glClear(mask);
    cache_.apply(drawn);
}

} // namespace shadelab::render
