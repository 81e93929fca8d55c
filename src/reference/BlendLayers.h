// SPDX-License-Identifier: MIT
#pragma once
// Transparency in the CPU reference (docs/lighting.md, "Transparency"): the twin of
// shaders/alpha.glsl and of the renderer's blended pass (render/Transparency.h).
//
// Decision: the reference composes in the same object order as the GPU, not sorted per
// pixel. scene/BlendOrder.h orders the blended objects back to front by the view depth of
// their centres; each object is drawn as two passes, its back faces and then its front faces,
// each in index order, depth-tested against the opaque picture and writing no depth. Sorting
// the fragments of each pixel instead would be the right picture where objects interpenetrate
// or their centres' order is not their pixels' order, but then the test would hold the GPU to
// a rule it does not follow; following the GPU's order, the test proves the order, the
// premultiplied blend and the alpha rule exactly, and docs/lighting.md says where the order
// is wrong.

#include <cstddef>
#include <functional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "reference/Rasteriser.h"
#include "reference/ReferenceRenderer.h"
#include "reference/ReferenceShading.h"
#include "scene/Scene.h"

namespace shadelab::reference {

// The surface's alpha a at uv: opacity times the colour texture's alpha, in [0, 1].
double surfaceAlpha(const scene::SurfaceMaterial& surface, const glm::dvec2& uv);
// Whether a mask object is cut out at uv (a < alphaCutoff); false for every other mode.
bool isCutOut(const scene::SurfaceMaterial& surface, const glm::dvec2& uv);

// The displayed colour of a shaded pixel: the lit colour clamped, plus emission, clamped, then
// the output transform (as shaders/surface.frag does before it writes).
glm::dvec3 shownColor(const ShadedPixel& shaded, bool srgb);
io::Rgba quantise(const glm::dvec3& c);

// What the blended pass reads of the frame that ReferenceRenderer has drawn so far.
struct BlendFrame {
    const scene::Scene& scene;
    const std::vector<glm::mat4>& models;
    const std::vector<std::vector<WorldVertex>>& worldVertices;
    const LightingContext& ctx;
    glm::mat4 view;
    glm::mat4 viewProjection;        // in float, as the vertex stage computes it
    glm::dmat4 viewProjectionDouble; // for the rays of triangles behind the eye
    std::function<PixelRay(double, double)> rayThrough;
    const std::vector<double>& opaqueDepth; // per pixel; infinity where nothing opaque is
    bool srgb;
};

// Composes every blended object over `out`'s opaque picture. Each pixel's objectIds becomes
// its nearest blended layer's object, and layerKeys records which layers it has, so that
// comparisons skip the pixels where that changes.
void blendLayers(const BlendFrame& frame, ReferenceImage& out);

} // namespace shadelab::reference
