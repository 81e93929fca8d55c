# SPDX-License-Identifier: MIT
# Tests of the lighting layer: the formulas of LIGHTING.md in double, and the GLSL twins' names.
add_executable(lighting_tests
    WorkedValuesTest.cpp
    SpotValuesTest.cpp
    PropertiesTest.cpp
    ShaderSourceTest.cpp
    PresetTest.cpp
    ParametersTest.cpp
    ToneMapTest.cpp
    LightFalloffTest.cpp
    EnvironmentTest.cpp
    ModelFileTest.cpp
    TermsTest.cpp)
target_link_libraries(lighting_tests PRIVATE shadelab_lighting GTest::gtest_main shadelab_warnings)
# The shader source is read at run time from the source tree, not copied, so the test always sees
# the file that the composer includes.
target_compile_definitions(lighting_tests PRIVATE SHADELAB_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
gtest_discover_tests(lighting_tests)
target_compile_definitions(lighting_tests PRIVATE SHADELAB_MODEL_FILE_DIR="${PROJECT_SOURCE_DIR}/tests/data/model-files")
