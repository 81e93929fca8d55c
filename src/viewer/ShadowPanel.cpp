// SPDX-License-Identifier: MIT
#include "viewer/ShadowPanel.h"

#include <string>

#include <imgui.h>

namespace shadelab::viewer {

void toggleShadows(render::Renderer& renderer) {
    render::RendererOptions options = renderer.options();
    options.shadows = !options.shadows;
    renderer.setOptions(options);
}

void shadowsSection(const scene::Scene& scene, render::Renderer* rendererOrNull,
                    std::vector<ViewerCommand>& requests) {
    if (rendererOrNull == nullptr || !ImGui::CollapsingHeader("Shadows")) {
        return;
    }
    render::Renderer& renderer = *rendererOrNull;
    bool on = renderer.options().shadows;
    if (ImGui::Checkbox("shadows (X)", &on)) {
        toggleShadows(renderer);
    }
    // Which lights cast shadows; a fifth cannot be ticked, as a file cannot name one.
    std::size_t casting = 0;
    for (const scene::Light& light : scene.lights.lights()) {
        casting += light.castsShadows ? 1 : 0;
    }
    for (std::size_t i = 0; i < scene.lights.lights().size(); ++i) {
        scene::Light light = scene.lights.lights()[i];
        bool casts = light.castsShadows;
        const bool full = !casts && casting >= scene::maxShadowLights;
        ImGui::BeginDisabled(full);
        if (ImGui::Checkbox(("light " + std::to_string(i) + " casts shadows").c_str(), &casts)) {
            light.castsShadows = casts;
            requests.emplace_back(SetLight{i, light});
        }
        ImGui::EndDisabled();
    }
    scene::ShadowMaps maps = scene.shadowMaps;
    int exponent = 8;
    while ((1 << exponent) < maps.size) {
        ++exponent;
    }
    if (ImGui::SliderInt("size: 2^", &exponent, 8, 13)) {
        maps.size = 1 << exponent; // 256 to 8192, powers of two as the file allows
    }
    ImGui::SameLine();
    ImGui::Text("= %d", maps.size);
    int filter = maps.filter == scene::ShadowFilter::Pcf ? 1 : 0;
    ImGui::RadioButton("hard", &filter, 0);
    ImGui::SameLine();
    ImGui::RadioButton("pcf", &filter, 1);
    maps.filter = filter == 1 ? scene::ShadowFilter::Pcf : scene::ShadowFilter::Hard;
    ImGui::SliderFloat("radius (texels)", &maps.radius, 0.0f, 8.0f, "%.2f");
    if (!(maps == scene.shadowMaps)) {
        requests.emplace_back(SetShadowMaps{maps});
    }
    const render::FrameStats& stats = renderer.lastFrameStats();
    ImGui::Text("map layers drawn this frame: %zu", stats.shadowLayers);
}

} // namespace shadelab::viewer
