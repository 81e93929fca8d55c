// SPDX-License-Identifier: MIT
#include "viewer/ImGuiLayer.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "platform/Context.h"

namespace shadelab::viewer {

ImGuiLayer::ImGuiLayer(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    // No imgui.ini beside wherever the viewer happens to be started: the layout is fixed.
    io.IniFilename = nullptr;
    ImGui::StyleColorsDark();
    // On a HiDPI screen the panel's text and spacing grow with the screen's content scale
    // (1 under Xvfb); the panel's "text size" changes the text from there.
    float scaleX = 1.0f, scaleY = 1.0f;
    glfwGetWindowContentScale(window, &scaleX, &scaleY);
    if (scaleY > 1.0f) {
        io.FontGlobalScale = scaleY;
        ImGui::GetStyle().ScaleAllSizes(scaleY);
    }
    if (!ImGui_ImplGlfw_InitForOpenGL(window, true)) {
        ImGui::DestroyContext();
        throw platform::ContextError("Dear ImGui cannot use this GLFW window");
    }
    // GLSL 3.30 works on both contexts the window may get (4.5 or 3.3 core).
    if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        throw platform::ContextError("Dear ImGui cannot initialise its OpenGL 3 renderer");
    }
}

ImGuiLayer::~ImGuiLayer() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void ImGuiLayer::beginFrame(const Pointer* replayed) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (replayed) {
        // ImGui 1.86's GLFW backend has just polled the real cursor; the replay overrides it
        // before NewFrame() reads it, so a scripted click lands where the script says.
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = ImVec2(static_cast<float>(replayed->x), static_cast<float>(replayed->y));
        for (int i = 0; i < 3; ++i) {
            io.MouseDown[i] = replayed->down[i];
        }
        io.MouseWheel += static_cast<float>(replayed->wheel);
    }
    ImGui::NewFrame();
}

void ImGuiLayer::endFrame() {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

bool ImGuiLayer::wantsMouse() {
    return ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureMouse;
}

bool ImGuiLayer::anyItemActive() {
    return ImGui::GetCurrentContext() != nullptr && ImGui::IsAnyItemActive();
}

bool ImGuiLayer::wantsKeyboard() {
    return ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureKeyboard;
}

} // namespace shadelab::viewer
