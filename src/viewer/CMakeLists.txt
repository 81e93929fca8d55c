# SPDX-License-Identifier: MIT
# The interactive viewer: a GLFW window, camera control, live switching, a Dear ImGui panel.
add_library(shadelab_viewer STATIC
    InputEvent.cpp InputReplay.cpp CameraController.cpp KeyBindings.cpp FrameStats.cpp
    SceneSession.cpp SceneInteraction.cpp LightEditor.cpp ImGuiLayer.cpp ViewerPanel.cpp Viewer.cpp
    ViewerCommands.cpp InputRouter.cpp FrameCapture.cpp MaterialPanel.cpp LightPanel.cpp ShadowPanel.cpp
    ViewCommand.cpp ViewerEdits.cpp EditHistory.cpp GizmoMath.cpp GizmoHandles.cpp ObjectGizmo.cpp
    PanelLayout.cpp RestingDetail.cpp FramePacing.cpp SourceShaderDirectory.cpp FrameLog.cpp)
target_include_directories(shadelab_viewer PUBLIC ${PROJECT_SOURCE_DIR}/src)
# The checkout's absolute path, in one file only: a define on the whole target would differ
# between checkouts and so miss the compiler cache for every file of every target above it.
set_source_files_properties(SourceShaderDirectory.cpp PROPERTIES
    COMPILE_DEFINITIONS SHADELAB_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
# render and platform are PUBLIC: Viewer.h hands out the Renderer, the Window and images,
# which the tests use.
target_link_libraries(shadelab_viewer
    PUBLIC shadelab_cli shadelab_render shadelab_platform shadelab_io
    PRIVATE PkgConfig::IMGUI PkgConfig::GLFW shadelab_warnings)
