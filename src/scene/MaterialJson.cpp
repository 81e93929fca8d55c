// SPDX-License-Identifier: MIT
#include "scene/MaterialJson.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "lighting/ModelFile.h"
#include "lighting/Parameters.h"
#include "lighting/Registry.h"
#include "scene/loader/MaterialReader.h"

namespace shadelab::scene::writer {
namespace {

using nlohmann::ordered_json;

void builtinRows(ordered_json& out, const lighting::Material& m, bool surfaceOnly) {
    for (const lighting::Parameter& p : lighting::parameters()) {
        if (surfaceOnly && !lighting::isSurfaceParameter(p)) {
            continue;
        }
        const glm::vec3 value = lighting::valueOf(p, m);
        switch (p.kind) {
        case lighting::ParameterKind::Colour:
            out[std::string(p.key)] = colour(value);
            break;
        case lighting::ParameterKind::Scalar:
            out[std::string(p.key)] = shortest(value.x);
            break;
        case lighting::ParameterKind::Choice:
            out[std::string(p.key)] = std::string(lighting::choiceName(p, m));
            break;
        }
    }
}

// As the loader reads it back: a "builtin:" name stays one; a file on disk is relative to
// `base`, which the writer then makes relative to the saved file as every other path.
std::string modelFilePath(const lighting::ModelFile& file, const std::filesystem::path& base) {
    const std::filesystem::path path =
        file.path.empty() ? std::filesystem::path(file.fileName) : file.path;
    if (!path.is_absolute()) {
        return path.generic_string();
    }
    const std::filesystem::path relative = path.lexically_relative(base);
    return relative.empty() ? path.string() : relative.generic_string();
}

} // namespace

double shortest(float value) {
    char text[32];
    for (int digits = 6; digits <= 9; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, static_cast<double>(value));
        if (std::strtof(text, nullptr) == value) {
            break;
        }
    }
    return std::strtod(text, nullptr);
}

ordered_json vec(const glm::vec3& v) {
    return ordered_json::array({shortest(v.x), shortest(v.y), shortest(v.z)});
}

ordered_json colour(const glm::vec3& c) {
    return c.r == c.g && c.g == c.b ? ordered_json(shortest(c.r)) : vec(c);
}

ordered_json material(const lighting::Material& m, const std::filesystem::path& base) {
    if (!m.file) {
        ordered_json out{{"model", std::string(lighting::model(m.model).name)},
                         {"shading", std::string(lighting::shadingName(m.shading))}};
        builtinRows(out, m, false);
        return out;
    }
    ordered_json out{{"model", modelFilePath(*m.file, base)},
                     {"shading", std::string(lighting::shadingName(m.shading))}};
    for (std::size_t i = 0; i < m.file->parameters.size(); ++i) {
        const lighting::ModelParameter& p = m.file->parameters[i];
        const glm::vec3 value = lighting::modelFileValue(m, i);
        switch (p.type) {
        case lighting::ModelParameterType::Float:
            out[p.name] = shortest(value.x);
            break;
        case lighting::ModelParameterType::Bool:
            out[p.name] = value.x != 0.0f;
            break;
        case lighting::ModelParameterType::Colour:
            out[p.name] = colour(value);
            break;
        }
    }
    builtinRows(out, m, true);
    return out;
}

void dropOtherModelsKeys(ordered_json& before, const lighting::Material& m) {
    if (!before.is_object()) {
        return;
    }
    const std::vector<std::string> everyModel = loader::keysOfEveryModel();
    std::vector<std::string> gone;
    for (const auto& item : before.items()) {
        const std::string& key = item.key();
        const bool common =
            std::find(everyModel.begin(), everyModel.end(), key) != everyModel.end();
        const bool kept = common || (m.file ? m.file->find(key) != nullptr
                                            : lighting::findParameter(key) != nullptr);
        if (!kept) {
            gone.push_back(key);
        }
    }
    for (const std::string& key : gone) {
        before.erase(key);
    }
}

} // namespace shadelab::scene::writer
