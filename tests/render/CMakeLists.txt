# SPDX-License-Identifier: MIT
# GL tests: they render small images through headless EGL (llvmpipe here) and compare them
# with the CPU reference renderer.
add_executable(render_gl_tests
    GlTestEnvironment.cpp ReferenceCheck.cpp TestAssets.cpp ReferenceMatchTest.cpp
    AcceptanceTest.cpp ObserverUploadTest.cpp GlWrapperTest.cpp SpotLightMatchTest.cpp TextureMatchTest.cpp
    SkyMatchTest.cpp ToneMapGlTest.cpp HierarchyMatchTest.cpp PickPassTest.cpp CullingLodTest.cpp
    InstancingTest.cpp SmoothObjMatchTest.cpp MaterialBlockTest.cpp ShadowMatchTest.cpp ShadowScenes.cpp
    ShadowFailureTest.cpp ShadowPassTest.cpp WebPathsTest.cpp ObjQuirksMatchTest.cpp FrameTest.cpp OutlineTest.cpp
    ObjModelMatchTest.cpp ObjMapsMatchTest.cpp BackFaceMatchTest.cpp TextureFilterMatchTest.cpp MapsMatchTest.cpp
    TransparencyMatchTest.cpp GltfMatchTest.cpp EnvironmentMatchTest.cpp
    ModelFileMatchTest.cpp ModelFileErrorsTest.cpp ModelFileInlineTest.cpp
    PassIsolationTest.cpp ForestWorkTest.cpp DrawOrderTest.cpp MaterialBuffersTest.cpp
    TermViewMatchTest.cpp)
target_link_libraries(render_gl_tests PRIVATE
    shadelab_render shadelab_platform shadelab_reference shadelab_scene shadelab_io
    GTest::gtest GTest::gtest_main shadelab_warnings)
target_compile_definitions(render_gl_tests PRIVATE
    SHADELAB_OBJ_QUIRKS_DIR="${PROJECT_SOURCE_DIR}/tests/data/obj-quirks"
    SHADELAB_OBJ_MODELS_DIR="${PROJECT_SOURCE_DIR}/tests/data/obj-models"
    SHADELAB_GLTF_MODELS_DIR="${PROJECT_SOURCE_DIR}/tests/data/gltf-models"
    SHADELAB_MODEL_FILE_DIR="${PROJECT_SOURCE_DIR}/tests/data/model-files"
    SHADELAB_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
gtest_discover_tests(render_gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${SHADELAB_GL_TEST_ENVIRONMENT}" LABELS gl)

# Every surface program a scene can reach, composed and linked (render/StageInterface.h): a
# binary of its own, so that ctest runs it beside the other GL tests. Its time is the driver's
# compiling, which a sanitizer does not instrument, and the composer it calls runs under the
# sanitizers in every other GL test: so it runs once, in the default build (CI's time).
if(NOT SHADELAB_SANITIZE)
    add_executable(variant_link_tests GlTestEnvironment.cpp VariantLinkTest.cpp)
    target_link_libraries(variant_link_tests PRIVATE
        shadelab_render shadelab_platform shadelab_scene GTest::gtest GTest::gtest_main
        shadelab_warnings)
    gtest_discover_tests(variant_link_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT "${SHADELAB_GL_TEST_ENVIRONMENT}" LABELS gl)
endif()

# The reference's exact shadow rays, without GL.
add_executable(reference_tests ShadowReferenceTest.cpp ShadowScenes.cpp SplitSumErrorTest.cpp
    TermSumReferenceTest.cpp)
target_link_libraries(reference_tests PRIVATE shadelab_reference shadelab_scene
    GTest::gtest_main shadelab_warnings)
gtest_discover_tests(reference_tests)
