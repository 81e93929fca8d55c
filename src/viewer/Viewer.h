// SPDX-License-Identifier: MIT
#pragma once
// The viewer's loop: window events and replayed events in (InputRouter), turned into
// ViewerCommands that apply() carries out in one place (ViewerCommands.cpp), one frame through
// the same Renderer as `shadelab render`, the panel on top, read back (FrameCapture), swap.
//
// Tests drive it a frame at a time (frame(), handle()), and read the picture back with
// captureFrame(); `shadelab view` calls run().

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "io/Image.h"
#include "platform/Window.h"
#include "render/RenderTarget.h"
#include "scene/Scene.h"
#include "viewer/CameraController.h"
#include "viewer/EditHistory.h"
#include "viewer/FrameCapture.h"
#include "viewer/FrameLog.h"
#include "viewer/FramePacing.h"
#include "viewer/FrameStats.h"
#include "viewer/ImGuiLayer.h"
#include "viewer/InputEvent.h"
#include "viewer/InputReplay.h"
#include "viewer/InputRouter.h"
#include "viewer/LightEditor.h"
#include "viewer/ObjectGizmo.h"
#include "viewer/RestingDetail.h"
#include "viewer/SceneInteraction.h"
#include "viewer/SceneSession.h"
#include "viewer/ViewerCommand.h"

namespace shadelab::viewer {

// The checkout's shaders/ folder, which F5 reloads from: defined in SourceShaderDirectory.cpp
// alone, so that the absolute path reaches one object file and no other's compiler cache key.
std::filesystem::path sourceShaderDirectory();

struct ViewerOptions {
    scene::ImageSize windowSize; // screen coordinates; the picture follows the framebuffer
    SceneOverrides overrides;    // --model, --shading
    int frames = 0;              // --frames N: draw N frames, then stop; 0 = interactive
    std::optional<std::filesystem::path> screenshot; // --screenshot: the last frame's PNG
    std::optional<std::filesystem::path> input;      // --input: a replay file
    std::filesystem::path shaderDirectory = sourceShaderDirectory(); // what F5 reloads
    bool panel = false;                 // --panel: draw the panel in --frames mode and screenshots
    double startTimeSeconds = 0.0;      // --time: the scene time of frame 0
    double fixedDtSeconds = 1.0 / 60.0; // --frames mode's time step, for reproducible replays
    // --samples: MSAA of the window at rest (viewer/RestingDetail.h). `view` asks for 4; 1
    // here keeps the window's pixels those of `render`, which the window tests compare against.
    int samples = 1;
    // --budget: the milliseconds a moving frame may take (viewer/RestingDetail.h); 0 none.
    // Unset: 33 in a window, none in a --frames run.
    std::optional<double> frameBudgetMilliseconds;
    // --frame-log: every frame's time and kind, written when the viewer closes (FrameLog.h).
    std::optional<std::filesystem::path> frameLog;
    // --save: where Ctrl+S writes the scene; default <scene name>-view.json.
    std::optional<std::filesystem::path> saveScene;
};

class Viewer {
public:
    // Opens the window (throws platform::ContextError without a display) and prepares the
    // scene's programs. A bad --input file throws ReplayError before the window opens.
    Viewer(ViewerOptions options, scene::Scene scene);
    ~Viewer();
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;

    // Runs until --frames are drawn or the window closes; writes --screenshot. Returns the
    // process exit code.
    int run();

    // One frame: events (window, then replay), camera, render, panel, swap.
    void frame();
    // The next frame, read back before the swap (without the panel unless --panel).
    io::Image captureFrame();
    // Feeds one event as if it had come from the window.
    void handle(const InputEvent& event);
    // Carries out one command, whatever produced it; false when it did not take (a press on
    // no light's marker, a light dragged after a scene change let go of it). An edit is
    // recorded in the undo history when it changed the scene (ViewerEdits.cpp).
    bool apply(const ViewerCommand& command);

    bool wantsToQuit() const;
    int frameIndex() const { return frameIndex_; }
    double timeSeconds() const { return time_; }
    scene::Scene& scene() { return session_->scene(); }
    render::Renderer& renderer() { return session_->renderer(); }
    SceneSession& session() { return *session_; }
    CameraController& camera() { return controller_; }
    SceneInteraction& interaction() { return interaction_; }
    LightEditor& lightEditor() { return lights_; }
    ObjectGizmo& gizmo() { return gizmo_; }
    const EditHistory& history() const { return history_; }
    const RestingDetail& restingDetail() const { return restingDetail_; }
    platform::Window& window() { return *window_; }
    const std::string& error() const { return error_; }

private:
    // The command groups of apply(): the scene and the window in ViewerCommands.cpp, the
    // panel's edits, the gizmo and the history in ViewerEdits.cpp.
    bool carryOut(const ViewerCommand& command);
    bool applyToScene(const ViewerCommand& command);
    bool applyToWindow(const ViewerCommand& command);
    bool applyEdit(const ViewerCommand& command);
    bool applyGizmo(const ViewerCommand& command);
    bool stepHistory(bool back);
    // At the end of a frame: an edit group ends unless a drag or a panel widget still holds it.
    void settleHistory();
    bool gizmoShown() const;
    bool objectSelected() const;
    // F5's reload, which asks first (a second F5) when there are edits not yet saved.
    void reload();
    void report(const Failure& failure);
    void afterSceneChange(int generationBefore);
    void drawOverlay();
    void saveScene();
    // Whether the scene moves by itself, and the wait of an interactive window between frames.
    bool animated() const;
    void waitForChange();
    void writeFrameLog(); // --frame-log's file, when the run ends
    std::filesystem::path savePath() const;

    ViewerOptions options_;
    std::unique_ptr<platform::Window> window_;
    std::unique_ptr<SceneSession> session_;
    std::unique_ptr<InputRouter> router_;
    std::unique_ptr<ImGuiLayer> imgui_;
    render::DefaultFramebufferTarget target_;
    CameraController controller_;
    scene::CameraDesc sceneCamera_; // the scene's own camera, for the panel's reset
    InputReplay replay_;
    FrameStats stats_;
    FrameLog frameLog_;  // kept only with --frame-log
    FramePacing pacing_; // interactive windows only: draw when something changed
    FrameCapture capture_;
    SceneInteraction interaction_;
    LightEditor lights_;
    ObjectGizmo gizmo_;
    EditHistory history_;
    bool panelEdits_ = false;     // the panel's requests being applied: they group by frame
    RestingDetail restingDetail_; // 1 sample and LOD while moving, full quality at rest

    int frameIndex_ = 0;
    double time_ = 0.0;
    double lastFrameClock_ = -1.0;
    bool showPanel_ = true;
    bool quit_ = false;
    bool saveSceneRequested_ = false; // done after the camera's update, for the frame's view
    bool unsavedEdits_ = false;       // an edit, undo or redo since the scene was loaded or saved
    bool reloadAsked_ = false;        // F5 asked whether to discard them; F5 again does
    // --frames runs with --input: the replay's pointer is what ImGui sees.
    bool routeReplayToPanel_ = false;
    std::string error_;
};

} // namespace shadelab::viewer
