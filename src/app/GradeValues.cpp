// SPDX-License-Identifier: MIT
// --values (GradeValues.h).

#include "app/GradeValues.h"

#include <nlohmann/json.hpp>

#include "cli/Arguments.h"
#include "lighting/Parameters.h"
#include "lighting/Registry.h"

namespace shadelab::app {
namespace {

glm::vec3 readValue(const lighting::Parameter& p, const nlohmann::json& v) {
    const std::string where = "--values: \"" + std::string(p.key) + "\"";
    if (p.kind == lighting::ParameterKind::Choice) {
        const auto index =
            v.is_string() ? lighting::findChoice(p, v.get<std::string>()) : std::nullopt;
        if (!index) {
            std::string names;
            for (const std::string_view c : p.choices) {
                names += (names.empty() ? "" : ", ") + std::string(c);
            }
            throw cli::UsageError(where + " must be one of " + names);
        }
        return glm::vec3(static_cast<float>(*index));
    }
    glm::vec3 value{0.0f};
    if (v.is_number()) {
        value = glm::vec3(v.get<float>());
    } else if (p.kind == lighting::ParameterKind::Colour && v.is_array() && v.size() == 3 &&
               v[0].is_number() && v[1].is_number() && v[2].is_number()) {
        value = {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()};
    } else {
        throw cli::UsageError(where + " must be " +
                              (p.kind == lighting::ParameterKind::Colour
                                   ? std::string("a number or [r, g, b]")
                                   : std::string("a number")));
    }
    const int channels = p.kind == lighting::ParameterKind::Colour ? 3 : 1;
    for (int k = 0; k < channels; ++k) {
        if (!p.valid.contains(value[k])) {
            throw cli::UsageError(where + " must be " + p.valid.describe(p.kind) + ", got " +
                                  v.dump());
        }
    }
    return value;
}

} // namespace

lighting::Material gradeValues(lighting::ModelId model, const std::string& json) {
    lighting::Material m;
    m.model = model;
    if (json.empty()) {
        return m;
    }
    const nlohmann::json values = nlohmann::json::parse(json, nullptr, false);
    if (values.is_discarded() || !values.is_object()) {
        throw cli::UsageError("--values must be a JSON object, e.g. --values '{\"h\": 40}'");
    }
    std::vector<std::string> reads;
    for (const lighting::Parameter& p : lighting::parameters()) {
        if (lighting::modelReads(model, p.key)) {
            reads.emplace_back(p.key);
        }
    }
    for (const auto& [key, value] : values.items()) {
        const lighting::Parameter* p = lighting::findParameter(key);
        if (!p || !lighting::modelReads(model, key)) {
            throw cli::UsageError("--values: " + std::string(lighting::model(model).name) +
                                  " has no parameter \"" + key + "\"" +
                                  cli::didYouMean(key, reads));
        }
        lighting::setValue(*p, m, readValue(*p, value));
    }
    return m;
}

} // namespace shadelab::app
