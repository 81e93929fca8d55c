// SPDX-License-Identifier: MIT
#pragma once
// The fixed-function state a draw depends on, as one value (sokol_gfx's pipeline idea, our own
// shape): depth, culling, blending, polygon offset and mode, and seamless cube maps. A pass
// names the whole state its draws need (render/Pass.h); StateCache sends GL only what differs
// from what it last set, so no pass restores anything by hand and none inherits a leftover.

#include <cstddef>
#include <cstdint>

namespace shadelab::gl {

enum class DepthFunc : std::uint8_t { Less, LessEqual };
enum class Cull : std::uint8_t { None, Back, Front };
enum class Winding : std::uint8_t { CounterClockwise, Clockwise };
// Premultiplied: src + (1 - src.a) * dst, for fragments that carry their alpha in the colour
// (shaders/alpha.glsl).
enum class Blend : std::uint8_t { Off, Premultiplied };
// Line draws the triangles' edges; desktop GL only, WebGL2 has none.
enum class PolygonMode : std::uint8_t { Fill, Line };
// The stencil as the viewer's outline uses it (render/OverlayPass): Mark writes 1 wherever a
// fragment lands, Outside passes only where no fragment was marked.
enum class Stencil : std::uint8_t { Off, Mark, Outside };

struct RenderState {
    bool depthTest = true;
    DepthFunc depthFunc = DepthFunc::Less;
    bool depthWrite = true;
    Cull cull = Cull::None;
    Winding frontFace = Winding::CounterClockwise; // meshes wind counter-clockwise from outside
    Blend blend = Blend::Off;
    // glPolygonOffset(slope, units) for the polygon mode drawn; off while both are 0.
    float offsetSlope = 0.0f;
    float offsetUnits = 0.0f;
    PolygonMode polygonMode = PolygonMode::Fill;
    // Filtering across cube faces' edges. The environment maps' small levels need it; it is
    // on only in the passes that read them, so no other picture changes. WebGL2 always is.
    bool seamlessCubeMaps = false;
    Stencil stencil = Stencil::Off;
    bool colorWrite = true; // false: only depth and stencil are written

    bool hasOffset() const { return offsetSlope != 0.0f || offsetUnits != 0.0f; }
    bool operator==(const RenderState&) const = default;
};

// Applies RenderStates to the current context, each GL call only where the value differs
// from what this cache set last. The first apply sets everything: a cache starts by knowing
// nothing of the context, so whatever ran before (another pass, ImGui) cannot leak in.
class StateCache {
public:
    void apply(const RenderState& wanted);
    // GL calls made by apply() so far (the bench's "state changes").
    std::size_t changes() const { return changes_; }

private:
    RenderState current_;
    bool known_ = false;
    std::size_t changes_ = 0;
};

} // namespace shadelab::gl
