// SPDX-License-Identifier: MIT
#pragma once
// What the page shows: one scene as loaded, the page's choices on top of it (model, shading,
// preset, slider values, light, exposure, tone map), the camera the user flies, and the
// Renderer that draws it into the canvas. Every choice is applied as `shadelab render`
// applies --model, --shading and --preset, so a picture of the page equals the native one.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/Image.h"
#include "lighting/Evaluate.h"
#include "lighting/ModelFile.h"
#include "platform/WebContext.h"
#include "render/PickPass.h"
#include "render/RenderTarget.h"
#include "render/Renderer.h"
#include "scene/Scene.h"
#include "viewer/CameraController.h"
#include "web/MovingFrame.h"

namespace shadelab::web {

// Scene time (docs/web.md, Time): it runs while playing, in a scene whose transforms move,
// at `speed` times real time.
struct Clock {
    double time = 0.0; // seconds
    bool playing = true;
    double speed = 1.0;
};

struct Choices {
    std::optional<lighting::ModelId> model; // empty: each object's own
    std::optional<lighting::Shading> shading;
    bool preset = false;
    std::map<std::string, std::vector<float>> values; // slider edits of the active model
    // The model editor's file (docs/web.md, "The model editor"), over `model` on every object
    // as --model PATH.brdf is, and its controls' values by parameter name.
    std::shared_ptr<const lighting::ModelFile> modelFile;
    std::map<std::string, glm::vec3> fileValues;
    lighting::DisplayTransform display;
};

class WebSession {
public:
    // Makes the WebGL2 context; loads `initial` (a built-in's name), else four-spheres.
    WebSession(int width, int height, const std::string& initial = "four-spheres");
    // A built-in scene's name or a file in the page's memory file system. On an error the
    // last good scene stays, and the loader's one-line message is returned.
    std::optional<std::string> load(const std::string& pathOrName);
    // The built-in files the last failed load waited for (images the page fetches when a scene
    // first names them, scene/loader/AssetReader.h), emptied as it is taken.
    std::vector<std::string> takeNeeded() { return std::exchange(needed_, {}); }
    // An OBJ or glTF file alone: placed in a default scene (ModelScene.h), the camera framing it.
    std::optional<std::string> loadModel(const std::string& path);
    // Every object drawn with `file`, the values of its parameters that it shares with the
    // last file kept; its programs compiled and a small frame drawn first, so that on an error
    // (lighting::ModelFileError, with the file's line) nothing changes and it is rethrown.
    // Null goes back to the scene's own models.
    void useModelFile(std::shared_ptr<const lighting::ModelFile> file);
    // One parameter of the editor's file; false for a name it does not declare or a value
    // out of its range.
    bool setModelFileValue(const std::string& name, const glm::vec3& value);

    // Replaces the choices; the materials are rebuilt from the scene as loaded.
    void choose(const Choices& choices);
    const Choices& choices() const { return choices_; }
    lighting::ModelId activeModel() const;
    std::vector<float> valueOf(const std::string& key) const;

    // The first light's position (or direction, for a directional light).
    glm::vec3 lightVector() const;
    void setLightVector(const glm::vec3& value);
    void toggleFlashlight();
    void toggleSkyAnchor();
    // Coarser meshes far away, as in the viewer; off by default, so the page draws what
    // `shadelab render` draws.
    void setLevelOfDetail(bool on);
    bool levelOfDetail() const { return renderer_->options().levelOfDetail; }
    // The materials' maps (RendererOptions::surfaceMaps); on by default, off to compare.
    void setSurfaceMaps(bool on);
    bool surfaceMaps() const { return renderer_->options().surfaceMaps; }

    viewer::CameraController& camera() { return controller_; }
    void resize(int width, int height);
    // Advances the clock by dt, then draws. `scale` < 1 is a moving frame: that share of each
    // side, with level of detail, stretched over the canvas (MovingFrame.h); 1 is the full
    // picture, what `shadelab render` draws.
    void frame(double dtSeconds, double scale = 1.0);
    // The size the last frame was drawn at.
    int drawnWidth() const { return drawnWidth_; }
    int drawnHeight() const { return drawnHeight_; }
    Clock& clock() { return clock_; }
    // Whether some object's transform changes with time (a spin step, a Bezier path).
    bool animated() const { return animated_; }
    io::Image readBack() const { return target_.readBack(); }
    std::optional<render::PickHit> pick(int x, int y);

    scene::Scene& scene() { return *scene_; }
    const scene::Scene& scene() const { return *scene_; }
    render::Renderer& renderer() { return *renderer_; } // the grader draws its probes with it
    const std::string& sceneName() const { return sceneName_; }
    const render::FrameStats& stats() const { return renderer_->lastFrameStats(); }

private:
    void adopt(std::unique_ptr<scene::Scene> next, const std::string& name);
    std::optional<std::string> waitFor(const std::string& pathOrName, const std::string& first);
    void rebuildMaterials();
    void applyFileValues(); // the editor's values onto every material that draws its file

    platform::WebContext context_;
    std::unique_ptr<render::Renderer> renderer_;
    render::DefaultFramebufferTarget target_;
    std::unique_ptr<scene::Scene> scene_;
    std::string sceneName_;
    std::vector<lighting::Material> loadedObjects_;         // as the file gives them
    std::map<std::string, lighting::Material> loadedNamed_; // its named materials
    glm::vec3 loadedAmbient_{1.0f};
    Choices choices_;
    viewer::CameraController controller_;
    std::unique_ptr<render::PickPass> pick_;
    Clock clock_;
    bool animated_ = false;
    MovingFrame moving_;
    int drawnWidth_ = 0, drawnHeight_ = 0;
    std::vector<std::string> needed_;
};

} // namespace shadelab::web
