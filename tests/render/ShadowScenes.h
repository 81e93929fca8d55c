// SPDX-License-Identifier: MIT
#pragma once
// The scenes of the shadow tests (issue 18, point 3), as scene-file text, so each test says
// exactly what it draws: a sun over a plane with spheres, a spot with one sphere shadowing
// another, the lecture's point light among four spheres over a floor (one castsShadows:
// false), and a textured ground. `material` is the inline material every object gets.

#include <string>

namespace shadelab::testing {

// Three spheres over a floor under a low sun; the middle one rests on the floor.
std::string sunOverPlane(const std::string& material, const std::string& shadowMaps = "");
// A spot straight above: the upper sphere shadows the lower one and the floor.
std::string spotSphereOverSphere(const std::string& material);
// The four-spheres scene of the lecture on a floor, the light at the centre; "north" casts no
// shadow.
std::string pointAmongFourSpheres(const std::string& material);
// sunOverPlane with a checker texture on the ground (SHADELAB test asset path `texture`).
std::string texturedGround(const std::string& material, const std::string& texture);

} // namespace shadelab::testing
