#include "viewer/Viewer.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <type_traits>
#include <variant>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "io/PngFile.h"
#include "scene/OutputName.h"
#include "scene/SceneWriter.h"
#include "viewer/ImGuiLayer.h"
#include "viewer/KeyBindings.h"
#include "viewer/ShadowPanel.h"
#include "viewer/ViewerPanel.h"

namespace shadelab::viewer {

namespace {

Viewer& viewerOf(GLFWwindow* window) {
    return *static_cast<Viewer*>(glfwGetWindowUserPointer(window));
}

InputReplay loadReplay(const std::optional<std::filesystem::path>& file) {
    return file ? InputReplay::load(*file) : InputReplay();
}

} // namespace

Viewer::Viewer(ViewerOptions options, scene::Scene scene)
    : options_(std::move(options)), controller_(scene.camera.desc()),
      replay_(loadReplay(options_.input)), time_(options_.startTimeSeconds) {
    const bool batch = options_.frames > 0;
    window_ = std::make_unique<platform::Window>(platform::Window::Options{
        .width = options_.windowSize.width,
        .height = options_.windowSize.height,
        .title = "shadelab view: " + scene.name,
        .vsync = !batch,
        .samples = options_.samples,
    });
    session_ = std::make_unique<SceneSession>(std::move(scene), options_.overrides,
                                              options_.shaderDirectory);
    sceneCamera_ = session_->scene().camera.desc();

    GLFWwindow* handle = window_->handle();
    glfwSetWindowUserPointer(handle, this);
    // Installed before ImGui's, which then calls these after its own handling.
    glfwSetKeyCallback(handle, keyCallback);
    glfwSetMouseButtonCallback(handle, buttonCallback);
    glfwSetCursorPosCallback(handle, cursorCallback);
    glfwSetScrollCallback(handle, scrollCallback);
    // A --frames run draws ImGui with --panel, or when its replay may open the panel (H) or
    // click it; without either, ImGui need not exist at all.
    if (!batch || options_.panel || options_.input) {
        imgui_ = std::make_unique<ImGuiLayer>(handle);
    }
    // In a --frames run H shows and hides the panel as in a window; it starts as --panel says.
    showPanel_ = batch ? options_.panel : true;
    routeReplayToPanel_ = batch && options_.input.has_value();
}

Viewer::~Viewer() = default;

void Viewer::keyCallback(GLFWwindow* window, int key, int, int action, int) {
    if (action == GLFW_REPEAT) {
        return; // held keys are tracked as held; repeats would re-trigger Tab or R
    }
    const bool pressed = action == GLFW_PRESS;
    // A release always goes through, so a key pressed before the cursor entered the panel
    // cannot stay held for ever.
    if (pressed && ImGuiLayer::wantsKeyboard()) {
        return;
    }
    viewerOf(window).pending_.push_back({.kind = InputKind::Key, .key = key, .pressed = pressed});
}

void Viewer::buttonCallback(GLFWwindow* window, int button, int action, int) {
    const bool pressed = action == GLFW_PRESS;
    if (pressed && ImGuiLayer::wantsMouse()) {
        return;
    }
    viewerOf(window).pending_.push_back(
        {.kind = InputKind::MouseButton, .button = button, .pressed = pressed});
}

void Viewer::cursorCallback(GLFWwindow* window, double x, double y) {
    viewerOf(window).pending_.push_back({.kind = InputKind::CursorMove, .x = x, .y = y});
}

void Viewer::scrollCallback(GLFWwindow* window, double, double dy) {
    if (ImGuiLayer::wantsMouse()) {
        return;
    }
    viewerOf(window).pending_.push_back({.kind = InputKind::Scroll, .y = dy});
}

void Viewer::handle(const InputEvent& event) {
    switch (event.kind) {
    case InputKind::Key:
        handleKey(event.key, event.pressed);
        break;
    case InputKind::MouseButton:
        if (event.button == GLFW_MOUSE_BUTTON_MIDDLE) {
            panning_ = event.pressed;
        } else {
            handleButton(event.button, event.pressed);
        }
        break;
    case InputKind::CursorMove:
        if (lights_.dragging()) {
            cursorX_ = event.x;
            cursorY_ = event.y;
            if (const auto cursor = framebufferCursor()) {
                lights_.dragTo(session_->scene(), cursor->size, time_, cursor->x, cursor->y);
            }
            break;
        }
        if (dragging_) {
            controller_.drag(event.x - cursorX_, event.y - cursorY_);
        } else if (panning_) {
            controller_.pan(event.x - cursorX_, event.y - cursorY_);
        }
        cursorX_ = event.x;
        cursorY_ = event.y;
        break;
    case InputKind::Scroll:
        controller_.scroll(event.y);
        break;
    case InputKind::Resize:
        window_->setSize(static_cast<int>(event.x), static_cast<int>(event.y));
        break;
    }
}

void Viewer::trackReplayedPointer(const InputEvent& event) {
    if (event.kind == InputKind::CursorMove) {
        replayedPointer_.x = event.x;
        replayedPointer_.y = event.y;
    } else if (event.kind == InputKind::MouseButton && event.button >= 0 && event.button < 3) {
        replayedPointer_.down[event.button] = event.pressed;
    } else if (event.kind == InputKind::Scroll) {
        replayedPointer_.wheel += event.y;
    }
}

bool Viewer::panelTakes(const InputEvent& event) const {
    // The same rule as the window's callbacks: presses and scrolls over the panel, and keys
    // while a text field has focus, are the panel's; releases always reach the camera.
    switch (event.kind) {
    case InputKind::MouseButton:
        return event.pressed && ImGuiLayer::wantsMouse();
    case InputKind::Scroll:
        return ImGuiLayer::wantsMouse();
    case InputKind::Key:
        return event.pressed && ImGuiLayer::wantsKeyboard();
    default:
        return false;
    }
}

void Viewer::handleButton(int button, bool pressed) {
    if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT) {
        return;
    }
    // A left press on a light's marker takes hold of the light; its release lets go, and
    // neither turns the camera nor clicks.
    if (!pressed && lights_.dragging()) {
        lights_.release();
        pressedButton_ = -1;
        return;
    }
    if (pressed && button == GLFW_MOUSE_BUTTON_LEFT) {
        const auto cursor = framebufferCursor();
        if (cursor && lights_.grab(session_->scene(), cursor->size, cursor->x, cursor->y)) {
            std::printf("shadelab view: holding light %d\n", lights_.selected());
            return;
        }
    }
    dragging_ = pressed;
    if (pressed) {
        pressedButton_ = button;
        pressX_ = cursorX_;
        pressY_ = cursorY_;
        return;
    }
    // A release near its press is a click; farther away it ends a look-around drag.
    const double dx = cursorX_ - pressX_, dy = cursorY_ - pressY_;
    const bool isClick =
        button == pressedButton_ &&
        dx * dx + dy * dy <= SceneInteraction::clickSlopPixels * SceneInteraction::clickSlopPixels;
    pressedButton_ = -1;
    if (isClick) {
        click(button);
    }
}

