// SPDX-License-Identifier: MIT
// The viewer's controls on the page, as JSON (EditJson.h, docs/web.md "The viewer's
// controls"): each key becomes one of WebSession's recorded edits, which make the viewer's
// scene edits; bad values throw, naming the key and what it accepts.

#include "web/EditJson.h"

#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "lighting/Parameters.h"
#include "lighting/Registry.h"
#include "scene/LightTypeNames.h"
#include "scene/Lights.h"
#include "scene/SceneEdits.h"
#include "web/Describe.h"

namespace shadelab::web {
namespace {

using nlohmann::json;

glm::vec3 vec3Of(const json& value, const std::string& key, float low) {
    const auto v = value.get<std::vector<float>>();
    if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) ||
        v[0] < low || v[1] < low || v[2] < low) {
        throw std::invalid_argument(key + ": give three finite numbers" +
                                    (low > -1e30f ? ", none below " + std::to_string(low) : ""));
    }
    return {v[0], v[1], v[2]};
}

// {"index", then any of "type", "color", "attenuation", "inner", "outer", "castsShadows",
// "position", "direction"}: the viewer's light panel and its shadow panel's checkboxes.
void editLight(WebSession& session, const json& edit) {
    const auto& lights = session.scene().lights.lights();
    const std::size_t i = edit.at("index").get<std::size_t>();
    if (i >= lights.size()) {
        throw std::invalid_argument("lightEdit.index: " + std::to_string(i) + " is past the " +
                                    std::to_string(lights.size()) + " lights");
    }
    const std::string group = "light " + std::to_string(i);
    scene::Light light = lights[i];
    if (edit.contains("type")) {
        const std::string name = edit["type"].get<std::string>();
        if (light.type == scene::LightType::Flashlight && name != "flashlight") {
            throw std::invalid_argument("lightEdit.type: the flashlight is the camera's");
        }
        const std::optional<scene::LightType> type = scene::findLightType(name);
        // The flashlight stays the camera's (checked above): no other light becomes one.
        if (!type || (*type == scene::LightType::Flashlight) !=
                         (light.type == scene::LightType::Flashlight)) {
            throw std::invalid_argument("lightEdit.type: \"" + name +
                                        "\" is not one of point, directional, spot");
        }
        light.type = *type;
    }
    if (edit.contains("color")) {
        light.color = vec3Of(edit["color"], "lightEdit.color", 0.0f);
    }
    if (edit.contains("attenuation")) {
        light.attenuation = vec3Of(edit["attenuation"], "lightEdit.attenuation", 0.0f);
        // kc = kl = kq = 0 would divide by zero in the shader, as the viewer's panel says.
        if (light.attenuation.x + light.attenuation.y + light.attenuation.z <= 0.0f) {
            light.attenuation.x = 1e-3f;
        }
    }
    light.innerDegrees = edit.value("inner", light.innerDegrees);
    light.outerDegrees = edit.value("outer", light.outerDegrees);
    if (!(light.innerDegrees >= 0.0f && light.innerDegrees <= light.outerDegrees &&
          light.outerDegrees < 90.0f)) {
        throw std::invalid_argument("lightEdit: the cone needs 0 <= inner <= outer < 90 degrees");
    }
    if (edit.contains("castsShadows") && edit["castsShadows"].get<bool>() != light.castsShadows) {
        std::size_t casting = 0;
        for (const scene::Light& other : lights) {
            casting += other.castsShadows ? 1 : 0;
        }
        if (!light.castsShadows && casting >= scene::maxShadowLights) {
            throw std::invalid_argument("lightEdit.castsShadows: at most " +
                                        std::to_string(scene::maxShadowLights) +
                                        " lights cast shadows; untick another first");
        }
        light.castsShadows = !light.castsShadows;
    }
    session.setLight(i, light, group);
    if (edit.contains("position")) {
        session.moveLight(i, vec3Of(edit["position"], "lightEdit.position", -1e38f), group);
    }
    if (edit.contains("direction")) {
        const glm::vec3 d = vec3Of(edit["direction"], "lightEdit.direction", -1e38f);
        if (d == glm::vec3(0.0f)) {
            throw std::invalid_argument("lightEdit.direction: not (0, 0, 0)");
        }
        session.turnLight(i, d, group);
    }
}

void editShadows(WebSession& session, const json& edit) {
    scene::ShadowMaps maps = session.scene().shadowMaps;
    maps.size = edit.value("size", maps.size);
    if (maps.size < 256 || maps.size > 8192 || (maps.size & (maps.size - 1)) != 0) {
        throw std::invalid_argument("shadowMaps.size: a power of two from 256 to 8192");
    }
    if (edit.contains("filter")) {
        const std::string filter = edit["filter"].get<std::string>();
        if (filter != "hard" && filter != "pcf") {
            throw std::invalid_argument("shadowMaps.filter: \"hard\" or \"pcf\"");
        }
        maps.filter = filter == "pcf" ? scene::ShadowFilter::Pcf : scene::ShadowFilter::Hard;
    }
    maps.radius = edit.value("radius", maps.radius);
    if (!(maps.radius >= 0.0f && maps.radius <= 8.0f)) {
        throw std::invalid_argument("shadowMaps.radius: from 0 to 8 texels");
    }
    session.setShadowMaps(maps, "shadow maps");
}

} // namespace

