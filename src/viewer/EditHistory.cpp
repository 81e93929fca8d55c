#include "viewer/EditHistory.h"

#include <utility>

namespace shadelab::viewer {
namespace {

bool sameObject(const scene::Object& a, const scene::Object& b) {
    // The transform steps are the file's and never edited; the gizmo edits the placement.
    return a.name == b.name && a.parent == b.parent && a.mesh == b.mesh &&
           a.material == b.material && a.texture.texture == b.texture.texture &&
           a.placement == b.placement && a.castsShadows == b.castsShadows;
}

} // namespace

SceneSnapshot snapshotOf(const scene::Scene& scene, int selectedObject, int selectedLight) {
    return {.objects = scene.objects,
            .materials = scene.materials,
            .lights = scene.lights.state(),
            .shadowMaps = scene.shadowMaps,
            .selectedObject = selectedObject,
            .selectedLight = selectedLight,
            .label = {}};
}

void restoreSnapshot(scene::Scene& scene, const SceneSnapshot& snapshot) {
    scene.objects = snapshot.objects;
    scene.materials = snapshot.materials;
    scene.lights.setAll(snapshot.lights);
    scene.shadowMaps = snapshot.shadowMaps;
}

bool changedSince(const SceneSnapshot& before, const scene::Scene& scene) {
    if (before.objects.size() != scene.objects.size() ||
        before.materials.size() != scene.materials.size() ||
        !(before.lights.lights == scene.lights.lights()) ||
        before.lights.ambient != scene.lights.ambient() ||
        !(before.shadowMaps == scene.shadowMaps)) {
        return true;
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (!sameObject(before.objects[i], scene.objects[i])) {
            return true;
        }
    }
    for (const auto& [name, material] : scene.materials) {
        const auto it = before.materials.find(name);
        if (it == before.materials.end() || !(it->second.params == material.params)) {
            return true;
        }
    }
    return false;
}

void EditHistory::record(SceneSnapshot before, std::string group) {
    undo_.push_back(std::move(before));
    while (undo_.size() > limit_) {
        undo_.pop_front();
    }
    redo_.clear();
    group_ = std::move(group);
    open_ = !group_.empty();
}

std::optional<SceneSnapshot> EditHistory::undo(SceneSnapshot present) {
    open_ = false;
    if (undo_.empty()) {
        return std::nullopt;
    }
    SceneSnapshot back = std::move(undo_.back());
    undo_.pop_back();
    present.label = back.label; // redoing it does that again
    redo_.push_back(std::move(present));
    return back;
}

std::optional<SceneSnapshot> EditHistory::redo(SceneSnapshot present) {
    open_ = false;
    if (redo_.empty()) {
        return std::nullopt;
    }
    SceneSnapshot forward = std::move(redo_.back());
    redo_.pop_back();
    present.label = forward.label;
    undo_.push_back(std::move(present));
    return forward;
}

void EditHistory::clear() {
    undo_.clear();
    redo_.clear();
    open_ = false;
}

} // namespace shadelab::viewer
