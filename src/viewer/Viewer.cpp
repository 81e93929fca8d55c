// SPDX-License-Identifier: MIT
#include "viewer/Viewer.h"

#include <algorithm>
#include <cstdio>
#include <exception>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "io/PngFile.h"

namespace shadelab::viewer {

namespace {

InputReplay loadReplay(const std::optional<std::filesystem::path>& file) {
    return file ? InputReplay::load(*file) : InputReplay();
}

// A window keeps its moving frames within 33 ms unless told otherwise; a --frames run only
// when told, so that its pictures never depend on the machine's speed.
double frameBudget(const ViewerOptions& options) {
    return options.frameBudgetMilliseconds.value_or(options.frames > 0 ? 0.0 : 33.0);
}

} // namespace

Viewer::Viewer(ViewerOptions options, scene::Scene scene)
    : options_(std::move(options)), controller_(scene.camera.desc()),
      replay_(loadReplay(options_.input)), capture_({.batch = options_.frames > 0,
                                                     .panel = options_.panel,
                                                     .screenshot = options_.screenshot}),
      restingDetail_(options_.samples, frameBudget(options_)), time_(options_.startTimeSeconds) {
    const bool batch = options_.frames > 0;
    window_ = std::make_unique<platform::Window>(platform::Window::Options{
        .width = options_.windowSize.width,
        .height = options_.windowSize.height,
        .title = "shadelab view: " + scene.name,
        .vsync = !batch,
        .samples = 1, // multisampled offscreen at rest instead (viewer/RestingDetail.h)
    });
    session_ = std::make_unique<SceneSession>(std::move(scene), options_.overrides,
                                              options_.shaderDirectory);
    sceneCamera_ = session_->scene().camera.desc();
    // The router's callbacks go in before ImGui's, which then calls them after its own.
    router_ = std::make_unique<InputRouter>(*window_);
    router_->setGizmoShown([this] { return gizmoShown(); });
    router_->setObjectSelected([this] { return objectSelected(); });
    // A --frames run draws ImGui with --panel, or when its replay may open the panel (H) or
    // click it; without either, ImGui need not exist at all.
    if (!batch || options_.panel || options_.input) {
        imgui_ = std::make_unique<ImGuiLayer>(window_->handle());
    }
    // In a --frames run H shows and hides the panel as in a window; it starts as --panel says.
    showPanel_ = batch ? options_.panel : true;
    routeReplayToPanel_ = batch && options_.input.has_value();
}

Viewer::~Viewer() = default;

void Viewer::handle(const InputEvent& event) {
    router_->handle(event, [this](const ViewerCommand& c) { return apply(c); });
}

void Viewer::frame() {
    pacing_.frameBegins();
    const double now = glfwGetTime();
    if (lastFrameClock_ >= 0.0 && !pacing_.sleptForEvent()) {
        stats_.add(now - lastFrameClock_); // an interval spent asleep is no frame time
        restingDetail_.noteFrameSeconds(now - lastFrameClock_);
        if (options_.frameLog) { // the frame before this one, as RestingDetail drew it
            frameLog_.add({.frame = frameIndex_ - 1,
                           .milliseconds = 1000.0 * (now - lastFrameClock_),
                           .moving = restingDetail_.moving(),
                           .step = restingDetail_.stepLastFrame(),
                           .samples = restingDetail_.samplesLastFrame()});
        }
    }
    // A replay or a --frames run steps time by a fixed amount, so it gives the same camera
    // path and the same pictures on any machine; a person gets the wall clock.
    const bool fixedTime = options_.frames > 0 || options_.input.has_value();
    const double dt = fixedTime || lastFrameClock_ < 0.0
                          ? options_.fixedDtSeconds
                          : std::min(now - lastFrameClock_, 0.1); // a stall must not teleport
    lastFrameClock_ = now;

    window_->pollEvents();
    interaction_.setMeshes(session_->renderer().meshes());
    router_->replay(replay_.take(frameIndex_), routeReplayToPanel_);
    router_->route([this](const ViewerCommand& c) { return apply(c); });
    controller_.update(dt, session_->scene().camera);
    if (saveSceneRequested_) {
        saveSceneRequested_ = false;
        saveScene();
    }

    const bool lastBatchFrame = options_.frames > 0 && frameIndex_ == options_.frames - 1;
    // The framebuffer size, not the window size: they differ on a HiDPI screen, and the
    // picture must fill the pixels that exist.
    const platform::FramebufferSize size = window_->framebufferSize();
    if (size.width > 0 && size.height > 0) { // 0 x 0 while minimised
        target_.resize(size.width, size.height);
        try {
            scene::Scene& scene = session_->scene();
            // The viewer owns the scene, so it keeps the camera at the window's shape and the
            // carried lights where this frame put them, for the light editor, the markers
            // and Ctrl+S; the renderer itself only reads the scene.
            scene.camera.setAspectRatio(target_.aspectRatio());
            scene.placeAttachedLights(scene.worldMatrices(time_));
            restingDetail_.render(session_->renderer(), scene, target_, time_);
            const scene::Frame& frame = session_->renderer().lastFrame();
            interaction_.drawOverlay(scene, frame);
            gizmo_.draw(scene, interaction_.selected(), time_, frame.camera,
                        {size.width, size.height});
            lights_.drawMarkers(session_->scene(), {size.width, size.height});
            restingDetail_.present(target_);
        } catch (const std::exception& e) {
            report(std::string(e.what()));
        }
        capture_.beforePanel(target_, lastBatchFrame, showPanel_);
        if (imgui_) {
            imgui_->beginFrame(routeReplayToPanel_ ? &router_->replayedPointer() : nullptr);
            drawOverlay();
            imgui_->endFrame();
            restingDetail_.notePanel();
        }
        settleHistory();
        capture_.afterPanel(target_, lastBatchFrame, showPanel_);
        try {
            if (const auto saved = capture_.saveRequested(session_->scene().name)) {
                std::printf("shadelab view: %s\n", saved->c_str());
            }
        } catch (const std::exception& e) {
            report(std::string(e.what()));
        }
    }
    window_->swapBuffers();
    ++frameIndex_;
    time_ += dt;
}

io::Image Viewer::captureFrame() {
    capture_.setCapturing(true);
    frame();
    capture_.setCapturing(false);
    return capture_.image();
}

bool Viewer::wantsToQuit() const {
    return quit_ || window_->shouldClose();
}

bool Viewer::animated() const {
    for (const scene::Object& object : session_->scene().objects) {
        if (object.transform.isDynamic()) {
            return true;
        }
    }
    return false;
}

void Viewer::waitForChange() {
    // Busy: a held key moves the camera, and a motion that just stopped still owes the
    // resting frame (viewer/RestingDetail.h); a slider held in the panel edits every frame.
    // A replay in a window feeds events by frame number, so it keeps drawing until its last.
    const bool panelHeld = imgui_ && ImGuiLayer::anyItemActive();
    const bool replaying = frameIndex_ <= replay_.lastFrame();
    const NextFrame next{.animated = animated(),
                         .busy = controller_.moving() || restingDetail_.moving() || panelHeld ||
                                 replaying};
    pacing_.waitForNext(
        next, [this](double timeout) { window_->waitEvents(timeout); },
        [this] { return router_->eventsReceived(); }, [this] { return wantsToQuit(); });
}

void Viewer::writeFrameLog() {
    if (!options_.frameLog) {
        return;
    }
    frameLog_.write(*options_.frameLog);
    std::printf("shadelab view: %zu frame times -> %s\n", frameLog_.frames().size(),
                options_.frameLog->string().c_str());
}

int Viewer::run() {
    if (options_.frames <= 0) {
        while (!wantsToQuit()) {
            frame();
            waitForChange(); // nothing is drawn while nothing changes
        }
        writeFrameLog();
        return 0;
    }
    while (frameIndex_ < options_.frames && !wantsToQuit()) {
        frame();
    }
    writeFrameLog();
    if (options_.screenshot) {
        if (frameIndex_ < options_.frames) {
            std::fprintf(stderr, "shadelab view: quit after %d of %d frames; no screenshot\n",
                         frameIndex_, options_.frames);
            return 1;
        }
        const io::Image& image = capture_.image();
        io::writePng(*options_.screenshot, image);
        std::printf("shadelab view: %d frames of %s at %dx%d -> %s\n", frameIndex_,
                    session_->scene().name.c_str(), image.width(), image.height(),
                    options_.screenshot->string().c_str());
    }
    // A script must notice a reload or switch that failed, though the window kept going.
    return error_.empty() ? 0 : 1;
}

} // namespace shadelab::viewer
