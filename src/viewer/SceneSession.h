// SPDX-License-Identifier: MIT
#pragma once
// The scene on screen and the Renderer that draws it, with every change that may fail:
// switching a model or a scene, and F5's reload of the scene file and shaders from disk.
//
// Each change is tried on the side first (the new scene loaded, its programs compiled into
// a fresh ProgramLibrary) and swapped in only when all of it worked. So an error leaves the
// last good state on screen, and the message goes to the panel.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lighting/Material.h"
#include "lighting/ModelFile.h"
#include "render/Renderer.h"
#include "scene/Scene.h"

namespace shadelab::viewer {

// --model / --shading / --preset: applied to every scene the session loads, as `render`
// applies them.
struct SceneOverrides {
    std::optional<lighting::ModelId> model;
    std::shared_ptr<const lighting::ModelFile> modelFile; // --model PATH.brdf, over `model`
    std::optional<lighting::Shading> shading;
    bool preset = false;
    lighting::Term term = lighting::Term::All; // --term and key U: kept for scenes loaded later
    void applyTo(scene::Scene& scene) const;
};

// `m` drawn with `next` (a model file read again) instead of `old`, each parameter's value
// kept where it is not the old default and `next` declares one of the same name and type
// whose range holds it (the others take the new defaults); false, and
// `m` untouched, when `m` does not draw with `old`.
bool carryOver(lighting::Material& m, const lighting::ModelFile* old,
               const std::shared_ptr<const lighting::ModelFile>& next);

// A failed change's one-line message; empty when it worked.
using Failure = std::optional<std::string>;

class SceneSession {
public:
    // Needs a current GL context. Draws with the GLSL built into the binary until the first
    // reload, so the first picture is exactly what `shadelab render` makes.
    SceneSession(scene::Scene initial, SceneOverrides overrides,
                 std::filesystem::path shaderDirectory);

    scene::Scene& scene() { return *scene_; }
    const scene::Scene& scene() const { return *scene_; }
    // L: every flashlight of the scene on or off; a scene without one gets one, switched on.
    void toggleFlashlight();

    render::Renderer& renderer() { return *renderer_; }
    bool usesDiskShaders() const { return usesDiskShaders_; }
    const std::filesystem::path& shaderDirectory() const { return shaderDirectory_; }
    // Counts loaded scenes (not reloads), so the viewer knows when to reset its camera.
    int sceneGeneration() const { return generation_; }

    // The model keys: every material switches to `model` with its preset (lighting::Preset),
    // so each model looks like itself; Ia follows the preset and returns to the file's after.
    [[nodiscard]] Failure setModelEverywhere(lighting::ModelId model);
    // The panel's model combo: one object's material switches to `model` exactly as the model
    // keys switch every material (its preset, rd kept), and Ia follows the same rule: the
    // preset's once every object's model agrees on one, the file's back when they no longer do.
    [[nodiscard]] Failure setModel(std::size_t objectIndex, lighting::ModelId model);
    [[nodiscard]] Failure setShadingEverywhere(lighting::Shading shading);
    // The term view (docs/lighting.md, "Term views"), for this scene and those loaded later.
    void setTerm(lighting::Term term);
    lighting::Term term() const { return overrides_.term; }
    // One object's material: made its own first (copy on write, scene/SceneEdits.h), so the
    // objects that shared it keep theirs.
    [[nodiscard]] Failure setMaterial(std::size_t objectIndex, const lighting::Material& material);
    // A material of the table in place, for every object that holds it (a named material).
    [[nodiscard]] Failure setSharedMaterial(scene::MaterialId id,
                                            const lighting::Material& material);

    // The model files that the objects' and named materials draw with, each once.
    std::vector<std::shared_ptr<const lighting::ModelFile>> modelFiles() const;
    // `next` (the file read again) in place of `old` on every material that draws with it,
    // and on --model's, their values carried over as carryOver says. Every program is
    // compiled first, so a GLSL error in `next` changes nothing and is the failure.
    [[nodiscard]] Failure replaceModelFile(const lighting::ModelFile* old,
                                           std::shared_ptr<const lighting::ModelFile> next);

    // A built-in scene's name or a scene file, as on the command line.
    [[nodiscard]] Failure load(const std::string& pathOrName);
    // Tab: the built-in scene after the current one, wrapping round.
    [[nodiscard]] Failure loadNextBuiltin();
    // R: the scene file and the shaders from disk. The camera stays where it was flown.
    [[nodiscard]] Failure reload();

    // The repository's scenes/ beside the shaders directory, where a built-in scene's models
    // lie on disk (so a saved built-in scene names files that exist); none where it is absent.
    std::optional<std::filesystem::path> builtinSceneFolder() const;

    // What the panel lists: every built-in scene, then the file given on the command line.
    const std::vector<std::string>& sceneNames() const { return sceneNames_; }

private:
    // Applies `change` to every material of the table, once every program it needs compiled.
    [[nodiscard]] Failure changeEverywhere(const std::function<void(lighting::Material&)>& change);
    // Whether `material` compiles for `object` (its texture), as the renderer would ask.
    [[nodiscard]] Failure compiles(const lighting::Material& material, const scene::Object& object);
    // Compiles every program the scene needs, so drawing it cannot fail later.
    static void prepare(render::Renderer& renderer, const scene::Scene& scene);
    [[nodiscard]] Failure adopt(scene::Scene next);
    std::filesystem::path reloadSource() const;

    SceneOverrides overrides_;
    std::filesystem::path shaderDirectory_;
    std::unique_ptr<scene::Scene> scene_;
    std::unique_ptr<render::Renderer> renderer_;
    bool usesDiskShaders_ = false;
    int generation_ = 0;
    glm::vec3 fileAmbient_{1.0f}; // the loaded scene's own Ia, which presets may replace
    // Whether Ia is now a preset's (Strauss's): only then does a model key put the file's back,
    // so an ambient set in the panel survives switching between models that leave Ia alone.
    bool presetAmbient_ = false;
    void notePresetAmbient();
    // After a model change: Ia is the preset's where every object agrees on one, else the
    // file's comes back if a preset had replaced it (and a panel edit is left alone).
    void settleAmbient();
    std::vector<std::string> sceneNames_;
};

} // namespace shadelab::viewer
