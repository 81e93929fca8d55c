// SPDX-License-Identifier: MIT
#include "scene/ModelScene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <system_error>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "scene/SceneLoader.h"
#include "scene/Text.h"

namespace shadelab::scene {
namespace {

using nlohmann::ordered_json;

std::string lowerExtension(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    for (char& c : extension) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return extension;
}

ordered_json vec(const glm::dvec3& v) {
    return ordered_json::array({v.x, v.y, v.z});
}

ordered_json directional(const glm::dvec3& direction, double color) {
    return {{"type", "directional"}, {"direction", vec(direction)}, {"color", color}};
}

// The documented default (docs/scene-format.md, "A model file alone"); `framing` places the
// camera, `withLights` adds the key, fill and rim lights.
ordered_json defaultScene(const std::filesystem::path& model, const ModelSceneOptions& options,
                          const Framing& framing, bool withLights) {
    const std::string stem = model.stem().string();
    ordered_json mesh{{"file", model.filename().string()}};
    if (options.fileLights && lowerExtension(model) != ".obj") {
        mesh["useFileLights"] = true;
    }
    ordered_json lights = ordered_json::array();
    if (withLights) {
        // Directions are the way the light travels; the camera looks along -(1, 1, 2).
        lights.push_back(directional({1, -3, -3}, 0.9));     // key: above, left of the camera
        lights.push_back(directional({-3, -0.5, -1}, 0.35)); // fill: right, low
        lights.push_back(directional({1, -2, 2}, 0.6));      // rim: behind, above
    }
    return {{"format", 1},
            {"name", stem},
            {"size", {1280, 720}},
            {"background", {0.08, 0.09, 0.12}},
            {"colorSpace", "srgb"},
            {"ambient", 0.15},
            {"camera",
             {{"eye", vec(framing.eye)},
              {"target", vec(framing.target)},
              {"up", {0, 1, 0}},
              {"fovY", framing.fovYDegrees},
              {"near", framing.near},
              {"far", framing.far}}},
            {"lights", lights},
            {"objects",
             {{{"name", stem},
               {"mesh", mesh},
               {"material", {{"model", "phong"}, {"rd", 0.7}, {"rs", 0.3}, {"h", 32}}}}}}};
}

// The loader's message names the scene made around the model ("duck.glb:1:80:
// objects[0].mesh.file: mesh file duck.glb: ..."); the user gave only the model, so the line
// names it instead and keeps what the model got wrong.
std::string modelMessage(const std::string& message, const std::filesystem::path& model) {
    const std::string key = ": objects[0].mesh.";
    const std::size_t at = message.find(key);
    if (at == std::string::npos) {
        return message;
    }
    const std::size_t rest = message.find(": ", at + key.size());
    std::string what = rest == std::string::npos ? message : message.substr(rest + 2);
    for (const std::string& name : {model.string(), model.filename().string()}) {
        const std::string named = "mesh file " + printableWord(name, 256);
        if (what.rfind(named, 0) == 0) {
            what = what.substr(named.size());
            return printableWord(model.string(), 256) + what; // ": ..." or ", line N: ..."
        }
    }
    return printableWord(model.string(), 256) + ": " + what;
}

// The world-space box of every vertex drawn at t = 0; empty (low > high) when nothing is.
void drawnBounds(const Scene& scene, glm::dvec3& low, glm::dvec3& high) {
    low = glm::dvec3(std::numeric_limits<double>::max());
    high = -low;
    const std::vector<glm::mat4> world = scene.worldMatrices(0.0);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (!scene.objects[i].mesh) {
            continue;
        }
        for (const geometry::Vertex& v : scene.objects[i].mesh->vertices) {
            const glm::dvec3 p(glm::vec3(world[i] * glm::vec4(v.position, 1.0f)));
            low = glm::min(low, p);
            high = glm::max(high, p);
        }
    }
}

Scene parseMade(const ordered_json& json, const std::filesystem::path& model,
                const std::filesystem::path& folder) {
    const std::string text = json.dump(2);
    Scene scene = parseScene(text, model.string(), folder);
    return scene;
}

} // namespace

bool isModelFile(const std::filesystem::path& path) {
    const std::string extension = lowerExtension(path);
    return extension == ".obj" || extension == ".gltf" || extension == ".glb";
}

Framing frameBounds(const glm::dvec3& low, const glm::dvec3& high) {
    const bool empty = !(low.x <= high.x && low.y <= high.y && low.z <= high.z);
    const glm::dvec3 centre = empty ? glm::dvec3(0.0) : 0.5 * (low + high);
    double radius = empty ? 1.0 : 0.5 * glm::length(high - low);
    // A model of one point (or all at one place) still gets a camera that can look at it.
    radius = std::max(radius, 1e-6 * std::max(1.0, glm::length(centre)));
    const double fovY = 40.0;
    const double distance = 1.1 * radius / std::sin(fovY / 2.0 * std::acos(-1.0) / 180.0);
    const glm::dvec3 direction = glm::normalize(glm::dvec3(1.0, 1.0, 2.0));
    return {centre + distance * direction, centre, fovY, 0.01 * distance, distance + 4.0 * radius};
}

Scene loadModelScene(const std::filesystem::path& model, const ModelSceneOptions& options) {
    std::error_code error;
    const auto status = std::filesystem::status(model, error);
    const std::string shown = printableWord(model.string(), 256);
    if (!std::filesystem::exists(status)) {
        throw SceneError(shown + ": cannot read model file: no such file; check the path");
    }
    if (!std::filesystem::is_regular_file(status)) {
        throw SceneError(shown + ": cannot read model file: not a regular file; give the path of "
                                 "an .obj, .gltf or .glb file");
    }
    const std::filesystem::path folder =
        model.parent_path().empty() ? std::filesystem::path(".") : model.parent_path();
    // Read once to find what the model draws and whether it brings lights, then made again
    // from the final text, so the scene drawn is the scene --save-scene writes.
    const Framing placeholder = frameBounds(glm::dvec3(-1.0), glm::dvec3(1.0));
    const Scene first = [&] {
        try {
            return parseMade(defaultScene(model, options, placeholder, true), model, folder);
        } catch (const SceneError& e) {
            throw SceneError(modelMessage(e.what(), model));
        }
    }();
    glm::dvec3 low, high;
    drawnBounds(first, low, high);
    const bool fileLit = options.fileLights && first.modelLights > 0;
    const ordered_json json = defaultScene(model, options, frameBounds(low, high), !fileLit);
    Scene scene = parseMade(json, model, folder);
    scene.madeSource = Scene::MadeSource{json.dump(2), folder, model, options.fileLights};
    if (low.x > high.x) {
        scene.loadWarnings.push_back(shown + ": the model draws nothing (no triangles in its "
                                             "default scene); check that it has meshes");
    }
    return scene;
}

} // namespace shadelab::scene
