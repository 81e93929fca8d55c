// SPDX-License-Identifier: MIT
#pragma once
// Scene: what to draw, as plain data plus the two subjects (camera, lights) that programs observe.

#include <filesystem>
#include <functional>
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
#include "scene/MaterialTable.h"
#include "scene/Placement.h"
#include "scene/Texture.h"
#include "scene/Transform.h"

namespace shadelab::scene {

enum class ColorSpace { Linear, Srgb };

// Objects are kept flat, in the scene file's depth-first order (a parent, then its children,
// then the next object), which is also the numbering picking reports. A child names its
// parent by index; a group has no mesh and draws nothing.
struct Object {
    std::string name;        // optional, for messages and the UI
    std::string description; // optional: one line on what the object shows (`shadelab scenes`)
    int parent = -1;         // index into Scene::objects, -1 for none
    std::string meshLabel;   // e.g. "sphere 48x31", for the UI
    std::shared_ptr<const geometry::MeshData> mesh; // shared between objects; empty for a group
    // Its entry in Scene::materials: shared with every object that names the same material
    // (MaterialTable.h); a group's is the default and is never drawn.
    MaterialId material = defaultMaterial;
    Transform transform;
    Placement placement;      // the viewer's gizmo edits, around the transform (Placement.h)
    bool castsShadows = true; // false: receives shadows but blocks no light (a sun sphere)
    // A part of its parent's model file (an OBJ's `o`/`g`/`usemtl` run): made by the loader,
    // not written in the scene file, so the writer skips it (docs/scene-format.md).
    bool filePart = false;
};

// How the rasteriser approximates the exact shadow rule ("shadowMaps" of the scene file).
enum class ShadowFilter { Hard, Pcf };
struct ShadowMaps {
    int size = 2048; // a map's side in texels, a power of two in [256, 8192]
    ShadowFilter filter = ShadowFilter::Pcf;
    float radius = 1.5f; // the PCF kernel's radius in texels, [0, 8]
    bool operator==(const ShadowMaps&) const = default;
};

// "environmentLight": the sky lights the scene (docs/lighting.md, "Environment light"). Absent
// from a file, the scene has none and renders exactly as before; the viewer's toggle switches
// `on` without forgetting the intensity.
inline constexpr float maxEnvironmentIntensity = 16.0f;
struct EnvironmentLight {
    float intensity = 1.0f; // multiplies the sky's radiance, in [0, 16]
    bool on = true;
    bool operator==(const EnvironmentLight&) const = default;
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
    std::string description; // one line for `shadelab scenes`; optional
    ImageSize size;
    glm::vec3 background{0.0f};
    ColorSpace colorSpace = ColorSpace::Linear;
    lighting::DisplayTransform display; // --exposure, --tonemap; not in scene files (yet)
    // --term: the part of C drawn (docs/lighting.md, "Term views"); not in scene files.
    lighting::Term term = lighting::Term::All;
    Camera camera;
    LightSet lights;
    std::optional<Sky> sky; // drawn where no object is, instead of the background
    std::optional<EnvironmentLight> environmentLight; // needs a sky, which is the environment
    MaterialTable materials; // every material, named and inline, by id (MaterialTable.h)
    std::vector<Object> objects;
    ShadowMaps shadowMaps;
    std::optional<std::filesystem::path> sourceFile; // empty for a built-in scene
    // A scene made rather than read (a model file opened alone, scene/ModelScene.h): its JSON
    // text, which the writer starts from as it does from a file's, the folder its paths are
    // relative to, and the model and option it was made from (what F5 makes it from again).
    struct MadeSource {
        std::string json;
        std::filesystem::path folder;
        std::filesystem::path model;
        bool fileLights = false;
    };
    std::optional<MadeSource> madeSource;
    // Located lines for values that are valid but suspicious (a colour written 0-255, a dome
    // image not 2:1); the commands print them as warnings (cli/SceneWarnings.h).
    std::vector<std::string> loadWarnings;
    // What the mesh files it read got wrong but could be read past (an OBJ face's undefined
    // `vn`), one line each, without the scene's name; printed as warnings too.
    std::vector<std::string> meshWarnings;
    // How many of the lights, the last ones, a glTF model brought ("useFileLights"): the
    // loader's, not the file's, so the writer leaves them out as it leaves out model parts.
    std::size_t modelLights = 0;

    // Keeps every flashlight at the camera (LightSet::carryFlashlights); the loader calls it.
    void carryFlashlights() { lights.carryFlashlights(camera); }

    // Every object's model matrix at time t, computed once, parents first:
    // M = M_parent * S1 * ... * Sn, with a gizmo's Placement around the steps (Placement.h).
    // Index i is objects[i]'s.
    std::vector<glm::mat4> worldMatrices(double timeSeconds) const;

    // Carries every attachedTo light with its object (LightSet::placeAttached), from this
    // frame's world matrices; a frame in which no carrier moved notifies no one.
    void placeAttachedLights(const std::vector<glm::mat4>& world) { lights.placeAttached(world); }

    // Whether the sky lights the scene: an environment light, switched on, and a sky.
    bool environmentLightOn() const {
        return environmentLight && environmentLight->on && sky.has_value();
    }

    // Whether any light that is switched on casts shadows (the renderer then draws maps).
    bool castsShadows() const;

    // What object `o` is drawn with: its entry of the material table.
    const SurfaceMaterial& surfaceOf(const Object& o) const { return materials[o.material]; }
    const SurfaceMaterial& surfaceOf(std::size_t index) const {
        return surfaceOf(objects.at(index));
    }
    const lighting::Material& materialOf(const Object& o) const { return surfaceOf(o).params; }
    const lighting::Material& materialOf(std::size_t index) const {
        return surfaceOf(index).params;
    }

    // The ids of the named materials and of every object's material, each once, in id order.
    std::vector<MaterialId> materialsHeld() const;

    // The index of the object called `name`, or -1 (names are unique in a scene).
    int objectIndex(const std::string& name) const;

    // Applies `change` to every material of the table, each once, so objects that share one
    // share the change; the changed ones get new versions.
    void changeEveryMaterial(const std::function<void(lighting::Material&)>& change);

    // --model / --shading: override every material (each entry of the table once).
    void overrideModel(lighting::ModelId model);
    // Every material drawn with a model file's model (--model PATH.brdf): each keeps its
    // shading and surface rows, and the file's parameters that share a built-in row's name
    // and kind (rd, rs, h...) keep the material's value where the file's range holds it.
    void overrideModelFile(const std::shared_ptr<const lighting::ModelFile>& file);
    void overrideShading(lighting::Shading shading);
    // --preset: every material takes its model's preset (lighting::withPreset), keeping its rd.
    // Ia becomes the preset's ambient when every object's model has the same one (a scene
    // switched to Strauss), and `ambientOtherwise` (normally the file's Ia) when not.
    void applyPresets(const glm::vec3& ambientOtherwise);
    // The preset ambient every object's model agrees on (Strauss's 0.2), if they all have one.
    std::optional<float> sharedPresetAmbient() const;
};

} // namespace shadelab::scene
