// SPDX-License-Identifier: MIT
// The panel's lights section: the ambient light, the markers and every light's controls.

#include <string_view>

#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>

#include "scene/LightTypeNames.h"
#include "viewer/PanelSections.h"

namespace shadelab::viewer {
namespace {

// One light: where it is and where it points, as its type has them, its colour and fall-off.

// Every change is asked for as a command, so undo sees it; places and directions go through
// LightEditor, so an attached light stays on its object.

void lightControls(const PanelView& view, std::size_t i, PanelRequests& requests) {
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
        requests.emplace_back(MoveLight{i, light.position});
    }
    if (turns && ImGui::DragFloat3("direction", glm::value_ptr(light.direction), 0.01f) &&
        light.direction != glm::vec3(0.0f)) {
        requests.emplace_back(TurnLight{i, light.direction});
    }
    light = lights.lights()[i]; // its place as it is: only one widget changes in a frame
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
        requests.emplace_back(SetLight{i, light});
    }
}

} // namespace

void lightsSection(const PanelView& view, PanelRequests& requests) {
    if (!ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    scene::LightSet& lights = view.scene.lights;
    glm::vec3 ambient = lights.ambient();
    if (ImGui::ColorEdit3("ambient Ia", glm::value_ptr(ambient), hdrColor)) {
        requests.emplace_back(SetAmbient{ambient});
    }
    if (view.scene.sky) {
        // The sky's light (docs/lighting.md, "Environment light"): off until switched on.
        scene::EnvironmentLight environment =
            view.scene.environmentLight.value_or(scene::EnvironmentLight{.on = false});
        bool changed = ImGui::Checkbox("environment light (I): the sky lights", &environment.on);
        changed |= ImGui::SliderFloat("sky intensity", &environment.intensity, 0.0f,
                                      scene::maxEnvironmentIntensity, "%.2f",
                                      ImGuiSliderFlags_Logarithmic);
        if (changed) {
            requests.emplace_back(SetEnvironmentLight{environment});
        }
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
        std::string label = "light " + std::to_string(i) + " (" +
                            std::string(scene::lightTypeName(light.type)) + ")";
        if (light.attachedTo >= 0 &&
            static_cast<std::size_t>(light.attachedTo) < view.scene.objects.size()) {
            label +=
                " on " + objectLabel(view.scene.objects[static_cast<std::size_t>(light.attachedTo)],
                                     static_cast<std::size_t>(light.attachedTo));
        }
        if (ImGui::TreeNodeEx("light", ImGuiTreeNodeFlags_DefaultOpen, "%s", label.c_str())) {
            lightControls(view, i, requests);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
}

} // namespace shadelab::viewer
