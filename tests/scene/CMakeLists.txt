# SPDX-License-Identifier: MIT
# Loader-level tests of the scene format: the happy path and malformed scenes.
add_executable(scene_tests SceneLoaderTest.cpp SceneErrorsTest.cpp SemesterErrorsTest.cpp
    BezierPathTest.cpp MeshAndBezierReaderTest.cpp PresetSceneTest.cpp SceneWriterTest.cpp
    HierarchyTest.cpp SceneEditsTest.cpp BuiltinScenesTest.cpp ShadowKeysTest.cpp EnvironmentKeysTest.cpp MessageRulesTest.cpp
    ObjMaterialsTest.cpp ObjMapsTest.cpp LightTypeNamesTest.cpp PlacementTest.cpp TextureSamplingTest.cpp GltfModelsTest.cpp
    BrdfMaterialTest.cpp BrdfSceneWriterTest.cpp GltfLeniencyTest.cpp MaterialTableTest.cpp)
find_package(ZLIB REQUIRED) # MessageRulesTest writes a huge PNG
target_link_libraries(scene_tests PRIVATE shadelab_scene GTest::gtest_main shadelab_warnings
                                          nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_definitions(scene_tests PRIVATE
    SHADELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
    SHADELAB_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
    SHADELAB_OBJ_QUIRKS_DIR="${PROJECT_SOURCE_DIR}/tests/data/obj-quirks"
    SHADELAB_OBJ_MODELS_DIR="${PROJECT_SOURCE_DIR}/tests/data/obj-models"
    SHADELAB_GLTF_MODELS_DIR="${PROJECT_SOURCE_DIR}/tests/data/gltf-models"
    SHADELAB_MODEL_FILE_DIR="${PROJECT_SOURCE_DIR}/tests/data/model-files")
gtest_discover_tests(scene_tests)