std::optional<Viewer::FramebufferCursor> Viewer::framebufferCursor() const {
    // The cursor is in screen coordinates; the picture is in framebuffer pixels (they differ
    // on a HiDPI screen).
    const platform::FramebufferSize framebuffer = window_->framebufferSize();
    int width = 0, height = 0;
    glfwGetWindowSize(window_->handle(), &width, &height);
    if (width <= 0 || height <= 0 || framebuffer.width <= 0 || framebuffer.height <= 0) {
        return std::nullopt;
    }
    return FramebufferCursor{cursorX_ * framebuffer.width / width,
                             cursorY_ * framebuffer.height / height,
                             {framebuffer.width, framebuffer.height}};
}

void Viewer::click(int button) {
    const std::optional<FramebufferCursor> cursor = framebufferCursor();
    if (!cursor) {
        return;
    }
    const int x = static_cast<int>(cursor->x);
    const int y = static_cast<int>(cursor->y);
    const scene::ImageSize size = cursor->size;
    try {
        const std::string message =
            button == GLFW_MOUSE_BUTTON_LEFT
                ? interaction_.leftClick(session_->scene(), size, time_, x, y)
                : interaction_.rightClick(session_->scene(), size, time_, x, y);
        std::printf("shadelab view: %s\n", message.c_str());
    } catch (const std::exception& e) {
        report(std::string(e.what()));
    }
}

