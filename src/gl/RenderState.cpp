// SPDX-License-Identifier: MIT
#include "gl/RenderState.h"

#include "gl/Api.h"

namespace shadelab::gl {
namespace {

void setEnabled(GLenum capability, bool on) {
    on ? glEnable(capability) : glDisable(capability);
}

GLenum depthFuncOf(DepthFunc func) {
    return func == DepthFunc::Less ? GL_LESS : GL_LEQUAL;
}

} // namespace

void StateCache::apply(const RenderState& wanted) {
    // Each field is compared on its own, so a pass that changes only the cull face per draw
    // costs one call per change.
    const auto differs = [this](auto RenderState::*field, const RenderState& w) {
        if (known_ && current_.*field == w.*field) {
            return false;
        }
        ++changes_;
        return true;
    };
    if (differs(&RenderState::depthTest, wanted)) {
        setEnabled(GL_DEPTH_TEST, wanted.depthTest);
    }
    if (differs(&RenderState::depthFunc, wanted)) {
        glDepthFunc(depthFuncOf(wanted.depthFunc));
    }
    if (differs(&RenderState::depthWrite, wanted)) {
        glDepthMask(wanted.depthWrite ? GL_TRUE : GL_FALSE);
    }
    if (differs(&RenderState::cull, wanted)) {
        setEnabled(GL_CULL_FACE, wanted.cull != Cull::None);
        if (wanted.cull != Cull::None) {
            glCullFace(wanted.cull == Cull::Back ? GL_BACK : GL_FRONT);
        }
    }
    if (differs(&RenderState::frontFace, wanted)) {
        glFrontFace(wanted.frontFace == Winding::CounterClockwise ? GL_CCW : GL_CW);
    }
    if (differs(&RenderState::blend, wanted)) {
        setEnabled(GL_BLEND, wanted.blend != Blend::Off);
        if (wanted.blend == Blend::Premultiplied) {
            glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        }
    }
    // The offset applies to the polygon mode drawn, so the three are set together. Each is
    // asked apart so every one that differs is counted.
    bool offsetChanged = differs(&RenderState::offsetSlope, wanted);
    offsetChanged = differs(&RenderState::offsetUnits, wanted) || offsetChanged;
    offsetChanged = differs(&RenderState::polygonMode, wanted) || offsetChanged;
    if (offsetChanged) {
        const bool lines = wanted.polygonMode == PolygonMode::Line;
        setEnabled(GL_POLYGON_OFFSET_FILL, wanted.hasOffset() && !lines);
#if !defined(__EMSCRIPTEN__)
        setEnabled(GL_POLYGON_OFFSET_LINE, wanted.hasOffset() && lines);
        glPolygonMode(GL_FRONT_AND_BACK, lines ? GL_LINE : GL_FILL);
#endif
        if (wanted.hasOffset()) {
            glPolygonOffset(wanted.offsetSlope, wanted.offsetUnits);
        }
    }
#if !defined(__EMSCRIPTEN__)
    if (differs(&RenderState::seamlessCubeMaps, wanted)) {
        setEnabled(GL_TEXTURE_CUBE_MAP_SEAMLESS, wanted.seamlessCubeMaps);
    }
#endif
    if (differs(&RenderState::stencil, wanted)) {
        setEnabled(GL_STENCIL_TEST, wanted.stencil != Stencil::Off);
        const bool mark = wanted.stencil == Stencil::Mark;
        glStencilFunc(mark ? GL_ALWAYS : GL_NOTEQUAL, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, mark ? GL_REPLACE : GL_KEEP);
        glStencilMask(mark ? 0xFF : 0x00);
    }
    if (differs(&RenderState::colorWrite, wanted)) {
        const GLboolean on = wanted.colorWrite ? GL_TRUE : GL_FALSE;
        glColorMask(on, on, on, on);
    }
    current_ = wanted;
    known_ = true;
}

} // namespace shadelab::gl
