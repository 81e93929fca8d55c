// SPDX-License-Identifier: MIT
#pragma once
// The cone factor of a spot light (LIGHTING.md, Notation), in double.

namespace shadelab::lighting {

// cosTheta = (-L) . normalize(direction). Between the cones the factor ramps linearly in the
// cosine; inner == outer is the course's hard-edged reflector: 1 inside, 0 outside.
inline double spotFactor(double cosTheta, double cosInner, double cosOuter) {
    if (cosInner > cosOuter) {
        const double ramp = (cosTheta - cosOuter) / (cosInner - cosOuter);
        return ramp < 0.0 ? 0.0 : (ramp > 1.0 ? 1.0 : ramp);
    }
    return cosTheta >= cosOuter ? 1.0 : 0.0;
}

} // namespace shadelab::lighting
