// SPDX-License-Identifier: MIT
#pragma once
// The scene writer's JSON for numbers and materials (scene/SceneWriter.h): a built-in
// model's material with every row of the parameter table, and a model file's material as
// the file and its declared parameters (docs/scene-format.md, "Model files").

#include <filesystem>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "lighting/Material.h"

namespace shadelab::scene::writer {

// The shortest decimal that reads back as the same float: "0.385", not 0.38499999046325684.
double shortest(float value);
nlohmann::ordered_json vec(const glm::vec3& v);
// One number for a grey, else three.
nlohmann::ordered_json colour(const glm::vec3& c);

// The material's keys. A built-in model writes every row of the parameter table, so the
// material switches models in the file exactly as it did in the viewer. A model file writes
// its path, relative to `base` (the folder the scene's relative paths start from), and the
// values of the parameters it declares, beside the rows every model takes (opacity...).
nlohmann::ordered_json material(const lighting::Material& m, const std::filesystem::path& base);

// Removes from a material written before the keys that `m`'s model no longer takes: a model
// file's parameters once the model is a built-in, the built-in rows a file does not declare
// once it is a file. The loader would refuse either as an unknown key.
void dropOtherModelsKeys(nlohmann::ordered_json& before, const lighting::Material& m);

} // namespace shadelab::scene::writer
