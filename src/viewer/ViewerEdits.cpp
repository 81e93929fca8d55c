// SPDX-License-Identifier: MIT
// Viewer::apply and the undo history (docs/viewer.md, Undo and redo): every command passes
// here; an edit is carried out between a snapshot of the scene and the check of what it
// changed, so whatever produced it (a key, the mouse, the panel, a replay) it can be undone.
// Also the panel's light and shadow edits and the object gizmo's commands.

#include <cstdio>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "scene/SceneEdits.h"
#include "viewer/ImGuiLayer.h"
#include "viewer/Overloaded.h"
#include "viewer/Viewer.h"

namespace shadelab::viewer {
namespace {

struct EditGroup {
    std::string group; // edits of one open group are one entry; empty: each its own
    std::string label; // what the console says undo undid
};

// Which commands edit the scene, and how they group; none for the others.
std::optional<EditGroup> editGroupOf(const ViewerCommand& command, bool fromPanel) {
    using Edit = std::optional<EditGroup>;
    Edit edit = std::visit(
        Overloaded{
            [](const ChooseModel&) -> Edit {
                return EditGroup{"", "model change"};
            },
            [](const SetObjectModel&) -> Edit {
                return EditGroup{"", "model change"};
            },
            [](const ChooseShading&) -> Edit {
                return EditGroup{"", "shading change"};
            },
            [](const SetMaterial&) -> Edit {
                return EditGroup{"", "material edit"};
            },
            [](const SetSharedMaterial&) -> Edit {
                return EditGroup{"", "named material edit"};
            },
            [](const Click& c) -> Edit {
                return c.left ? Edit{} : EditGroup{"", "plant"}; // a left click only selects
            },
            [](const DeleteSelected&) -> Edit {
                return EditGroup{"", "delete"};
            },
            [](const ToggleFlashlight&) -> Edit {
                return EditGroup{"", "flashlight switch"};
            },
            [](const SetLight&) -> Edit {
                return EditGroup{"", "light edit"};
            },
            [](const MoveLight&) -> Edit {
                return EditGroup{"", "light move"};
            },
            [](const TurnLight&) -> Edit {
                return EditGroup{"", "light turn"};
            },
            [](const SetAmbient&) -> Edit {
                return EditGroup{"", "ambient edit"};
            },
            [](const SetShadowMaps&) -> Edit {
                return EditGroup{"", "shadow map edit"};
            },
            [](const SetEnvironmentLight&) -> Edit {
                return EditGroup{"", "environment light edit"};
            },
            [](const ToggleEnvironmentLight&) -> Edit {
                return EditGroup{"", "environment light switch"};
            },
            [](const DragLight&) -> Edit {
                return EditGroup{"light drag", "light move"};
            },
            [](const DragGizmo&) -> Edit {
                return EditGroup{"gizmo drag", "gizmo edit"};
            },
            [](const auto&) -> Edit { return std::nullopt; },
        },
        command);
    if (edit && fromPanel) {
        edit->group = "panel"; // one frame's requests, or a widget held over frames
    }
    return edit;
}

std::string describePlacement(const scene::Object& object) {
    const scene::Placement& p = object.placement;
    const glm::vec3 axis = p.turns() ? glm::axis(p.rotation) : glm::vec3(0.0f, 1.0f, 0.0f);
    char text[256];
    std::snprintf(text, sizeof text,
                  "placed %s: moved (%.3f, %.3f, %.3f), turned %.2f degrees about (%.3f, %.3f, "
                  "%.3f), scaled (%.3f, %.3f, %.3f)",
                  object.name.empty() ? "the object" : object.name.c_str(), p.offset.x, p.offset.y,
                  p.offset.z, static_cast<double>(glm::degrees(glm::angle(p.rotation))), axis.x,
                  axis.y, axis.z, p.scale.x, p.scale.y, p.scale.z);
    return text;
}

} // namespace

bool Viewer::apply(const ViewerCommand& command) {
    restingDetail_.noteCommand(command); // a drag: the next frame is a moving one
    if (std::holds_alternative<Undo>(command) || std::holds_alternative<Redo>(command)) {
        reloadAsked_ = false;
        const bool stepped = stepHistory(std::holds_alternative<Undo>(command));
        unsavedEdits_ = unsavedEdits_ || stepped;
        return stepped;
    }
    const std::optional<EditGroup> edit = editGroupOf(command, panelEdits_);
    if (edit) {
        reloadAsked_ = false; // an edit after F5 asked: the next F5 asks again
    }
    if (!edit || history_.continues(edit->group)) {
        return carryOut(command);
    }
    SceneSnapshot before = snapshotOf(scene(), interaction_.selected(), lights_.selected());
    before.label = edit->label;
    const int generation = session_->sceneGeneration();
    const bool took = carryOut(command);
    if (session_->sceneGeneration() == generation && changedSince(before, scene())) {
        history_.record(std::move(before), edit->group);
        unsavedEdits_ = true;
    }
    return took;
}

bool Viewer::carryOut(const ViewerCommand& command) {
    return applyEdit(command) || applyGizmo(command) || applyToScene(command) ||
           applyToWindow(command);
}

bool Viewer::applyEdit(const ViewerCommand& command) {
    scene::Scene& scene = session_->scene();
    return std::visit(Overloaded{
                          [&](const SetLight& c) {
                              scene.lights.set(c.light, c.value);
                              return true;
                          },
                          [&](const MoveLight& c) {
                              scene::moveLight(scene, time_, c.light, c.position);
                              return true;
                          },
                          [&](const TurnLight& c) {
                              scene::turnLight(scene, time_, c.light, c.direction);
                              return true;
                          },
                          [&](const SetAmbient& c) {
                              scene.lights.setAmbient(c.ambient);
                              return true;
                          },
                          [&](const SetShadowMaps& c) {
                              scene.shadowMaps = c.maps;
                              return true;
                          },
                          [&](const SetEnvironmentLight& c) {
                              scene::setEnvironmentLight(scene, c.light);
                              return true;
                          },
                          [&](const ToggleEnvironmentLight&) {
                              if (!scene.sky) {
                                  std::printf("the scene has no sky to light it with\n");
                              } else if (!scene.environmentLight) {
                                  scene.environmentLight = scene::EnvironmentLight{};
                              } else {
                                  scene.environmentLight->on = !scene.environmentLight->on;
                              }
                              return true;
                          },
                          [](const auto&) { return false; },
                      },
                      command);
}

bool Viewer::gizmoShown() const {
    const int selected = interaction_.selected();
    return gizmo_.mode() != GizmoMode::Hidden && selected >= 0 &&
           static_cast<std::size_t>(selected) < session_->scene().objects.size();
}

bool Viewer::objectSelected() const {
    const int selected = interaction_.selected();
    return selected >= 0 && static_cast<std::size_t>(selected) < session_->scene().objects.size();
}

bool Viewer::applyGizmo(const ViewerCommand& command) {
    scene::Scene& scene = session_->scene();
    const auto print = [](const std::string& line) {
        std::printf("shadelab view: %s\n", line.c_str());
    };
    return std::visit(
        Overloaded{
            [&](const ChooseGizmo& c) {
                if (c.mode != GizmoMode::Hidden && interaction_.selected() < 0) {
                    print("select an object first (a left click on it), then T, R or S");
                    return false;
                }
                gizmo_.setMode(c.mode == gizmo_.mode() ? GizmoMode::Hidden : c.mode);
                return true;
            },
            [&](const GrabGizmo& c) {
                return gizmoShown() &&
                       gizmo_.grab(scene, static_cast<std::size_t>(interaction_.selected()), time_,
                                   scene.camera.state(), c.at.size, c.at.x, c.at.y);
            },
            [&](const DragGizmo& c) {
                if (!gizmo_.dragging() || gizmo_.draggedObject() >= scene.objects.size()) {
                    gizmo_.release();
                    return false; // the object went (undo, a scene change): let go
                }
                // A cursor whose ray decides nothing keeps the last placement.
                if (const auto placement =
                        gizmo_.dragTo(scene.camera.state(), c.at.size, c.at.x, c.at.y, c.snap)) {
                    scene.objects[gizmo_.draggedObject()].placement = *placement;
                }
                return true;
            },
            [&](const ReleaseGizmo&) {
                if (gizmo_.dragging() && gizmo_.draggedObject() < scene.objects.size()) {
                    print(describePlacement(scene.objects[gizmo_.draggedObject()]));
                }
                gizmo_.release();
                history_.close();
                return true;
            },
            [](const auto&) { return false; },
        },
        command);
}

bool Viewer::stepHistory(bool back) {
    SceneSnapshot present = snapshotOf(scene(), interaction_.selected(), lights_.selected());
    const std::optional<SceneSnapshot> state =
        back ? history_.undo(std::move(present)) : history_.redo(std::move(present));
    if (!state) {
        std::printf("shadelab view: nothing to %s\n", back ? "undo" : "redo");
        return false;
    }
    gizmo_.release(); // a drag in progress lets go: its object may be another now
    lights_.release();
    restoreSnapshot(scene(), *state);
    const int objects = static_cast<int>(scene().objects.size());
    const int lights = static_cast<int>(scene().lights.lights().size());
    interaction_.select(state->selectedObject < objects ? state->selectedObject : -1);
    lights_.select(state->selectedLight < lights ? state->selectedLight : -1);
    std::printf("shadelab view: %s the %s (%zu to undo, %zu to redo)\n", back ? "undid" : "redid",
                state->label.c_str(), history_.undoCount(), history_.redoCount());
    return true;
}

void Viewer::settleHistory() {
    if (!lights_.dragging() && !gizmo_.dragging() && !ImGuiLayer::anyItemActive()) {
        history_.close();
    }
}

} // namespace shadelab::viewer
