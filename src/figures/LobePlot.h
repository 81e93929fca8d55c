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

inline constexpr int lobeSamples = 721; // V from -90 to +90 degrees in quarter degrees

// Luminance (Rec. 709 weights) of c(L) for V at -90 + i/4 degrees, i = 0..720; positive
// angles are on the mirror side, away from the light.
std::vector<double> sampleLobe(lighting::ModelId model, const lighting::Material& material,
                               double incidenceDegrees, LobePlane plane);

// One semicircular polar plot per plane: a single one when every model is isotropic, the
// tangent and bitangent planes side by side when any is anisotropic.
Drawing lobePlot(const LobeRequest& request, const Font& font);

} // namespace shadelab::figures
