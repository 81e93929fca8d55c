// SPDX-License-Identifier: MIT
#pragma once
// C = A + sum over lights of att * Li (.) c(L), then clamp(C, 0, 1): LIGHTING.md in double.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lighting/Frame.h"
#include "lighting/Material.h"

namespace shadelab::lighting {

// Everything but L of a Frame; `lights` gives one L and att * Li per light.
struct SurfacePoint {
    glm::dvec3 N, T, B, V;
    Term term = Term::All; // the part of C evaluated (lighting/Terms.h); passed on to c(L)
};

// The tangent frame of SCENE_FORMAT.md at a point with unit normal N: the tangent
// orthogonalised against N (with the mesh rule's fallback where it is parallel to N), and
// B = cross(N, T). Mirrors makeFrame() in shaders/lighting.glsl.
SurfacePoint makeSurfacePoint(const glm::dvec3& N, const glm::dvec3& tangent, const glm::dvec3& V);

// Unclamped C, or its part point.term. `constant` returns rd, its emissive part, and ignores
// lights and ambient.
glm::dvec3 evaluate(const Material& material, const SurfacePoint& point,
                    std::span<const LightSample> lights, const glm::dvec3& ambientIntensity);

// The same with `reflect` in place of the model's c(L) (null: the model's own): the grader's
// catalogue of mistakes evaluates a wrong c(L) with everything else as it is (docs/exercises.md).
using ReflectOverride = glm::dvec3 (*)(const Material&, const Frame&);
glm::dvec3 evaluate(const Material& material, const SurfacePoint& point,
                    std::span<const LightSample> lights, const glm::dvec3& ambientIntensity,
                    ReflectOverride reflect);

// --exposure and --tonemap: what happens to C after lighting and before the clamp and the
// sRGB encode (docs/lighting.md, "Exposure and tone mapping"). The defaults change nothing,
// so LIGHTING.md's output rule holds as written.
enum class ToneMap : std::uint8_t { None, Reinhard, Aces };
struct DisplayTransform {
    double exposureEv = 0.0; // C is scaled by 2^EV
    ToneMap toneMap = ToneMap::None;
    bool operator==(const DisplayTransform&) const = default;
};
// 2^EV * C, then the tone curve, per channel; unclamped.
glm::dvec3 exposeAndToneMap(const glm::dvec3& color, const DisplayTransform& transform);
inline constexpr ToneMap allToneMaps[] = {ToneMap::None, ToneMap::Reinhard, ToneMap::Aces};
std::string_view toneMapName(ToneMap toneMap);
// Their names in that order (the enum's), for the command line, the viewer's menu and the page.
std::vector<std::string> toneMapNames();
std::optional<ToneMap> findToneMap(std::string_view name);

// exposeAndToneMap, clamp(C, 0, 1), then optionally the sRGB transfer function.
glm::dvec3 toDisplay(const glm::dvec3& color, bool srgb, const DisplayTransform& transform = {});

} // namespace shadelab::lighting
