// SPDX-License-Identifier: MIT
#pragma once
// Polar plots of reflected light: c(L) of LIGHTING.md for a fixed light direction L, with the
// view direction V swept over the plane of incidence.

#include <vector>

#include "figures/Drawing.h"
#include "figures/Font.h"
#include "lighting/Material.h"

namespace shadelab::figures {

struct LobeRequest {
    std::vector<lighting::ModelId> models; // overlaid, one colour each
    lighting::Material material;           // every model reads the parameters it needs
    double incidenceDegrees = 45.0;        // angle between N and L, in [0, 90)
};

// Which plane of incidence: the one through N and T, or through N and B. They differ only for
// anisotropic models (ModelInfo::needsTangents).
enum class LobePlane { Tangent, Bitangent };

// V in quarter degrees from -89.875 to +89.875. The exact grazing directions are left out:
// there the models' [seen] guards switch the specular term off, and a curve that jumps to
// the diffuse value in its last sample would be an artefact of sampling, not of the model.
inline constexpr int lobeSamples = 720;
double lobeSampleDegrees(int sample);

// Luminance (Rec. 709 weights) of c(L) for V at lobeSampleDegrees(i); positive angles are on
// the mirror side, away from the light.
std::vector<double> sampleLobe(lighting::ModelId model, const lighting::Material& material,
                               double incidenceDegrees, LobePlane plane);

// One semicircular polar plot per plane: a single one when every model is isotropic, the
// tangent and bitangent planes side by side when any is anisotropic.
Drawing lobePlot(const LobeRequest& request, const Font& font);

} // namespace shadelab::figures
