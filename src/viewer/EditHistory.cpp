// SPDX-License-Identifier: MIT
#include "viewer/EditHistory.h"

#include <utility>

namespace shadelab::viewer {
namespace {

bool sameObject(const scene::Object& a, const scene::Object& b) {
    // The transform steps are the file's and never edited; the gizmo edits the placement.
    return a.name == b.name && a.parent == b.parent && a.mesh == b.mesh &&
           a.material == b.material && a.placement == b.placement &&
           a.castsShadows == b.castsShadows;
}

// Undo and redo are one move: the newest state of `from` comes back, and the present goes
// onto `to`, labelled with the edit that stepping back the other way would do again.
template <typename From, typename To>
std::optional<SceneSnapshot> takeNewest(From& from, To& to, SceneSnapshot present) {
    if (from.empty()) {
        return std::nullopt;
    }
    SceneSnapshot newest = std::move(from.back());
    from.pop_back();
    present.label = newest.label;
    to.push_back(std::move(present));
    return newest;
}

} // namespace

SceneSnapshot snapshotOf(const scene::Scene& scene, int selectedObject, int selectedLight) {
    return {.objects = scene.objects,
            .materials = scene.materials,
            .lights = scene.lights.state(),
            .shadowMaps = scene.shadowMaps,
            .environmentLight = scene.environmentLight,
            .selectedObject = selectedObject,
            .selectedLight = selectedLight,
            .label = {},
            .beside = {}};
}

void restoreSnapshot(scene::Scene& scene, const SceneSnapshot& snapshot) {
    scene.objects = snapshot.objects;
    scene.materials = snapshot.materials;
    scene.lights.setAll(snapshot.lights);
    scene.shadowMaps = snapshot.shadowMaps;
    scene.environmentLight = snapshot.environmentLight;
}

bool changedSince(const SceneSnapshot& before, const scene::Scene& scene) {
    if (before.objects.size() != scene.objects.size() ||
        !before.materials.sameContents(scene.materials) ||
        !(before.lights.lights == scene.lights.lights()) ||
        before.lights.ambient != scene.lights.ambient() ||
        !(before.shadowMaps == scene.shadowMaps) ||
        before.environmentLight != scene.environmentLight) {
        return true;
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (!sameObject(before.objects[i], scene.objects[i])) {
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
    return takeNewest(undo_, redo_, std::move(present));
}

std::optional<SceneSnapshot> EditHistory::redo(SceneSnapshot present) {
    open_ = false;
    return takeNewest(redo_, undo_, std::move(present));
}

void EditHistory::clear() {
    undo_.clear();
    redo_.clear();
    open_ = false;
}

void EditHistory::changeMaterials(const std::function<void(lighting::Material&)>& change) {
    const auto inSnapshot = [&change](SceneSnapshot& snapshot) {
        snapshot.materials.changeEach(change);
    };
    for (SceneSnapshot& snapshot : undo_) {
        inSnapshot(snapshot);
    }
    for (SceneSnapshot& snapshot : redo_) {
        inSnapshot(snapshot);
    }
}

} // namespace shadelab::viewer
