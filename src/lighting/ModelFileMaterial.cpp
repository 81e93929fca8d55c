// SPDX-License-Identifier: MIT
// A model file's parameters on a Material (lighting/Material.h): where each value lives.
#include <sstream>

#include "lighting/ModelFile.h"
#include "lighting/Parameters.h"

namespace shadelab::lighting {

bool isTexturedColour(const ModelParameter& p) {
    return p.type == ModelParameterType::Colour && (p.name == "rd" || p.name == "ra");
}

void useModelFile(Material& material, std::shared_ptr<const ModelFile> file) {
    material.fileValues.clear();
    material.file = std::move(file);
    if (!material.file) {
        return;
    }
    material.fileValues = material.file->defaults();
    for (std::size_t i = 0; i < material.fileValues.size(); ++i) {
        setModelFileValue(material, i, material.fileValues[i]);
    }
}

void useModelFileKeeping(Material& material, std::shared_ptr<const ModelFile> file) {
    const Material before = material;
    useModelFile(material, std::move(file));
    if (!material.file) {
        return;
    }
    for (std::size_t i = 0; i < material.file->parameters.size(); ++i) {
        const ModelParameter& p = material.file->parameters[i];
        const Parameter* row = findParameter(p.name);
        if (row == nullptr) {
            continue;
        }
        const bool sameKind =
            (row->kind == ParameterKind::Colour) == (p.type == ModelParameterType::Colour) &&
            row->kind != ParameterKind::Choice;
        const glm::vec3 value = valueOf(*row, before);
        if (sameKind && modelValueProblem(p, value).empty()) {
            setModelFileValue(material, i, value);
        }
    }
}

void setModelFileValue(Material& material, std::size_t index, const glm::vec3& value) {
    const ModelParameter& p = material.file->parameters.at(index);
    const glm::vec3 stored = p.type == ModelParameterType::Colour ? value : glm::vec3(value.x);
    material.fileValues.at(index) = stored;
    if (isTexturedColour(p)) {
        (p.name == "rd" ? material.rd : material.ra) = stored;
    }
}

glm::vec3 modelFileValue(const Material& material, std::size_t index) {
    return material.fileValues.at(index);
}

std::string modelValueProblem(const ModelParameter& p, const glm::vec3& value) {
    std::ostringstream allowed;
    switch (p.type) {
    case ModelParameterType::Bool:
        if (value.x == 0.0f || value.x == 1.0f) {
            return {};
        }
        return "true or false (or 0 or 1)";
    case ModelParameterType::Float:
        if (value.x >= p.min && value.x <= p.max) {
            return {};
        }
        allowed << "a number in [" << p.min << ", " << p.max << "]";
        return allowed.str();
    case ModelParameterType::Colour:
        for (int c = 0; c < 3; ++c) {
            if (!(value[c] >= 0.0f && value[c] <= 1.0f)) {
                return "a colour [r, g, b] (or one number), each in [0, 1]";
            }
        }
        return {};
    }
    return {};
}

} // namespace shadelab::lighting
