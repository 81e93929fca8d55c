// SPDX-License-Identifier: MIT
#pragma once
// Where the viewer's gizmo put an object (docs/viewer.md, The object gizmo), on top of the
// transform steps of its file: moved by `offset`, turned by `rotation` about its own origin,
// and scaled by `scale` along its own axes, all in its parent's space:
//
//     M_local = T(pivot + offset) · R · T(-pivot) · S1 · … · Sn · S(scale)
//
// `pivot` is only where the turn is centred; repivot() moves it without changing the matrix.
// Plain data, so the viewer's undo history copies it, and the scene writer turns it into
// ordinary transform steps (translate, rotate, translate; scale), which the loader reads back.

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace shadelab::scene {

struct Placement {
    glm::vec3 pivot{0.0f};
    glm::vec3 offset{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};

    bool isIdentity() const;
    bool turns() const; // rotation is not the identity
    // T(pivot + offset) · R · T(-pivot): what acts after the file's steps.
    glm::mat4 before() const;
    // S(scale): what acts before them, on the mesh.
    glm::mat4 after() const;
    // The same matrix with the turn centred on `newPivot` (the object's origin now).
    void repivot(const glm::vec3& newPivot);
    bool operator==(const Placement&) const = default;
};

} // namespace shadelab::scene
