#include "viewer/ViewerPanel.h"

#include <algorithm>
#include <cmath>
#include <string_view>

#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>

#include "lighting/Registry.h"
#include "viewer/KeyBindings.h"
#include "viewer/ShadowPanel.h"

namespace shadelab::viewer {

namespace {

constexpr ImGuiColorEditFlags hdrColor = ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR;

bool reads(const lighting::ModelInfo& info, std::string_view parameter) {
    for (std::string_view p : info.parameters) {
        if (p == parameter) {
            return true;
        }
    }
    return false;
}

void errorBox(const std::string& error, PanelRequests& requests) {
    if (error.empty()) {
        return;
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", error.c_str());
    ImGui::PopStyleColor();
    ImGui::TextDisabled("the last good state is still shown");
    if (ImGui::SmallButton("dismiss")) {
        requests.dismissError = true;
    }
    ImGui::Separator();
}

void scenesSection(const PanelView& view, PanelRequests& requests) {
    if (!ImGui::CollapsingHeader("Scenes", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    for (const std::string& name : view.sceneNames) {
        const bool current = name == view.scene.name ||
                             (view.scene.sourceFile && view.scene.sourceFile->string() == name);
        if (ImGui::Selectable(name.c_str(), current) && !current) {
            requests.loadScene = name;
        }
    }
    if (ImGui::Button("Reload (R)")) {
        requests.reload = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("Screenshot (F12)")) {
        requests.screenshot = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("Save scene (Ctrl+S)")) {
        requests.saveScene = true;
    }
    ImGui::TextDisabled("shaders: %s", view.diskShaders ? "from disk" : "built in");
}

// Only the parameters the chosen model reads, so a slider always changes the picture.
void materialParameters(lighting::Material& m, const lighting::ModelInfo& info) {
    if (reads(info, "ra")) {
        ImGui::ColorEdit3("ra ambient", glm::value_ptr(m.ra), hdrColor);
    }
    if (reads(info, "rd")) {
        ImGui::ColorEdit3("rd diffuse", glm::value_ptr(m.rd), hdrColor);
    }
    if (reads(info, "rs")) {
        ImGui::ColorEdit3("rs specular", glm::value_ptr(m.rs), hdrColor);
    }
    if (reads(info, "h")) {
        ImGui::SliderFloat("h shininess", &m.h, 0.0f, 512.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
    }
    if (reads(info, "roughness")) {
        ImGui::SliderFloat("roughness m", &m.roughness, 0.01f, 1.0f, "%.3f");
    }
    if (reads(info, "f0")) {
        ImGui::ColorEdit3("f0 Fresnel", glm::value_ptr(m.f0), hdrColor);
    }
    if (reads(info, "distribution")) {
        int d = static_cast<int>(m.distribution);
        const char* names[] = {"beckmann", "ggx"};
        if (ImGui::Combo("distribution", &d, names, 2)) {
            m.distribution = static_cast<lighting::Distribution>(d);
        }
    }
    if (reads(info, "smoothness")) {
        ImGui::SliderFloat("smoothness", &m.smoothness, 0.0f, 1.0f);
    }
    if (reads(info, "metalness")) {
        ImGui::SliderFloat("metalness", &m.metalness, 0.0f, 1.0f);
    }
    if (reads(info, "transparency")) {
        ImGui::SliderFloat("transparency", &m.transparency, 0.0f, 1.0f);
    }
    if (reads(info, "alphaX")) {
        ImGui::SliderFloat("alphaX", &m.alphaX, 0.01f, 1.0f, "%.3f");
    }
    if (reads(info, "alphaY")) {
        ImGui::SliderFloat("alphaY", &m.alphaY, 0.01f, 1.0f, "%.3f");
    }
    if (reads(info, "nu")) {
        ImGui::SliderFloat("nu", &m.nu, 0.0f, 1000.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
    }
    if (reads(info, "nv")) {
        ImGui::SliderFloat("nv", &m.nv, 0.0f, 1000.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
    }
}

// One object's material: model, shading and the parameters its model reads.
void objectMaterial(const PanelView& view, std::size_t i, PanelRequests& requests) {
    const auto models = lighting::models();
    scene::Object& object = view.scene.objects[i];
    lighting::Material& m = object.material;
    std::optional<lighting::ModelId> newModel;
    std::optional<lighting::Shading> newShading;
    if (ImGui::BeginCombo("model", std::string(models[m.model].name).c_str())) {
        for (std::size_t k = 0; k < models.size(); ++k) {
            const std::string name = std::to_string(k + 1) + " " + std::string(models[k].name);
            if (ImGui::Selectable(name.c_str(), m.model == k)) {
                newModel = static_cast<lighting::ModelId>(k);
            }
        }
        ImGui::EndCombo();
    }
    int shading = static_cast<int>(m.shading);
    for (lighting::Shading s : lighting::allShadings) {
        if (s != lighting::Shading::Flat) {
            ImGui::SameLine();
        }
        if (ImGui::RadioButton(std::string(lighting::shadingName(s)).c_str(), &shading,
                               static_cast<int>(s))) {
            newShading = s;
        }
    }
    materialParameters(m, models[m.model]);
    if (ImGui::SmallButton("apply to every object")) {
        for (std::size_t k = 0; k < view.scene.objects.size(); ++k) {
            requests.materials.emplace_back(k, m);
        }
    }
    // A new model goes through the session as the model keys do, so it takes its preset.
    if (newModel) {
        requests.models.emplace_back(i, *newModel);
    }
    if (newShading) {
        lighting::Material wanted = m;
        wanted.shading = *newShading;
        requests.materials.emplace_back(i, wanted);
    }
}

std::string objectLabel(const scene::Object& object, std::size_t i) {
    return (object.name.empty() ? "object " + std::to_string(i) : object.name) + " (" +
           (object.mesh ? object.meshLabel : std::string("group")) + ")";
}

// What a left click selected: its name and, for a drawn object, its material.
void selectionSection(const PanelView& view, PanelRequests& requests) {
    if (view.selected < 0 || static_cast<std::size_t>(view.selected) >= view.scene.objects.size()) {
        ImGui::TextUnformatted("Click an object to select it; right-click plants a tree.");
        return;
    }
    const auto i = static_cast<std::size_t>(view.selected);
    if (!ImGui::CollapsingHeader("Selected", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    ImGui::Text("%s, object %zu", objectLabel(view.scene.objects[i], i).c_str(), i);
    ImGui::TextUnformatted("Del deletes it, B shows its Bezier curve");
    if (view.scene.objects[i].mesh) {
        ImGui::PushID("selected");
        objectMaterial(view, i, requests);
        ImGui::PopID();
    }
}

void materialsSection(const PanelView& view, PanelRequests& requests) {
    if (!ImGui::CollapsingHeader("Materials", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    for (std::size_t i = 0; i < view.scene.objects.size(); ++i) {
        scene::Object& object = view.scene.objects[i];
        if (!object.mesh) {
            continue; // a group has no material
        }
        ImGui::PushID(static_cast<int>(i));
        const std::string label = objectLabel(object, i);
        // The first object starts open, so the panel shows at once what can be tuned.
        if (ImGui::TreeNodeEx("object", i == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0, "%s",
                              label.c_str())) {
            objectMaterial(view, i, requests);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
}

std::string_view lightTypeName(scene::LightType type) {
    switch (type) {
    case scene::LightType::Point:
        return "point";
    case scene::LightType::Directional:
        return "directional";
    case scene::LightType::Spot:
        return "spot";
    case scene::LightType::Flashlight:
        return "flashlight";
    }
    return "light";
}

// One light: where it is and where it points, as its type has them, its colour and fall-off.
// Places and directions go through LightEditor, so an attached light stays on its object.
void lightControls(const PanelView& view, std::size_t i) {
    scene::LightSet& lights = view.scene.lights;
    scene::Light light = lights.lights()[i];
    const bool placed =
        light.type == scene::LightType::Point || light.type == scene::LightType::Spot;
    const bool turns =
        light.type == scene::LightType::Directional || light.type == scene::LightType::Spot;
    if (light.type == scene::LightType::Flashlight) {
        ImGui::TextDisabled("carried by the camera (L switches it)");
    }
    if (placed && ImGui::DragFloat3("position", glm::value_ptr(light.position), 0.05f)) {
        LightEditor::moveLight(view.scene, view.timeSeconds, i, light.position);
    }
    if (turns && ImGui::DragFloat3("direction", glm::value_ptr(light.direction), 0.01f)) {
        LightEditor::turnLight(view.scene, view.timeSeconds, i, light.direction);
    }
    light = lights.lights()[i]; // as the moves above left it
    bool changed = false;
    if (light.type != scene::LightType::Directional) {
        changed |= ImGui::DragFloat3("attenuation", glm::value_ptr(light.attenuation), 0.005f, 0.0f,
                                     10.0f, "%.3f");
    }
    changed |= ImGui::ColorEdit3("colour Li", glm::value_ptr(light.color), hdrColor);
    // kc = kl = kq = 0 would divide by zero in the shader; keep the sum positive.
    if (light.attenuation.x + light.attenuation.y + light.attenuation.z <= 0.0f) {
        light.attenuation.x = 1e-3f;
    }
    if (changed) {
        lights.set(i, light);
    }
}

void lightsSection(const PanelView& view) {
    if (!ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    scene::LightSet& lights = view.scene.lights;
    glm::vec3 ambient = lights.ambient();
    if (ImGui::ColorEdit3("ambient Ia", glm::value_ptr(ambient), hdrColor)) {
        lights.setAmbient(ambient);
    }
    bool markers = view.lights.showsMarkers();
    if (ImGui::Checkbox("markers (M): drag one to move its light", &markers)) {
        view.lights.toggleMarkers();
    }
    for (std::size_t i = 0; i < lights.lights().size(); ++i) {
        const scene::Light& light = lights.lights()[i];
        ImGui::PushID(static_cast<int>(i) + 1000);
        // The dot selects the light: its marker is drawn larger, in orange.
        if (ImGui::RadioButton("##select", view.lights.selected() == static_cast<int>(i))) {
            view.lights.select(static_cast<int>(i));
        }
        ImGui::SameLine();
        std::string label =
            "light " + std::to_string(i) + " (" + std::string(lightTypeName(light.type)) + ")";
        if (light.attachedTo >= 0 &&
            static_cast<std::size_t>(light.attachedTo) < view.scene.objects.size()) {
            label +=
                " on " + objectLabel(view.scene.objects[static_cast<std::size_t>(light.attachedTo)],
                                     static_cast<std::size_t>(light.attachedTo));
        }
        if (ImGui::TreeNodeEx("light", ImGuiTreeNodeFlags_DefaultOpen, "%s", label.c_str())) {
            lightControls(view, i);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
}

// Exposure and tone mapping (docs/lighting.md): scene data the renderer reads every frame, so
// an edit shows on the next one; 0 EV and "none" are LIGHTING.md's output exactly.
void displaySection(const PanelView& view) {
    if (!ImGui::CollapsingHeader("Display")) {
        return;
    }
    lighting::DisplayTransform& display = view.scene.display;
    float ev = static_cast<float>(display.exposureEv);
    if (ImGui::SliderFloat("exposure", &ev, -4.0f, 4.0f, "%.2f EV")) {
        display.exposureEv = ev;
    }
    int toneMap = static_cast<int>(display.toneMap);
    const char* names[] = {"none", "reinhard", "aces"};
    if (ImGui::Combo("tone map", &toneMap, names, 3)) {
        display.toneMap = static_cast<lighting::ToneMap>(toneMap);
    }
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
        requests.resetCamera = true;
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
    ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_Once);
    ImGui::SetNextWindowSize(ImVec2(340.0f, static_cast<float>(view.framebuffer.height) - 16.0f),
                             ImGuiCond_Once);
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
        lightsSection(view);
        shadowsSection(view.scene, view.renderer);
        displaySection(view);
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
