// SPDX-License-Identifier: MIT
// Viewer::apply: every ViewerCommand, from a key, the panel, the mouse or a replay, carried out
// in this one place (viewer/ViewerCommand.h lists them).

#include <cstdio>
#include <exception>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "io/PngFile.h"
#include "lighting/Terms.h"
#include "scene/SceneWriter.h"
#include "viewer/Overloaded.h"
#include "viewer/ShadowPanel.h"
#include "viewer/Viewer.h"
#include "viewer/ViewerPanel.h"

namespace shadelab::viewer {

// What changes the scene, its materials or what is selected in it. False for a command of the
// other group, and for one that did not take.
bool Viewer::applyToScene(const ViewerCommand& command) {
    scene::Scene& scene = session_->scene();
    // A command whose session call may fail: the failure is shown, and the command took.
    const auto done = [this](const Failure& failure) {
        report(failure);
        return true;
    };
    const auto print = [](const std::string& line) {
        std::printf("shadelab view: %s\n", line.c_str());
        return true;
    };
    return std::visit(
        Overloaded{
            [&](const ChooseModel& c) { return done(session_->setModelEverywhere(c.model)); },
            [&](const ChooseShading& c) { return done(session_->setShadingEverywhere(c.shading)); },
            [&](const SetMaterial& c) { return done(session_->setMaterial(c.object, c.material)); },
            [&](const SetSharedMaterial& c) {
                return done(session_->setSharedMaterial(c.material, c.value));
            },
            [&](const SetObjectModel& c) { return done(session_->setModel(c.object, c.model)); },
            [&](const CycleTerm&) {
                const auto next = (static_cast<std::size_t>(session_->term()) + 1) %
                                  std::size(lighting::allTerms);
                session_->setTerm(lighting::allTerms[next]);
                return print("term view: " + std::string(lighting::termName(session_->term())));
            },
            [&](const ChooseTerm& c) {
                session_->setTerm(c.term);
                return true;
            },
            [&](const NextScene&) {
                const int before = session_->sceneGeneration();
                report(session_->loadNextBuiltin());
                afterSceneChange(before);
                return true;
            },
            [&](const LoadScene& c) {
                const int before = session_->sceneGeneration();
                report(session_->load(c.name));
                afterSceneChange(before);
                return true;
            },
            [&](const Reload&) {
                reload();
                return true;
            },
            [&](const Click& c) {
                const int x = static_cast<int>(c.at.x), y = static_cast<int>(c.at.y);
                try {
                    return print(c.left ? interaction_.leftClick(scene, c.at.size, time_, x, y)
                                        : interaction_.rightClick(scene, c.at.size, time_, x, y));
                } catch (const std::exception& e) {
                    report(std::string(e.what()));
                    return false;
                }
            },
            [&](const GrabLight& c) {
                if (!lights_.grab(scene, c.at.size, c.at.x, c.at.y)) {
                    return false;
                }
                return print("holding light " + std::to_string(lights_.selected()));
            },
            [&](const DragLight& c) {
                if (!lights_.dragging()) {
                    return false;
                }
                lights_.dragTo(scene, c.at.size, time_, c.at.x, c.at.y);
                return true;
            },
            [&](const ReleaseLight&) {
                lights_.release();
                return true;
            },
            [&](const DeleteSelected&) { return print(interaction_.deleteSelected(scene)); },
            [&](const ToggleCurves&) {
                interaction_.toggleCurves();
                return true;
            },
            [&](const ToggleLightMarkers&) {
                lights_.toggleMarkers();
                return true;
            },
            [&](const ToggleFlashlight&) {
                session_->toggleFlashlight();
                return true;
            },
            [&](const ToggleSkyAnchor&) {
                render::SkyAnchor anchor = session_->renderer().skyAnchor();
                anchor.anchored = !anchor.anchored;
                session_->renderer().setSkyAnchor(anchor);
                return true;
            },
            [&](const ToggleShadows&) {
                toggleShadows(session_->renderer());
                return true;
            },
            [&](const ToggleSurfaceMaps&) {
                render::RendererOptions options = session_->renderer().options();
                options.surfaceMaps = !options.surfaceMaps;
                session_->renderer().setOptions(options);
                return true;
            },
            [](const auto&) { return false; },
        },
        command);
}

// What changes the camera, the window or the files written; false for a scene command.
bool Viewer::applyToWindow(const ViewerCommand& command) {
    return std::visit(Overloaded{
                          [&](const HoldMove& c) {
                              controller_.setHeld(c.move, c.held);
                              return true;
                          },
                          [&](const Look& c) {
                              controller_.drag(c.dx, c.dy);
                              return true;
                          },
                          [&](const Pan& c) {
                              controller_.pan(c.dx, c.dy);
                              return true;
                          },
                          [&](const Zoom& c) {
                              controller_.scroll(c.notches);
                              return true;
                          },
                          [&](const ToggleCameraMode&) {
                              controller_.setMode(controller_.mode() == CameraMode::Orbit
                                                      ? CameraMode::Fly
                                                      : CameraMode::Orbit);
                              return true;
                          },
                          [&](const ResetCamera&) {
                              controller_.reset(sceneCamera_);
                              session_->scene().camera.setDesc(sceneCamera_);
                              return true;
                          },
                          [&](const SaveScene&) {
                              saveSceneRequested_ = true;
                              return true;
                          },
                          [&](const Screenshot&) {
                              capture_.requestScreenshot();
                              return true;
                          },
                          [&](const TogglePanel&) {
                              showPanel_ = !showPanel_;
                              return true;
                          },
                          [&](const DismissError&) {
                              error_.clear();
                              return true;
                          },
                          [&](const ResizeWindow& c) {
                              window_->setSize(c.width, c.height);
                              return true;
                          },
                          [&](const Quit&) {
                              quit_ = true;
                              return true;
                          },
                          [](const auto&) { return false; },
                      },
                      command);
}

void Viewer::reload() {
    // Reloading drops every edit and the undo history with them, so it asks first; the panel's
    // line and the console say how to go on.
    if (unsavedEdits_ && !reloadAsked_) {
        reloadAsked_ = true;
        error_ = "the scene has edits that are not saved: F5 again discards them and reloads; "
                 "Ctrl+S saves them first";
        std::printf("shadelab view: %s\n", error_.c_str());
        return;
    }
    reloadAsked_ = false;
    const Failure failure = session_->reload();
    report(failure);
    if (!failure) {
        unsavedEdits_ = false;
        interaction_.forget(); // the reloaded scene's objects are new ones
        lights_.forget();
        gizmo_.forget();
        history_.clear(); // its snapshots are of the scene before
        error_.clear();
        std::printf("shadelab view: reloaded %s and the shaders in %s\n",
                    session_->scene().name.c_str(), session_->shaderDirectory().string().c_str());
    }
}

void Viewer::report(const Failure& failure) {
    if (failure) {
        error_ = *failure;
        std::fprintf(stderr, "shadelab view: %s (the last good state is kept)\n", error_.c_str());
    }
}

void Viewer::afterSceneChange(int generationBefore) {
    if (session_->sceneGeneration() != generationBefore) {
        interaction_.forget();
        lights_.forget();
        gizmo_.forget();
        history_.clear();
        unsavedEdits_ = false;
        reloadAsked_ = false;
        sceneCamera_ = session_->scene().camera.desc();
        controller_.reset(sceneCamera_);
        glfwSetWindowTitle(window_->handle(), ("shadelab view: " + session_->scene().name).c_str());
    }
}

void Viewer::drawOverlay() {
    const PanelRequests requests = showPanel_
                                       ? drawPanel({.scene = session_->scene(),
                                                    .camera = controller_,
                                                    .stats = stats_,
                                                    .sceneNames = session_->sceneNames(),
                                                    .context = window_->info(),
                                                    .framebuffer = window_->framebufferSize(),
                                                    .diskShaders = session_->usesDiskShaders(),
                                                    .error = error_,
                                                    .selected = interaction_.selected(),
                                                    .lights = lights_,
                                                    .timeSeconds = time_,
                                                    .renderer = &session_->renderer()})
                                       : drawErrorOnly(error_);
    panelEdits_ = true; // one frame's panel edits are one undo step
    for (const ViewerCommand& command : requests) {
        apply(command);
    }
    panelEdits_ = false;
}

std::filesystem::path Viewer::savePath() const {
    return options_.saveScene ? *options_.saveScene
                              : std::filesystem::path(session_->scene().name + "-view.json");
}

void Viewer::saveScene() {
    // After the camera's update, so the file has the view of the frame about to be drawn;
    // at the framebuffer's size, so `render` of it makes exactly this frame.
    const platform::FramebufferSize size = window_->framebufferSize();
    const std::filesystem::path path = savePath();
    try {
        io::writeFileAtomically(path, scene::sceneToJson(session_->scene(),
                                                         scene::ImageSize{size.width, size.height},
                                                         session_->builtinSceneFolder(), path));
        std::printf("shadelab view: saved the scene to %s; shadelab render %s reproduces it\n",
                    path.string().c_str(), path.string().c_str());
        unsavedEdits_ = false;
    } catch (const std::exception& e) {
        report(std::string(e.what()));
    }
}

} // namespace shadelab::viewer