void Viewer::handleKey(int key, bool pressed) {
    if (isControlKey(key)) {
        controlHeld_ = pressed;
        return;
    }
    // A key let go is released whatever Ctrl is doing, so nothing stays held for ever.
    const std::optional<KeyCommand> command = commandForKey(key, controlHeld_ && pressed);
    if (!command) {
        return;
    }
    if (const auto* hold = std::get_if<HoldMove>(&*command)) {
        controller_.setHeld(hold->move, pressed);
        return;
    }
    if (!pressed) {
        return; // every other command acts once, on the press
    }
    std::visit(
        [this](const auto& c) {
            using C = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<C, ChooseModel>) {
                report(session_->setModelEverywhere(c.model));
            } else if constexpr (std::is_same_v<C, ChooseShading>) {
                report(session_->setShadingEverywhere(c.shading));
            } else if constexpr (std::is_same_v<C, NextScene>) {
                const int before = session_->sceneGeneration();
                report(session_->loadNextBuiltin());
                afterSceneChange(before);
            } else if constexpr (std::is_same_v<C, Reload>) {
                reload();
            } else if constexpr (std::is_same_v<C, Screenshot>) {
                screenshotRequested_ = true;
            } else if constexpr (std::is_same_v<C, Quit>) {
                quit_ = true;
            } else if constexpr (std::is_same_v<C, TogglePanel>) {
                showPanel_ = !showPanel_;
            } else if constexpr (std::is_same_v<C, ToggleFlashlight>) {
                session_->toggleFlashlight();
            } else if constexpr (std::is_same_v<C, ToggleSkyAnchor>) {
                render::SkyAnchor anchor = session_->renderer().skyAnchor();
                anchor.anchored = !anchor.anchored;
                session_->renderer().setSkyAnchor(anchor);
            } else if constexpr (std::is_same_v<C, ToggleCameraMode>) {
                controller_.setMode(controller_.mode() == CameraMode::Orbit ? CameraMode::Fly
                                                                            : CameraMode::Orbit);
            } else if constexpr (std::is_same_v<C, SaveScene>) {
                saveSceneRequested_ = true;
            } else if constexpr (std::is_same_v<C, DeleteSelected>) {
                std::printf("shadelab view: %s\n",
                            interaction_.deleteSelected(session_->scene()).c_str());
            } else if constexpr (std::is_same_v<C, ToggleCurves>) {
                interaction_.toggleCurves();
            } else if constexpr (std::is_same_v<C, ToggleLightMarkers>) {
                lights_.toggleMarkers();
            } else if constexpr (std::is_same_v<C, ToggleShadows>) {
                toggleShadows(session_->renderer());
            }
        },
        *command);
}

void Viewer::reload() {
    const Failure failure = session_->reload();
    report(failure);
    if (!failure) {
        interaction_.forget(); // the reloaded scene's objects are new ones
        lights_.forget();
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
        sceneCamera_ = session_->scene().camera.desc();
        controller_.reset(sceneCamera_);
        glfwSetWindowTitle(window_->handle(), ("shadelab view: " + session_->scene().name).c_str());
    }
}

