# SPDX-License-Identifier: MIT
# The interactive viewer: a GLFW window, camera control, live switching, a Dear ImGui panel.
add_library(shadelab_viewer STATIC
    InputEvent.cpp InputReplay.cpp CameraController.cpp KeyBindings.cpp FrameStats.cpp
    SceneSession.cpp SceneInteraction.cpp LightEditor.cpp ImGuiLayer.cpp ViewerPanel.cpp Viewer.cpp
    ViewerCommands.cpp InputRouter.cpp FrameCapture.cpp MaterialPanel.cpp LightPanel.cpp ShadowPanel.cpp
    ViewCommand.cpp ViewerEdits.cpp EditHistory.cpp GizmoMath.cpp GizmoHandles.cpp ObjectGizmo.cpp
    PanelLayout.cpp RestingDetail.cpp)
target_include_directories(shadelab_viewer PUBLIC ${PROJECT_SOURCE_DIR}/src)
# render and platform are PUBLIC: Viewer.h hands out the Renderer, the Window and images,
# which the tests use.
target_link_libraries(shadelab_viewer
    PUBLIC shadelab_cli shadelab_render shadelab_platform shadelab_io
    PRIVATE PkgConfig::IMGUI PkgConfig::GLFW shadelab_warnings)
