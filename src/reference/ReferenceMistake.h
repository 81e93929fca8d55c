// SPDX-License-Identifier: MIT
#pragma once
// A mistake put in place in the reference, for `shadelab grade`'s catalogue (docs/exercises.md):
// the reference with a student's error in it, so that a wrong picture can be recognised by the
// project's bounds. The default is no mistake at all: the reference of LIGHTING.md.

#include "lighting/Evaluate.h"

namespace shadelab::reference {

struct ReferenceMistake {
    // c(L) with the mistake inside it, in place of the model's own; null: the model's.
    lighting::ReflectOverride reflect = nullptr;
    // The engine's mistakes, which a model file cannot make but a student's own engine can:
    bool noAttenuation = false;      // att = 1 for every point and spot light
    bool unnormalisedNormal = false; // Phong shading: the interpolated normal, not renormalised
    bool any() const { return reflect || noAttenuation || unnormalisedNormal; }
};

} // namespace shadelab::reference
