// SPDX-License-Identifier: MIT
#pragma once
// Shared helpers of the lighting tests: frames built from angles, and materials by model name.

#include <cmath>
#include <numbers>
#include <string_view>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "lighting/Frame.h"
#include "lighting/Material.h"
#include "lighting/Registry.h"

namespace shadelab::lighting::test {

inline constexpr double pi = std::numbers::pi;

inline double radians(double degrees) {
    return degrees * pi / 180.0;
}

// The canonical frame: N = +z, T = +x, B = +y = cross(N, T).
inline constexpr glm::dvec3 kN{0.0, 0.0, 1.0};
inline constexpr glm::dvec3 kT{1.0, 0.0, 0.0};
inline constexpr glm::dvec3 kB{0.0, 1.0, 0.0};

// The unit vector at `degrees` from N, tilted towards T (positive) or away from it (negative).
inline glm::dvec3 tiltedTowardsT(double degrees) {
    return {std::sin(radians(degrees)), 0.0, std::cos(radians(degrees))};
}
// The same, tilted towards B.
inline glm::dvec3 tiltedTowardsB(double degrees) {
    return {0.0, std::sin(radians(degrees)), std::cos(radians(degrees))};
}

inline Frame canonicalFrame(const glm::dvec3& L, const glm::dvec3& V) {
    return Frame{kN, kT, kB, V, L};
}

inline Material materialFor(std::string_view modelName) {
    Material m;
    m.model = *findModel(modelName);
    return m;
}

inline bool isFinite(const glm::dvec3& c) {
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
}

} // namespace shadelab::lighting::test
