// SPDX-License-Identifier: MIT
#include "scene/Placement.h"

#include <glm/gtc/matrix_transform.hpp>

namespace shadelab::scene {

bool Placement::turns() const {
    return rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

bool Placement::isIdentity() const {
    return offset == glm::vec3(0.0f) && !turns() && scale == glm::vec3(1.0f);
}

glm::mat4 Placement::before() const {
    if (!turns()) {
        return glm::translate(glm::mat4(1.0f), offset); // the pivot cancels
    }
    return glm::translate(glm::mat4(1.0f), pivot + offset) * glm::mat4_cast(rotation) *
           glm::translate(glm::mat4(1.0f), -pivot);
}

glm::mat4 Placement::after() const {
    return glm::scale(glm::mat4(1.0f), scale);
}

void Placement::repivot(const glm::vec3& newPivot) {
    // T(p' + t') R T(-p') = T(p + t) R T(-p) when t' = t + (p - p') - R (p - p').
    const glm::vec3 shift = pivot - newPivot;
    offset += shift - rotation * shift;
    pivot = newPivot;
}

} // namespace shadelab::scene
