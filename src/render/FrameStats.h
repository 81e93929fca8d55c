// SPDX-License-Identifier: MIT
#pragma once
// What one frame asked of GL, counted by the Renderer: `shadelab bench` prints it, and tests
// check culling and the shared uniform buffers with it.

#include <cstddef>

namespace shadelab::render {

struct FrameStats {
    std::size_t objects = 0;         // objects with a mesh in the scene
    std::size_t culled = 0;          // of those, outside the view frustum and not drawn
    std::size_t drawCalls = 0;       // glDraw* calls
    std::size_t instanced = 0;       // objects drawn by instanced calls (a call draws several)
    std::size_t triangles = 0;       // triangles submitted by those calls
    std::size_t programSwitches = 0; // glUseProgram calls
    std::size_t uniformUploads = 0;  // glUniform* calls of the lighting programs, and the next
    std::size_t materialUploads = 0; // MaterialBlock uploads (render/MaterialBuffers.h)
    std::size_t bufferUploads = 0;   // glBufferSubData of the shared camera and light buffers
    std::size_t shadowLayers = 0;    // shadow-map layers drawn (0 in a frame where none changed)
    std::size_t stateChanges = 0;    // render-state GL calls of the opaque, sky and blended passes
    bool shadowed = false;           // drawn with shadows: a light casts them, options allow it
};

} // namespace shadelab::render
