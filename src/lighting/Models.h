// SPDX-License-Identifier: MIT
#pragma once
// One function per lighting model: c(L) of LIGHTING.md, and the ambient term A.
// Each mirrors a GLSL function of the same name in shaders/models.glsl.

#include "lighting/Frame.h"
#include "lighting/Material.h"

namespace shadelab::lighting {

glm::dvec3 reflectConstant(const Material& m, const Frame& f);
glm::dvec3 reflectLambert(const Material& m, const Frame& f);
glm::dvec3 reflectPhong(const Material& m, const Frame& f);
glm::dvec3 reflectBlinn(const Material& m, const Frame& f);
glm::dvec3 reflectCookTorrance(const Material& m, const Frame& f);
glm::dvec3 reflectStrauss(const Material& m, const Frame& f);
glm::dvec3 reflectWard(const Material& m, const Frame& f);
glm::dvec3 reflectAshikhminShirley(const Material& m, const Frame& f);

// A = Ia (.) ra: every model but constant and strauss.
glm::dvec3 ambientStandard(const Material& m, const glm::dvec3& ambientIntensity);
// Constant has no ambient term.
glm::dvec3 ambientNone(const Material& m, const glm::dvec3& ambientIntensity);
// Strauss: A = Ia (.) rd * (1 - s^3)(1 - t).
glm::dvec3 ambientStrauss(const Material& m, const glm::dvec3& ambientIntensity);

// Strauss's F and G at a normalised angle x in [0, 1], and that angle of a cosine; shared by
// reflectStrauss and the environment light's Strauss lobe (lighting/Environment.cpp).
double straussFresnel(double x);
double straussShadow(double x);
double straussAngle(double cosine);

} // namespace shadelab::lighting
