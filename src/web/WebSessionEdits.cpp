// SPDX-License-Identifier: MIT
// The page's edits of the scene and their undo (docs/web.md, "The viewer's controls"): the
// scene edits the viewer makes (scene/SceneEdits.h, LightSet::set) inside the viewer's own
// EditHistory, each between a snapshot and the check of what it changed, as Viewer::apply does.
// The page's choices (model, shading, preset, sliders) and the objects edited alone travel in
// each snapshot beside the scene (PageState), so an undo brings them back with it.

#include <any>
#include <utility>

#include "scene/SceneEdits.h"
#include "web/WebSession.h"

namespace shadelab::web {

viewer::SceneSnapshot WebSession::snapshot() const {
    viewer::SceneSnapshot shot = viewer::snapshotOf(*scene_, selected_, -1);
    shot.beside = PageState{choices_, own_, named_, loadedAmbient_};
    return shot;
}

void WebSession::recorded(const std::string& group, const std::function<void()>& change) {
    if (history_.continues(group)) {
        change();
        return;
    }
    viewer::SceneSnapshot before = snapshot();
    before.label = group;
    change();
    if (viewer::changedSince(before, *scene_)) {
        history_.record(std::move(before), group);
    }
}

void WebSession::select(int object) {
    selected_ =
        object >= 0 && static_cast<std::size_t>(object) < scene_->objects.size() ? object : -1;
    history_.close(); // an edit of another object is another entry
}

std::string WebSession::loadedMaterialName(std::size_t object) const {
    // The name of the entry the object holds (docs/architecture.md, "Materials"); an object
    // edited alone holds a copy of its own, which has none.
    return object < scene_->objects.size()
               ? scene_->materials.name(scene_->objects[object].material)
               : std::string();
}

bool WebSession::editSelected(const std::function<void(lighting::Material&)>& change,
                              const std::string& group) {
    if (selected_ < 0) {
        return false;
    }
    const auto index = static_cast<std::size_t>(selected_);
    recorded(group, [&] {
        lighting::Material material = scene_->materialOf(index);
        change(material);
        scene::setObjectMaterial(*scene_, index, material);
        own_[index] = material;
    });
    return true;
}

std::optional<scene::MaterialId> WebSession::selectedNamedMaterial() const {
    if (selected_ < 0 || ownMaterial(static_cast<std::size_t>(selected_))) {
        return std::nullopt;
    }
    const scene::MaterialId id = scene_->objects[static_cast<std::size_t>(selected_)].material;
    return scene_->materials.isNamed(id) ? std::optional(id) : std::nullopt;
}

bool WebSession::editNamed(const std::function<void(lighting::Material&)>& change,
                           const std::string& group) {
    const std::optional<scene::MaterialId> id = selectedNamedMaterial();
    if (!id) {
        return false;
    }
    recorded(group, [&] {
        lighting::Material material = scene_->materials[*id].params;
        change(material);
        scene::setSharedMaterial(*scene_, *id, material);
        named_[*id] = material;
    });
    return true;
}

void WebSession::setLight(std::size_t index, const scene::Light& light, const std::string& group) {
    recorded(group, [&] { scene_->lights.set(index, light); });
}

void WebSession::moveLight(std::size_t index, const glm::vec3& position, const std::string& group) {
    recorded(group, [&] { scene::moveLight(*scene_, clock_.time, index, position); });
}

void WebSession::turnLight(std::size_t index, const glm::vec3& direction,
                           const std::string& group) {
    recorded(group, [&] { scene::turnLight(*scene_, clock_.time, index, direction); });
}

void WebSession::setAmbient(const glm::vec3& ambient, const std::string& group) {
    recorded(group, [&] {
        loadedAmbient_ = ambient;
        rebuildMaterials(); // a preset's ambient still wins, as with --preset
    });
}

void WebSession::setShadowMaps(const scene::ShadowMaps& maps, const std::string& group) {
    recorded(group, [&] { scene_->shadowMaps = maps; });
}

void WebSession::setEnvironmentLight(const scene::EnvironmentLight& light,
                                     const std::string& group) {
    recorded(group, [&] { scene::setEnvironmentLight(*scene_, light); });
}

void WebSession::chooseRecorded(const Choices& choices, const std::string& group) {
    recorded(group, [&] { choose(choices); });
}

bool WebSession::step(bool back) {
    viewer::SceneSnapshot present = snapshot();
    const std::optional<viewer::SceneSnapshot> state =
        back ? history_.undo(std::move(present)) : history_.redo(std::move(present));
    if (!state) {
        return false;
    }
    viewer::restoreSnapshot(*scene_, *state);
    if (const auto* page = std::any_cast<PageState>(&state->beside)) {
        // The model editor's file stays the one in the editor: its text is not undone.
        Choices choices = page->choices;
        choices.modelFile = choices_.modelFile;
        choices.fileValues = choices_.fileValues;
        choices_ = std::move(choices);
        own_ = page->own;
        named_ = page->named;
        loadedAmbient_ = page->ambient;
        rebuildMaterials();
    }
    const int objects = static_cast<int>(scene_->objects.size());
    selected_ = state->selectedObject < objects ? state->selectedObject : -1;
    return true;
}

bool WebSession::undo() {
    return step(true);
}

bool WebSession::redo() {
    return step(false);
}

} // namespace shadelab::web
