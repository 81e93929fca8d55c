// SPDX-License-Identifier: MIT
#include "web/Describe.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "lighting/Evaluate.h"
#include "lighting/Registry.h"
#include "lighting/Terms.h"
#include "scene/SceneLoader.h"
#include "scene/loader/AssetReader.h"
#include "web/EditJson.h"
#include "web/ParameterTable.h"

namespace shadelab::web {

using nlohmann::json;

namespace {

std::string_view kindName(lighting::ParameterKind kind) {
    switch (kind) {
    case lighting::ParameterKind::Colour:
        return "color";
    case lighting::ParameterKind::Choice:
        return "choice";
    case lighting::ParameterKind::Scalar:
        break;
    }
    return "scalar";
}

// A value as the page moves it: three numbers for a colour, one for a scalar or a choice
// (the index of its name).
json valueIn(const lighting::Parameter& p, const lighting::Material& m) {
    const glm::vec3 v = lighting::valueOf(p, m);
    return p.kind == lighting::ParameterKind::Colour ? json::array({v.r, v.g, v.b})
                                                     : json::array({v.x});
}

json modelJson(const lighting::ModelInfo& info) {
    json parameters = json::array();
    const lighting::Material defaults;
    lighting::Material preset = defaults;
    preset.model = *lighting::findModel(info.name);
    preset = lighting::withPreset(preset);
    for (const lighting::Parameter* p : parametersOf(info)) {
        json entry{{"key", p->key},
                   {"label", p->label},
                   {"kind", kindName(p->kind)},
                   {"surface", lighting::isSurfaceParameter(*p)},
                   {"min", p->slider.min},
                   {"max", p->slider.max},
                   {"log", p->slider.logarithmic},
                   {"default", valueIn(*p, defaults)},
                   {"preset", valueIn(*p, preset)}};
        if (p->kind == lighting::ParameterKind::Choice) {
            entry["options"] = json::array();
            for (std::string_view name : p->choices) {
                entry["options"].push_back(name);
            }
        }
        parameters.push_back(entry);
    }
    return {{"name", info.name}, {"summary", info.summary}, {"parameters", parameters}};
}

} // namespace

std::vector<float> checkedValue(const std::string& key, const std::vector<float>& value) {
    const lighting::Parameter* p = lighting::findParameter(key);
    if (p == nullptr) {
        throw std::invalid_argument("values." + key + ": no such material parameter");
    }
    const bool colour = p->kind == lighting::ParameterKind::Colour;
    if (value.size() != (colour ? 3u : 1u)) {
        throw std::invalid_argument("values." + key + ": give " +
                                    (colour ? "3 numbers" : "1 number"));
    }
    for (float v : value) {
        const bool valid =
            p->kind == lighting::ParameterKind::Choice
                ? v >= 0 && v < static_cast<float>(p->choices.size()) && v == std::floor(v)
                : p->valid.contains(v);
        if (!valid) {
            throw std::invalid_argument(
                "values." + key + ": " + std::to_string(v) + " is out of range; " +
                (p->kind == lighting::ParameterKind::Choice
                     ? "the index of one of its " + std::to_string(p->choices.size()) + " choices"
                     : p->valid.describe(p->kind)));
        }
    }
    return value;
}

namespace {

// The value a name finds, else an error that lists the `accepted` names (from their
// registries, so a new model, shading, tone map or term is listed without an edit here).
template <typename Find>
auto byName(const json& value, const char* key, Find find,
            const std::vector<std::string>& accepted) {
    const std::string name = value.get<std::string>();
    const auto found = find(name);
    if (!found) {
        std::string list;
        for (const std::string& each : accepted) {
            list += (list.empty() ? "" : ", ") + each;
        }
        throw std::invalid_argument(std::string(key) + ": unknown \"" + name + "\"; one of " +
                                    list);
    }
    return *found;
}

std::vector<std::string> modelNames() {
    std::vector<std::string> names;
    for (const lighting::ModelInfo& info : lighting::models()) {
        names.emplace_back(info.name);
    }
    return names;
}

// "time" (seconds, >= 0), "playing" (bool), "speed" (0 < speed <= 16).
void applyClock(Clock& clock, const json& changes) {
    if (changes.contains("time")) {
        const double t = changes["time"].get<double>();
        if (!(t >= 0.0 && t < 1e6)) {
            throw std::invalid_argument("time: " + std::to_string(t) +
                                        " is out of range; seconds from 0");
        }
        clock.time = t;
    }
    if (changes.contains("speed")) {
        const double speed = changes["speed"].get<double>();
        if (!(speed > 0.0 && speed <= 16.0)) {
            throw std::invalid_argument("speed: " + std::to_string(speed) +
                                        " is out of range; more than 0, at most 16");
        }
        clock.speed = speed;
    }
    if (changes.contains("playing")) {
        clock.playing = changes["playing"].get<bool>();
    }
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
    for (const lighting::Parameter* p : parametersOf(active)) {
        values[std::string(p->key)] = session.valueOf(std::string(p->key));
    }
    const glm::vec3 light = session.lightVector();
    const auto& lights = session.scene().lights.lights();
    const bool directional =
        !lights.empty() && lights.front().type == scene::LightType::Directional;
    json state{
        {"scene", session.sceneName()},
        {"model", c.model ? json(lighting::model(*c.model).name) : json(nullptr)},
        {"activeModel", active.name},
        {"modelFile", c.modelFile ? json(c.modelFile->fileName) : json(nullptr)},
        {"shading", c.shading ? json(lighting::shadingName(*c.shading)) : json(nullptr)},
        {"preset", c.preset},
        {"values", values},
        {"light", {light.x, light.y, light.z}},
        {"lightKind", lights.empty() ? "none"
                      : directional  ? "direction"
                                     : "position"},
        {"exposure", c.display.exposureEv},
        {"tonemap", lighting::toneMapName(c.display.toneMap)},
        {"term", lighting::termName(c.term)},
        {"lod", session.levelOfDetail()},
        {"maps", session.surfaceMaps()},
        // The sky's light: null where the scene has no sky to light with.
        {"environmentLight",
         session.scene().sky ? json(session.scene().environmentLightOn()) : json(nullptr)},
        {"animated", session.animated()},
        {"time", session.clock().time},
        {"playing", session.clock().playing},
        {"speed", session.clock().speed},
        {"edit", editState(session)},
    };
    return {{"scenes", scenes},
            // The built-in images fetched when a scene first names them (files.js fetches
            // them for a file from disk that names one).
            {"lazyAssets", scene::loader::lazyAssetNames()},
            {"models", models},
            {"shadings", lighting::shadingNames()},
            {"tonemaps", lighting::toneMapNames()},
            {"terms", lighting::termNames()},
            {"state", state}};
}

void apply(WebSession& session, const json& asked) {
    const bool loads = asked.contains("scene");
    if (loads) {
        const std::string name = asked["scene"].get<std::string>();
        if (const auto failure = session.load(name)) {
            throw std::invalid_argument(*failure);
        }
    }
    // The viewer's controls first (EditJson.h): the selection, an object's own edits, lights,
    // shadows, undo; what they leave are the page's choices for every object.
    const json changes = applyEdits(session, asked);
    Choices next = session.choices();
    if (loads) {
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
                                 lighting::shadingNames()));
    }
    if (changes.contains("preset")) {
        next.preset = changes["preset"].get<bool>();
        next.values.clear();
    }
    if (changes.contains("values")) {
        for (const auto& [key, value] : changes["values"].items()) {
            next.values[key] = checkedValue(key, value.get<std::vector<float>>());
        }
    }
    if (changes.contains("exposure")) {
        next.display.exposureEv = changes["exposure"].get<double>();
    }
    if (changes.contains("tonemap")) {
        next.display.toneMap = byName(
            changes["tonemap"], "tonemap",
            [](const std::string& n) { return lighting::findToneMap(n); },
            lighting::toneMapNames());
    }
    if (changes.contains("term")) {
        next.term = byName(
            changes["term"], "term", [](const std::string& n) { return lighting::findTerm(n); },
            lighting::termNames());
    }
    if (loads) {
        session.choose(next); // a new scene starts its history here
    } else {
        // A slider held is one entry (closeEdit ends it); a model or shading each its own.
        session.chooseRecorded(next, changes.contains("values") ? "values" : "");
    }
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
    if (changes.contains("maps")) {
        session.setSurfaceMaps(changes["maps"].get<bool>());
    }
    if (changes.value("skyAnchor", false)) {
        session.toggleSkyAnchor();
    }
    applyClock(session.clock(), changes);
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
