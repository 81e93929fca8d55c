// SPDX-License-Identifier: MIT
#include "viewer/ViewerPanel.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>

#include "lighting/Evaluate.h"
#include "lighting/Parameters.h"
#include "lighting/Registry.h"
#include "viewer/KeyBindings.h"
#include "viewer/PanelLayout.h"
#include "viewer/PanelSections.h"
#include "viewer/ShadowPanel.h"

namespace shadelab::viewer {

namespace {

void errorBox(const std::string& error, PanelRequests& requests) {
    if (error.empty()) {
        return;
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", error.c_str());
    ImGui::PopStyleColor();
    ImGui::TextDisabled("the last good state is still shown");
    if (ImGui::SmallButton("dismiss")) {
        requests.emplace_back(DismissError{});
    }
    ImGui::Separator();
}

// Buttons left to right, wrapping before one that would not fit, so no label is clipped
// however narrow the panel is (PanelLayout.h).
void buttonRows(const std::vector<std::pair<const char*, ViewerCommand>>& buttons,
                PanelRequests& requests) {
    const ImGuiStyle& style = ImGui::GetStyle();
    std::vector<float> widths;
    for (const auto& [label, command] : buttons) {
        widths.push_back(ImGui::CalcTextSize(label).x + 2.0f * style.FramePadding.x);
    }
    const std::vector<bool> wraps =
        wrapBefore(widths, ImGui::GetContentRegionAvail().x, style.ItemSpacing.x);
    for (std::size_t i = 0; i < buttons.size(); ++i) {
        if (!wraps[i]) {
            ImGui::SameLine();
        }
        if (ImGui::Button(buttons[i].first)) {
            requests.push_back(buttons[i].second);
        }
    }
}

void scenesSection(const PanelView& view, PanelRequests& requests) {
    if (!ImGui::CollapsingHeader("Scenes", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    for (const std::string& name : view.sceneNames) {
        const bool current = name == view.scene.name ||
                             (view.scene.sourceFile && view.scene.sourceFile->string() == name);
        if (ImGui::Selectable(name.c_str(), current) && !current) {
            requests.emplace_back(LoadScene{name});
        }
    }
    buttonRows({{"Reload (F5)", Reload{}},
                {"Screenshot (F12)", Screenshot{}},
                {"Save scene (Ctrl+S)", SaveScene{}},
                {"Undo (Ctrl+Z)", Undo{}},
                {"Redo (Ctrl+Shift+Z)", Redo{}}},
               requests);
    ImGui::TextDisabled("shaders: %s", view.diskShaders ? "from disk" : "built in");
}

// Exposure and tone mapping (docs/lighting.md): scene data the renderer reads every frame, so
// an edit shows on the next one; 0 EV and "none" are LIGHTING.md's output exactly.
void displaySection(const PanelView& view, PanelRequests& requests) {
    if (!ImGui::CollapsingHeader("Display")) {
        return;
    }
    if (view.renderer != nullptr) {
        bool maps = view.renderer->options().surfaceMaps;
        if (ImGui::Checkbox("surface maps (N)", &maps)) {
            requests.push_back(ToggleSurfaceMaps{});
        }
    }
    lighting::DisplayTransform& display = view.scene.display;
    float ev = static_cast<float>(display.exposureEv);
    if (ImGui::SliderFloat("exposure", &ev, -4.0f, 4.0f, "%.2f EV")) {
        display.exposureEv = ev;
    }
    // The menu lists lighting::allToneMaps in their order, so an index is an entry of it.
    int toneMap = static_cast<int>(std::find(std::begin(lighting::allToneMaps),
                                             std::end(lighting::allToneMaps), display.toneMap) -
                                   std::begin(lighting::allToneMaps));
    std::string items;
    for (const std::string& name : lighting::toneMapNames()) {
        items += name + '\0';
    }
    if (ImGui::Combo("tone map", &toneMap, items.c_str())) {
        display.toneMap = lighting::allToneMaps[toneMap];
    }
    // docs/lighting.md, "Term views": a command, so the session keeps it for later scenes.
    int term = static_cast<int>(view.scene.term);
    std::string terms;
    for (const std::string& name : lighting::termNames()) {
        terms += name + '\0';
    }
    if (ImGui::Combo("term (U)", &term, terms.c_str())) {
        requests.push_back(ChooseTerm{lighting::allTerms[term]});
    }
    // The panel's own text: larger on a large or HiDPI window (it starts at the screen's
    // content scale), smaller to see more of the scene.
    ImGui::SliderFloat("text size", &ImGui::GetIO().FontGlobalScale, 0.75f, 2.5f, "%.2f x");
}

void cameraSection(const PanelView& view, PanelRequests& requests) {
    if (!ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    CameraController& camera = view.camera;
    int mode = camera.mode() == CameraMode::Orbit ? 1 : 0;
    const bool fly = ImGui::RadioButton("fly", &mode, 0);
    ImGui::SameLine();
    if (ImGui::RadioButton("orbit (O)", &mode, 1) || fly) {
        camera.setMode(mode == 1 ? CameraMode::Orbit : CameraMode::Fly);
    }
    // Eye, target and up as a scene file's camera has them, so a view can be copied out.
    glm::vec3 eye = camera.eye();
    glm::vec3 target = camera.target();
    const bool eyeMoved = ImGui::DragFloat3("eye", glm::value_ptr(eye), 0.05f);
    if (ImGui::DragFloat3("target", glm::value_ptr(target), 0.05f) || eyeMoved) {
        camera.lookAt(eye, target);
    }
    const glm::vec3& up = camera.up();
    ImGui::Text("up      [%.3g, %.3g, %.3g]", static_cast<double>(up.x), static_cast<double>(up.y),
                static_cast<double>(up.z));
    float yaw = camera.yawDegrees();
    float pitch = camera.pitchDegrees();
    const bool turned = ImGui::SliderFloat("yaw", &yaw, -180.0f, 180.0f, "%.1f deg");
    if (ImGui::SliderFloat("pitch", &pitch, -89.0f, 89.0f, "%.1f deg") || turned) {
        camera.setAngles(yaw, pitch);
    }
    float fov = camera.fovYDegrees();
    if (ImGui::SliderFloat("fovY", &fov, camera.controls().minFovDegrees,
                           camera.controls().maxFovDegrees, "%.1f deg")) {
        camera.setFovY(fov);
    }
    ImGui::SliderFloat("speed", &camera.controls().speed, 0.1f, 20.0f, "%.2f units/s",
                       ImGuiSliderFlags_Logarithmic);
    if (ImGui::Button("reset to the scene's camera")) {
        requests.emplace_back(ResetCamera{});
    }
}

void framesSection(const PanelView& view) {
    if (!ImGui::CollapsingHeader("Frames", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    const double ms = view.stats.averageMilliseconds();
    ImGui::Text("%.2f ms  (%.0f FPS)  %dx%d", ms, view.stats.framesPerSecond(),
                view.framebuffer.width, view.framebuffer.height);
    ImGui::PlotLines("##frame times", view.stats.history(), view.stats.count(), view.stats.offset(),
                     "frame ms", 0.0f, static_cast<float>(std::max(ms * 2.0, 1.0)),
                     ImVec2(0.0f, 40.0f));
    ImGui::TextDisabled("GL %d.%d on %s", view.context.majorVersion, view.context.minorVersion,
                        view.context.renderer.c_str());
}

} // namespace

PanelRequests drawPanel(const PanelView& view) {
    PanelRequests requests;
    // Placed once: from then on it is folded by its title bar's arrow, resized by its edges
    // and its lower-right corner, and moved by its title bar.
    const PanelSize size = initialPanelSize(view.framebuffer.width, view.framebuffer.height,
                                            ImGui::GetIO().FontGlobalScale);
    ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_Once);
    ImGui::SetNextWindowSize(ImVec2(size.width, size.height), ImGuiCond_Once);
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (ImGui::Begin("shadelab")) {
        // Room on the right for the labels, which name the scene-file keys (rd, h, ...).
        ImGui::PushItemWidth(-ImGui::GetFontSize() * 8.5f);
        ImGui::TextWrapped("%s", std::string(keyHelp()).c_str());
        ImGui::Separator();
        errorBox(view.error, requests);
        scenesSection(view, requests);
        selectionSection(view, requests);
        materialsSection(view, requests);
        lightsSection(view, requests);
        shadowsSection(view.scene, view.renderer, requests);
        displaySection(view, requests);
        cameraSection(view, requests);
        framesSection(view);
        ImGui::PopItemWidth();
    }
    ImGui::End();
    return requests;
}

PanelRequests drawErrorOnly(const std::string& error) {
    PanelRequests requests;
    if (error.empty()) {
        return requests;
    }
    ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (ImGui::Begin("error", nullptr,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
        errorBox(error, requests);
    }
    ImGui::End();
    return requests;
}

} // namespace shadelab::viewer
