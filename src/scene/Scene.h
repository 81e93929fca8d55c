#pragma once
// Scene: what to draw, as plain data plus the two subjects (camera, lights) that programs observe.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/MeshData.h"
#include "lighting/Evaluate.h"
#include "lighting/Material.h"
#include "scene/Camera.h"
#include "scene/Lights.h"
#include "scene/Transform.h"

namespace shadelab::scene {

enum class ColorSpace { Linear, Srgb };

struct Object {
    std::string name;                               // optional, for messages and the UI
    std::string meshLabel;                          // e.g. "sphere 48x31", for the UI
    std::shared_ptr<const geometry::MeshData> mesh; // shared between objects that reuse it
    lighting::Material material;
    Transform transform;
};

struct ImageSize {
    int width = 1280;
    int height = 720;
    float aspectRatio() const { return static_cast<float>(width) / static_cast<float>(height); }
    bool operator==(const ImageSize&) const = default;
};

class Scene {
public:
    std::string name = "scene";
    ImageSize size;
    glm::vec3 background{0.0f};
    ColorSpace colorSpace = ColorSpace::Linear;
    lighting::DisplayTransform display; // --exposure, --tonemap; not in scene files (yet)
    Camera camera;
    LightSet lights;
    std::map<std::string, lighting::Material> materials; // the named materials of the file
    std::vector<Object> objects;
    std::optional<std::filesystem::path> sourceFile; // empty for a built-in scene

    // --model / --shading: override every material.
    void overrideModel(lighting::ModelId model);
    void overrideShading(lighting::Shading shading);
    // --preset: every material takes its model's preset (lighting::withPreset), keeping its rd.
    // Ia becomes the preset's ambient when every object's model has the same one (a scene
    // switched to Strauss), and `ambientOtherwise` (normally the file's Ia) when not.
    void applyPresets(const glm::vec3& ambientOtherwise);
};

} // namespace shadelab::scene
