// SPDX-License-Identifier: MIT
#pragma once
// What the page shows: one scene as loaded, the page's choices on top of it (model, shading,
// preset, slider values, light, exposure, tone map), the camera the user flies, and the
// Renderer that draws it into the canvas. Every choice is applied as `shadelab render`
// applies --model, --shading and --preset, so a picture of the page equals the native one.

#include <functional>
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
#include "viewer/EditHistory.h"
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
    // The selected object's model, else the one the sliders edit on every object (the
    // chosen model, or the first drawn object's).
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

    // -- the viewer's controls (docs/web.md, "The viewer's controls"): each edit goes through
    // the scene edit the viewer makes (scene/SceneEdits.h, LightSet) and into the viewer's
    // EditHistory; edits of one `group` in a row are one entry until closeEdit().
    int selected() const { return selected_; }
    void select(int object); // -1: none; an index past the objects selects none
    // The selected object's material, changed by `change`: that object's own from now on (it
    // keeps it through the page's model, shading and preset choices). False: none selected.
    bool editSelected(const std::function<void(lighting::Material&)>& change,
                      const std::string& group);
    bool ownMaterial(std::size_t object) const { return own_.count(object) != 0; }
    // The named material the selected object wears, changed by `change`: every object that
    // names it changes, as the viewer's "Materials" section edits it; an object edited alone
    // keeps its own. False: none selected, or it wears no named material (or one of its own).
    bool editNamed(const std::function<void(lighting::Material&)>& change,
                   const std::string& group);
    // Whether the material rows edit the selected object's named material for every object
    // that wears it (true) or the selected object alone (false, the default).
    void setNamedScope(bool named) { namedScope_ = named; }
    bool namedScope() const { return namedScope_; }
    // The named material the selected object wears and that editNamed would change.
    std::optional<scene::MaterialId> selectedNamedMaterial() const;
    // The named material object `object` wore as loaded, "" for none.
    std::string loadedMaterialName(std::size_t object) const;
    void setLight(std::size_t index, const scene::Light& light, const std::string& group);
    void moveLight(std::size_t index, const glm::vec3& position, const std::string& group);
    void turnLight(std::size_t index, const glm::vec3& direction, const std::string& group);
    void setAmbient(const glm::vec3& ambient, const std::string& group);
    glm::vec3 ambient() const { return loadedAmbient_; }
    void setShadowMaps(const scene::ShadowMaps& maps, const std::string& group);
    void setEnvironmentLight(const scene::EnvironmentLight& light, const std::string& group);
    // The page's own choices as an edit (the viewer's keys 1-8 and F G P are undone too).
    void chooseRecorded(const Choices& choices, const std::string& group);
    bool undo();
    bool redo();
    void closeEdit() { history_.close(); }
    const viewer::EditHistory& history() const { return history_; }

    scene::Scene& scene() { return *scene_; }
    const scene::Scene& scene() const { return *scene_; }
    render::Renderer& renderer() { return *renderer_; } // the grader draws its probes with it
    const std::string& sceneName() const { return sceneName_; }
    const render::FrameStats& stats() const { return renderer_->lastFrameStats(); }

private:
    void adopt(std::unique_ptr<scene::Scene> next, const std::string& name);
    std::optional<std::string> waitFor(const std::string& pathOrName, const std::string& first);
    void rebuildMaterials();
    lighting::ModelId sceneModel() const; // activeModel() with nothing selected
    // Carries out `change` between a snapshot and the check of what it changed, as the
    // viewer's apply() does, and records the snapshot when something changed.
    void recorded(const std::string& group, const std::function<void()>& change);
    viewer::SceneSnapshot snapshot() const;
    bool step(bool back);
    void applyFileValues(); // the editor's values onto every material that draws its file

    platform::WebContext context_;
    std::unique_ptr<render::Renderer> renderer_;
    render::DefaultFramebufferTarget target_;
    std::unique_ptr<scene::Scene> scene_;
    std::string sceneName_;
    scene::MaterialTable loadedMaterials_; // as the file gives them
    // The entry each object held as loaded: an object edited alone holds a copy that the
    // table as loaded does not have, so both are put back together (rebuildMaterials).
    std::vector<scene::MaterialId> loadedObjectMaterials_;
    glm::vec3 loadedAmbient_{1.0f};
    Choices choices_;
    viewer::CameraController controller_;
    std::unique_ptr<render::PickPass> pick_;
    Clock clock_;
    bool animated_ = false;
    MovingFrame moving_;
    int drawnWidth_ = 0, drawnHeight_ = 0;
    std::vector<std::string> needed_;
    int selected_ = -1;
    std::map<std::size_t, lighting::Material> own_;         // objects edited alone, by index
    std::map<scene::MaterialId, lighting::Material> named_; // named materials edited, by id
    bool namedScope_ = false;
    viewer::EditHistory history_;
};

// What the page keeps beside the scene in each undo entry (SceneSnapshot::beside).
struct PageState {
    Choices choices;
    std::map<std::size_t, lighting::Material> own;
    std::map<scene::MaterialId, lighting::Material> named;
    glm::vec3 ambient{1.0f};
};

} // namespace shadelab::web
