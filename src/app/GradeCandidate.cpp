// SPDX-License-Identifier: MIT
// The candidates of `shadelab grade` (GradeCandidate.h).

#include "app/GradeCandidate.h"

#include <stdexcept>

#include "cli/Arguments.h"
#include "lighting/Registry.h"

namespace shadelab::app {

Candidate loadCandidate(const std::string& file, const GradeRequest&) {
    const std::string prefix = "builtin:";
    if (file.rfind(prefix, 0) == 0) {
        const auto id = lighting::findModel(file.substr(prefix.size()));
        if (!id) {
            throw std::runtime_error(file + ": no built-in model of that name");
        }
        return {[id = *id](scene::Scene& scene) {
            for (scene::Object& object : scene.objects) {
                object.material.model = id;
            }
        }};
    }
    throw std::runtime_error(file + ":1:1: model files are not read yet");
}

} // namespace shadelab::app
