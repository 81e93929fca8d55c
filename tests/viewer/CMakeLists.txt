# SPDX-License-Identifier: MIT
# Viewer tests. The pure ones (replay parsing, the camera controller, key bindings) need
# nothing; the GL ones open a real GLFW window and so need an X display. with-display.sh
# uses the display it is given (scripts/run-tests.sh shares one Xvfb server) or starts its
# own through xvfb-run; with neither, the GL tests fail: a skip would not be a pass.
add_executable(viewer_tests
    InputReplayTest.cpp CameraControllerTest.cpp KeyBindingsTest.cpp
    ViewerTestSupport.cpp ViewerGlTest.cpp ViewerKeysGlTest.cpp ViewerCliTest.cpp
    ViewerPickTest.cpp ViewerLightsTest.cpp GizmoMathTest.cpp EditHistoryTest.cpp
    ViewerUndoTest.cpp ViewerGizmoTest.cpp PanelLayoutTest.cpp ViewerEqualsRenderTest.cpp
    ViewerSavedSceneTest.cpp RestingDetailTest.cpp ViewerSafeKeysTest.cpp FramePacingTest.cpp FrameLogTest.cpp
    ViewerModelFileTest.cpp ViewerMaterialsTest.cpp)
target_link_libraries(viewer_tests PRIVATE
    shadelab_viewer shadelab_reference shadelab_scene shadelab_lighting shadelab_io
    nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main ${CMAKE_DL_LIBS} shadelab_warnings)
target_compile_definitions(viewer_tests PRIVATE
    SHADELAB_BINARY="$<TARGET_FILE:shadelab>"
    SHADELAB_SOURCE_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes"
    SHADELAB_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
    SHADELAB_VIEWER_DOC="${PROJECT_SOURCE_DIR}/docs/viewer.md")
# The CLI tests run the real binary (the no-display test must be a separate process).
add_dependencies(viewer_tests shadelab)

set(SHADELAB_WITH_DISPLAY ${CMAKE_CURRENT_SOURCE_DIR}/with-display.sh)
add_test(NAME viewer_unit_tests
         COMMAND $<TARGET_FILE:viewer_tests> --gtest_filter=InputReplay*:CameraController*:KeyBindings*:GizmoMath*:EditHistory*:PanelLayout*:FramePacing*:FrameLog*:ModelFileWatcher*)
add_test(NAME viewer_gl_tests
         COMMAND ${SHADELAB_WITH_DISPLAY} $<TARGET_FILE:viewer_tests> --gtest_filter=ViewerGl*:ViewerCli*:ViewerKeys*)
# The window against `render` at 320x240, 640x360 and 1280x720 for four scenes: its own entry,
# with its own time limit.
add_test(NAME viewer_equals_render_tests
         COMMAND ${SHADELAB_WITH_DISPLAY} $<TARGET_FILE:viewer_tests> --gtest_filter=ViewerEqualsRender*)
set_tests_properties(viewer_equals_render_tests PROPERTIES LABELS "gl;viewer" TIMEOUT 600
                     ENVIRONMENT "${SHADELAB_GL_TEST_ENVIRONMENT}")
set_tests_properties(viewer_unit_tests PROPERTIES LABELS viewer)
# The child processes (shadelab render, shadelab view) inherit the same environment.
set_tests_properties(viewer_gl_tests PROPERTIES LABELS "gl;viewer" TIMEOUT 180
                     ENVIRONMENT "${SHADELAB_GL_TEST_ENVIRONMENT}")