json applyEdits(WebSession& session, json changes) {
    if (changes.contains("select")) {
        session.select(changes["select"].is_null() ? -1 : changes["select"].get<int>());
        changes.erase("select");
    }
    if (changes.contains("scope")) {
        const std::string scope = changes["scope"].get<std::string>();
        if (scope != "object" && scope != "material") {
            throw std::invalid_argument("scope: \"" + scope +
                                        "\" is not \"object\" or \"material\"");
        }
        session.setNamedScope(scope == "material");
        session.closeEdit(); // the other scope's edits are other entries
        changes.erase("scope");
    }
    if (session.selected() >= 0) {
        // The material rows edit the selected object alone, as the viewer's "Selected" section
        // does, or the named material it wears for every object that wears it, as the viewer's
        // "Materials" section does (docs/web.md, "The viewer's controls").
        const bool named = session.namedScope() && session.selectedNamedMaterial();
        const auto edit = [&](const std::function<void(lighting::Material&)>& change,
                              const std::string& group) {
            named ? session.editNamed(change, group) : session.editSelected(change, group);
        };
        if (changes.contains("model") && !changes["model"].is_null()) {
            const auto model = lighting::findModel(changes["model"].get<std::string>());
            if (!model) {
                throw std::invalid_argument("model: unknown \"" +
                                            changes["model"].get<std::string>() + "\"");
            }
            edit([&](lighting::Material& m) { m = scene::withModel(m, *model); }, "");
            changes.erase("model");
            changes.erase("preset");
        }
        if (changes.contains("shading") && !changes["shading"].is_null()) {
            const auto shading = lighting::findShading(changes["shading"].get<std::string>());
            if (!shading) {
                throw std::invalid_argument("shading: one of flat, gouraud, phong");
            }
            edit([&](lighting::Material& m) { m.shading = *shading; }, "");
            changes.erase("shading");
        }
        if (changes.contains("values")) {
            for (const auto& [key, value] : changes["values"].items()) {
                const std::vector<float> v = checkedValue(key, value.get<std::vector<float>>());
                const lighting::Parameter* p = lighting::findParameter(key);
                edit(
                    [&](lighting::Material& m) {
                        lighting::setValue(
                            *p, m, v.size() >= 3 ? glm::vec3(v[0], v[1], v[2]) : glm::vec3(v[0]));
                    },
                    "values." + key);
            }
            changes.erase("values");
        }
    }
    if (changes.contains("lightEdit")) {
        editLight(session, changes["lightEdit"]);
    }
    if (changes.contains("ambient")) {
        session.setAmbient(vec3Of(changes["ambient"], "ambient", 0.0f), "ambient");
    }
    if (changes.contains("shadowMaps")) {
        editShadows(session, changes["shadowMaps"]);
    }
    if ((changes.contains("environmentLight") || changes.contains("environmentIntensity")) &&
        session.scene().sky) {
        scene::EnvironmentLight light =
            session.scene().environmentLight.value_or(scene::EnvironmentLight{.on = false});
        light.on = changes.value("environmentLight", light.on);
        light.intensity = changes.value("environmentIntensity", light.intensity);
        if (!(light.intensity >= 0.0f && light.intensity <= scene::maxEnvironmentIntensity)) {
            throw std::invalid_argument("environmentIntensity: from 0 to 16");
        }
        session.setEnvironmentLight(
            light, changes.contains("environmentIntensity") ? "environment intensity" : "");
    }
    changes.erase("environmentLight");
    if (changes.value("undo", false)) {
        session.undo();
    }
    if (changes.value("redo", false)) {
        session.redo();
    }
    if (changes.value("closeEdit", false)) {
        session.closeEdit();
    }
    return changes;
}

json editState(const WebSession& session) {
    const scene::Scene& scene = session.scene();
    json lights = json::array();
    for (const scene::Light& light : scene.lights.lights()) {
        lights.push_back(
            {{"type", std::string(scene::lightTypeName(light.type))},
             {"color", {light.color.r, light.color.g, light.color.b}},
             {"position", {light.position.x, light.position.y, light.position.z}},
             {"direction", {light.direction.x, light.direction.y, light.direction.z}},
             {"attenuation", {light.attenuation.x, light.attenuation.y, light.attenuation.z}},
             {"inner", light.innerDegrees},
             {"outer", light.outerDegrees},
             {"castsShadows", light.castsShadows}});
    }
    json selected = nullptr;
    if (session.selected() >= 0) {
        const auto i = static_cast<std::size_t>(session.selected());
        const std::string named = session.loadedMaterialName(i);
        const std::optional<scene::MaterialId> shared = session.selectedNamedMaterial();
        selected = {
            {"index", i},
            {"name", scene.objects[i].name},
            {"model", lighting::model(scene.materialOf(i).model).name},
            {"material", session.ownMaterial(i) || named.empty() ? json(nullptr) : json(named)},
            {"own", session.ownMaterial(i)},
            // How many objects an edit of the named material reaches; 0: it wears none.
            {"users", shared ? scene::usersOf(scene, *shared) : 0},
            {"scope", shared && session.namedScope() ? "material" : "object"}};
    }
    const glm::vec3 ambient = session.ambient();
    return {{"selected", selected},
            {"lights", lights},
            {"ambient", {ambient.r, ambient.g, ambient.b}},
            {"environmentIntensity",
             scene.environmentLight ? json(scene.environmentLight->intensity) : json(nullptr)},
            {"shadowMaps",
             {{"size", scene.shadowMaps.size},
              {"filter", scene.shadowMaps.filter == scene::ShadowFilter::Pcf ? "pcf" : "hard"},
              {"radius", scene.shadowMaps.radius}}},
            {"undo", session.history().undoCount()},
            {"redo", session.history().redoCount()}};
}

} // namespace shadelab::web
