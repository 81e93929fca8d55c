// SPDX-License-Identifier: MIT
#pragma once
// Undo and redo (docs/viewer.md, Undo): a bounded history of what the scene was before each
// edit. Every edit is a ViewerCommand carried out by Viewer::apply, which takes a snapshot of
// the editable scene first and records it here when the command changed something; undo puts
// the snapshot back and keeps the present for redo. A snapshot holds every object (meshes are
// shared, so a copy is small), the material table (so which objects share a material comes
// back with their values), the lights and the shadow-map settings: a
// delete comes back with its children, a plant goes away, a moved light or object returns.
//
// Continuous edits (a light or gizmo drag, a slider held in the panel) are one entry: the
// edits of one open group after the first need no snapshot, and close() ends the group.
// No GL here, so it is tested without a window.

#include <any>
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/Scene.h"

namespace shadelab::viewer {

struct SceneSnapshot {
    std::vector<scene::Object> objects;
    scene::MaterialTable materials;
    scene::LightsState lights;
    scene::ShadowMaps shadowMaps;
    std::optional<scene::EnvironmentLight> environmentLight;
    int selectedObject = -1; // what was selected comes back with it
    int selectedLight = -1;
    std::string label; // what the edit after it did, for the console: "delete", "plant"
    // What a front end keeps beside the scene and restores with it: the page's own choices
    // (web/WebSession.h); the viewer keeps none. Not compared by changedSince.
    std::any beside;
};

SceneSnapshot snapshotOf(const scene::Scene& scene, int selectedObject, int selectedLight);
// Puts the snapshot's objects, materials, lights (through LightSet::setAll, so the Observer
// uploads them) and shadow maps back into `scene`.
void restoreSnapshot(scene::Scene& scene, const SceneSnapshot& snapshot);
// Whether `scene` differs from the snapshot in anything an edit changes (the selection is
// not an edit).
bool changedSince(const SceneSnapshot& before, const scene::Scene& scene);

class EditHistory {
public:
    static constexpr std::size_t defaultLimit = 100;
    explicit EditHistory(std::size_t limit = defaultLimit) : limit_(limit) {}

    // Whether an edit of `group` belongs to the entry already recorded (an open group of the
    // same name); an empty group never continues.
    bool continues(const std::string& group) const {
        return open_ && !group.empty() && group == group_;
    }
    // The scene before an edit; redo's entries are dropped, and beyond the limit the oldest.
    void record(SceneSnapshot before, std::string group);
    void close() { open_ = false; }

    // The state to go back (forward) to, given the present, which redo (undo) then keeps;
    // none when there is nothing to undo (redo).
    std::optional<SceneSnapshot> undo(SceneSnapshot present);
    std::optional<SceneSnapshot> redo(SceneSnapshot present);

    // Applies `change` to every material of every snapshot: a model file read again is put
    // in each, so that undo brings back a value, never the file's old text.
    void changeMaterials(const std::function<void(lighting::Material&)>& change);

    std::size_t undoCount() const { return undo_.size(); }
    std::size_t redoCount() const { return redo_.size(); }
    std::size_t limit() const { return limit_; }
    void clear();

private:
    std::size_t limit_;
    std::deque<SceneSnapshot> undo_; // oldest first
    std::vector<SceneSnapshot> redo_;
    std::string group_;
    bool open_ = false;
};

} // namespace shadelab::viewer
