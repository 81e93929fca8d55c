#include "web/Describe.h"

#include <stdexcept>

#include "lighting/Registry.h"
#include "scene/SceneLoader.h"
#include "web/ParameterTable.h"

namespace shadelab::web {

using nlohmann::json;

namespace {

std::string_view kindName(WebParameter::Kind kind) {
    switch (kind) {
    case WebParameter::Kind::Color:
        return "color";
    case WebParameter::Kind::Distribution:
        return "choice";
    case WebParameter::Kind::Scalar:
        break;
    }
    return "scalar";
}

json valueIn(const WebParameter& p, const lighting::Material& m) {
    if (p.scalar != nullptr) {
        return json::array({m.*(p.scalar)});
    }
    if (p.color != nullptr) {
        const glm::vec3 c = m.*(p.color);
        return json::array({c.r, c.g, c.b});
    }
    return json::array({static_cast<int>(m.distribution)});
}

json modelJson(const lighting::ModelInfo& info) {
    json parameters = json::array();
    const lighting::Material defaults;
    lighting::Material preset = defaults;
    preset.model = *lighting::findModel(info.name);
    preset = lighting::withPreset(preset);
    for (const WebParameter& p : parametersOf(info)) {
        json entry{{"key", p.key},
                   {"label", p.label},
                   {"kind", kindName(p.kind)},
                   {"min", p.min},
                   {"max", p.max},
                   {"log", p.logarithmic},
                   {"default", valueIn(p, defaults)},
                   {"preset", valueIn(p, preset)}};
        if (p.kind == WebParameter::Kind::Distribution) {
            entry["options"] = {lighting::distributionName(lighting::Distribution::Beckmann),
                                lighting::distributionName(lighting::Distribution::Ggx)};
        }
        parameters.push_back(entry);
    }
    return {{"name", info.name}, {"summary", info.summary}, {"parameters", parameters}};
}

template <typename Find>
auto byName(const json& value, const char* key, Find find, const std::string& accepted) {
    const std::string name = value.get<std::string>();
    const auto found = find(name);
    if (!found) {
        throw std::invalid_argument(std::string(key) + ": unknown \"" + name + "\"; one of " +
                                    accepted);
    }
    return *found;
}

std::string modelNames() {
    std::string names;
    for (const lighting::ModelInfo& info : lighting::models()) {
        names += (names.empty() ? "" : ", ") + std::string(info.name);
    }
    return names;
}

} // namespace

json describe(WebSession& session) {
    json scenes = json::array();
    for (const scene::BuiltinScene& builtin : scene::builtinScenes()) {
        scenes.push_back(builtin.name);
    }
    json models = json::array();
    for (const lighting::ModelInfo& info : lighting::models()) {
        models.push_back(modelJson(info));
    }
    const Choices& c = session.choices();
    const lighting::ModelInfo& active = lighting::model(session.activeModel());
    json values = json::object();
    for (const WebParameter& p : parametersOf(active)) {
        values[std::string(p.key)] = session.valueOf(std::string(p.key));
    }
    const glm::vec3 light = session.lightVector();
    const auto& lights = session.scene().lights.lights();
    const bool directional =
        !lights.empty() && lights.front().type == scene::LightType::Directional;
    json state{
        {"scene", session.sceneName()},
        {"model", c.model ? json(lighting::model(*c.model).name) : json(nullptr)},
        {"activeModel", active.name},
        {"shading", c.shading ? json(lighting::shadingName(*c.shading)) : json(nullptr)},
        {"preset", c.preset},
        {"values", values},
        {"light", {light.x, light.y, light.z}},
        {"lightKind", lights.empty() ? "none"
                      : directional  ? "direction"
                                     : "position"},
        {"exposure", c.display.exposureEv},
        {"tonemap", lighting::toneMapName(c.display.toneMap)},
        {"lod", session.levelOfDetail()},
        // The sky's light: null where the scene has no sky to light with.
        {"environmentLight",
         session.scene().sky ? json(session.scene().environmentLightOn()) : json(nullptr)},
    };
    return {{"scenes", scenes},
            {"models", models},
            {"shadings", {"flat", "gouraud", "phong"}},
            {"tonemaps", {"none", "reinhard", "aces"}},
            {"state", state}};
}

void apply(WebSession& session, const json& changes) {
    Choices next = session.choices();
    if (changes.contains("scene")) {
        const std::string name = changes["scene"].get<std::string>();
        if (const auto failure = session.load(name)) {
            throw std::invalid_argument(*failure);
        }
        next.values.clear();
    }
    if (changes.contains("model")) {
        const auto before = next.model;
        next.model =
            changes["model"].is_null()
                ? std::nullopt
                : std::optional(byName(
                      changes["model"], "model",
                      [](const std::string& n) { return lighting::findModel(n); }, modelNames()));
        if (next.model != before) {
            next.values.clear();
        }
    }
    if (changes.contains("shading")) {
        next.shading = changes["shading"].is_null()
                           ? std::nullopt
                           : std::optional(byName(
                                 changes["shading"], "shading",
                                 [](const std::string& n) { return lighting::findShading(n); },
                                 "flat, gouraud, phong"));
    }
    if (changes.contains("preset")) {
        next.preset = changes["preset"].get<bool>();
        next.values.clear();
    }
    if (changes.contains("values")) {
        for (const auto& [key, value] : changes["values"].items()) {
            next.values[key] = value.get<std::vector<float>>();
        }
    }
    if (changes.contains("exposure")) {
        next.display.exposureEv = changes["exposure"].get<double>();
    }
    if (changes.contains("tonemap")) {
        next.display.toneMap = byName(
            changes["tonemap"], "tonemap",
            [](const std::string& n) { return lighting::findToneMap(n); }, "none, reinhard, aces");
    }
    session.choose(next);
    if (changes.contains("light")) {
        const auto v = changes["light"].get<std::vector<float>>();
        if (v.size() == 3) {
            session.setLightVector({v[0], v[1], v[2]});
        }
    }
    if (changes.value("flashlight", false)) {
        session.toggleFlashlight();
    }
    if (changes.contains("lod")) {
        session.setLevelOfDetail(changes["lod"].get<bool>());
    }
    if (changes.contains("environmentLight") && session.scene().sky) {
        scene::Scene& scene = session.scene();
        if (!scene.environmentLight) {
            scene.environmentLight = scene::EnvironmentLight{};
        }
        scene.environmentLight->on = changes["environmentLight"].get<bool>();
    }
    if (changes.value("skyAnchor", false)) {
        session.toggleSkyAnchor();
    }
}

json pickJson(WebSession& session, int x, int y) {
    const auto hit = session.pick(x, y);
    json line{{"pixel", {x, y}}};
    if (!hit) {
        line["object"] = nullptr;
        line["index"] = nullptr;
        return line;
    }
    const std::string& name = session.scene().objects[static_cast<std::size_t>(hit->index)].name;
    line["object"] = name.empty() ? json(nullptr) : json(name);
    line["index"] = hit->index;
    line["position"] = {hit->position.x, hit->position.y, hit->position.z};
    return line;
}

} // namespace shadelab::web
