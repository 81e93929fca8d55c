// SPDX-License-Identifier: MIT
#include "lighting/Maps.h"

#include <algorithm>

#include "lighting/Parameters.h"

namespace shadelab::lighting {

bool specularMapTargetsF0(ModelId model) {
    return modelReads(model, "f0");
}

std::vector<RoughnessTarget> roughnessMapTargets(ModelId model) {
    // In the table's order; each row a model reads is its own "roughness" of some kind.
    static constexpr RoughnessTarget candidates[] = {
        {"h", false},     {"roughness", true}, {"smoothness", false}, {"alphaX", true},
        {"alphaY", true}, {"nu", false},       {"nv", false}};
    std::vector<RoughnessTarget> targets;
    for (const RoughnessTarget& t : candidates) {
        if (modelReads(model, t.key)) {
            targets.push_back(t);
        }
    }
    return targets;
}

void applySpecularMap(Material& m, const glm::dvec3& s) {
    glm::vec3& target = specularMapTargetsF0(m.model) ? m.f0 : m.rs;
    target = glm::vec3(glm::dvec3(target) * s);
}

void applyRoughnessMap(Material& m, double g) {
    for (const RoughnessTarget& t : roughnessMapTargets(m.model)) {
        float& value = m.*findParameter(t.key)->scalar;
        const double mapped = static_cast<double>(value) * g;
        value = static_cast<float>(t.positive ? std::max(mapped, minimumRoughness) : mapped);
    }
}

} // namespace shadelab::lighting
