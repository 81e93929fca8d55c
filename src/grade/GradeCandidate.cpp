// SPDX-License-Identifier: MIT
// The candidates of `shadelab grade` (GradeCandidate.h).

#include "grade/GradeCandidate.h"

#include <memory>
#include <stdexcept>

#include "lighting/ModelFile.h"
#include "lighting/Parameters.h"
#include "lighting/Registry.h"

namespace shadelab::grade {
namespace {

// The contract's values rule: a file parameter named as one of MODEL's takes the value the
// reference draws with (MODEL's defaults, --values, a probe's own h); the rest keep the file's
// defaults. A colour read into a float takes its first channel, a choice its index.
void shareValues(lighting::Material& drawn, const lighting::Material& shared,
                 lighting::ModelId against) {
    const lighting::ModelFile& file = *drawn.file;
    for (std::size_t i = 0; i < file.parameters.size(); ++i) {
        const lighting::ModelParameter& p = file.parameters[i];
        const lighting::Parameter* row = lighting::findParameter(p.name);
        if (!row || !lighting::modelReads(against, row->key)) {
            continue;
        }
        glm::vec3 value = lighting::valueOf(*row, shared);
        if (p.type != lighting::ModelParameterType::Colour) {
            value = glm::vec3(value.x);
        }
        lighting::setModelFileValue(drawn, i, value);
    }
}

} // namespace

Candidate loadCandidate(const std::string& file, const GradeRequest& request) {
    const std::string prefix = "builtin:";
    if (file.rfind(prefix, 0) == 0) {
        const auto id = lighting::findModel(file.substr(prefix.size()));
        if (!id) {
            throw std::runtime_error(file + ": no built-in model of that name");
        }
        return {[id = *id](scene::Scene& scene) {
            scene.changeEveryMaterial([id](lighting::Material& m) { m.model = id; });
        }};
    }
    const std::shared_ptr<const lighting::ModelFile> model = lighting::loadModelFile(file, file);
    return {[model, against = request.against](scene::Scene& scene) {
        scene.changeEveryMaterial([&](lighting::Material& m) {
            const lighting::Material shared = m;
            lighting::useModelFile(m, model);
            shareValues(m, shared, against);
        });
    }};
}

} // namespace shadelab::grade