void Viewer::drawOverlay() {
    const bool panel = showPanel_;
    const PanelRequests requests = panel ? drawPanel({.scene = session_->scene(),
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
    if (requests.dismissError) {
        error_.clear();
    }
    for (const auto& [index, material] : requests.materials) {
        report(session_->setMaterial(index, material));
    }
    for (const auto& [index, model] : requests.models) {
        report(session_->setModel(index, model));
    }
    if (requests.loadScene) {
        const int before = session_->sceneGeneration();
        report(session_->load(*requests.loadScene));
        afterSceneChange(before);
    }
    if (requests.reload) {
        reload();
    }
    if (requests.resetCamera) {
        controller_.reset(sceneCamera_);
        scene().camera.setDesc(sceneCamera_);
    }
    if (requests.screenshot) {
        screenshotRequested_ = true;
    }
    if (requests.saveScene) {
        saveSceneRequested_ = true;
    }
}

void Viewer::frame() {
    const double now = glfwGetTime();
    if (lastFrameClock_ >= 0.0) {
        stats_.add(now - lastFrameClock_);
    }
    // A replay or a --frames run steps time by a fixed amount, so it gives the same camera
    // path and the same pictures on any machine; a person gets the wall clock.
    const bool fixedTime = options_.frames > 0 || options_.input.has_value();
    const double dt = fixedTime || lastFrameClock_ < 0.0
                          ? options_.fixedDtSeconds
                          : std::min(now - lastFrameClock_, 0.1); // a stall must not teleport
    lastFrameClock_ = now;

    window_->pollEvents();
    replayedPointer_.wheel = 0.0;
    for (const InputEvent& event : replay_.take(frameIndex_)) {
        if (routeReplayToPanel_) {
            trackReplayedPointer(event);
            if (panelTakes(event)) {
                continue; // the panel has it, as a person's click on the panel would be
            }
        }
        pending_.push_back(event);
    }
    while (!pending_.empty()) {
        const InputEvent event = pending_.front();
        pending_.pop_front();
        handle(event);
    }
    controller_.update(dt, session_->scene().camera);
    if (saveSceneRequested_) {
        saveSceneRequested_ = false;
        saveScene();
    }

    const bool lastBatchFrame = options_.frames > 0 && frameIndex_ == options_.frames - 1;
    const bool wantImage =
        capture_ || screenshotRequested_ || (lastBatchFrame && options_.screenshot.has_value());
    // The framebuffer size, not the window size: they differ on a HiDPI screen, and the
    // picture must fill the pixels that exist.
    const platform::FramebufferSize size = window_->framebufferSize();
    if (size.width > 0 && size.height > 0) { // 0 x 0 while minimised
        target_.resize(size.width, size.height);
        try {
            session_->renderer().render(session_->scene(), target_, time_);
            interaction_.drawOverlay(session_->scene(), session_->scene().camera.state(), time_);
            lights_.drawMarkers(session_->scene(), {size.width, size.height});
        } catch (const std::exception& e) {
            report(std::string(e.what()));
        }
        // A --frames run's screenshot has the panel when it is shown (--panel, or H in the
        // replay); a window's F12 only with --panel, so it matches `render` by default.
        const bool panelInImage = options_.frames > 0 ? showPanel_ : options_.panel;
        if (wantImage && !panelInImage) {
            captured_ = target_.readBack(); // before the panel, so it matches `render`
        }
        if (imgui_) {
            imgui_->beginFrame(routeReplayToPanel_ ? &replayedPointer_ : nullptr);
            drawOverlay();
            imgui_->endFrame();
        }
        if (wantImage && panelInImage) {
            captured_ = target_.readBack();
        }
        if (screenshotRequested_) {
            screenshotRequested_ = false;
            // F12 in a window writes --screenshot if given; in a --frames run that file is the
            // last frame's, so F12 gets a numbered file of its own.
            saveScreenshot(captured_, options_.frames == 0 && options_.screenshot
                                          ? *options_.screenshot
                                          : nextScreenshotPath());
        }
    }
    window_->swapBuffers();
    ++frameIndex_;
    time_ += dt;
}

io::Image Viewer::captureFrame() {
    capture_ = true;
    frame();
    capture_ = false;
    return captured_;
}

bool Viewer::wantsToQuit() const {
    return quit_ || window_->shouldClose();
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
                                                         session_->builtinSceneFolder()));
        std::printf("shadelab view: saved the scene to %s; shadelab render %s reproduces it\n",
                    path.string().c_str(), path.string().c_str());
    } catch (const std::exception& e) {
        report(std::string(e.what()));
    }
}

std::filesystem::path Viewer::nextScreenshotPath() {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "-%03d.png", ++screenshotsSaved_);
    // The scene's name is untrusted text: only its safe characters make the file name.
    return scene::outputStem(session_->scene().name) + "-view" + suffix;
}

void Viewer::saveScreenshot(const io::Image& image, const std::filesystem::path& path) {
    try {
        io::writePng(path, image);
        std::printf("shadelab view: saved %s (%dx%d)\n", path.string().c_str(), image.width(),
                    image.height());
    } catch (const std::exception& e) {
        report(std::string(e.what()));
    }
}

int Viewer::run() {
    if (options_.frames <= 0) {
        while (!wantsToQuit()) {
            frame();
        }
        return 0;
    }
    while (frameIndex_ < options_.frames && !wantsToQuit()) {
        frame();
    }
    if (options_.screenshot) {
        if (frameIndex_ < options_.frames) {
            std::fprintf(stderr, "shadelab view: quit after %d of %d frames; no screenshot\n",
                         frameIndex_, options_.frames);
            return 1;
        }
        io::writePng(*options_.screenshot, captured_);
        std::printf("shadelab view: %d frames of %s at %dx%d -> %s\n", frameIndex_,
                    session_->scene().name.c_str(), captured_.width(), captured_.height(),
                    options_.screenshot->string().c_str());
    }
    // A script must notice a reload or switch that failed, though the window kept going.
    return error_.empty() ? 0 : 1;
}

} // namespace shadelab::viewer
