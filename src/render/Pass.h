// SPDX-License-Identifier: MIT
#pragma once
// A pass: one target, what is cleared in it, and the whole render state that its draws start
// from (docs/architecture.md, "Passes and render state"). Every pass of the renderer (opaque,
// sky, blended, shadow maps, environment maps, pick, overlay) begins one, so none depends on
// what another left behind and none restores anything when it ends.

#include <concepts>
#include <optional>
#include <utility>

#include <glm/vec4.hpp>

#include "gl/RenderState.h"

namespace shadelab::render {

struct PassClear {
    std::optional<glm::vec4> color; // glClear's colour; integer targets clear themselves
    bool depth = false;             // to 1, the far plane
    bool stencil = false;           // to 0
};

class Pass {
public:
    // `bindTarget` binds the framebuffer and sets the viewport (RenderTarget::bind,
    // DepthLayers::bindLayer...). `changes`, if given, counts the state changes the pass made.
    template <std::invocable BindTarget>
    Pass(BindTarget&& bindTarget, const PassClear& clear, const gl::RenderState& state,
         std::size_t* changes = nullptr)
        : changes_(changes) {
        std::forward<BindTarget>(bindTarget)();
        begin(clear, state);
    }
    ~Pass();
    Pass(const Pass&) = delete;
    Pass& operator=(const Pass&) = delete;

    // For draws within the pass that need another state (an object culled, one not), changing
    // only what differs from the last.
    void setState(const gl::RenderState& state);
    const gl::RenderState& state() const { return state_; }
    // Clears the bound target again, for a pass that draws several layers in turn.
    void clear(const PassClear& clear);

private:
    void begin(const PassClear& clear, const gl::RenderState& state);

    gl::StateCache cache_;
    gl::RenderState state_;
    std::size_t* changes_;
};

} // namespace shadelab::render
