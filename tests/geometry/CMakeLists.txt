# SPDX-License-Identifier: MIT
add_executable(geometry_tests MeshTest.cpp ShapesTest.cpp TeapotTest.cpp PlantsTest.cpp
    UvMappingTest.cpp SmoothNormalsTest.cpp TriangulationTest.cpp ObjQuirksTest.cpp
    ObjModelTest.cpp MeshDistanceTest.cpp)
target_link_libraries(geometry_tests PRIVATE shadelab_geometry GTest::gtest_main shadelab_warnings)
target_compile_definitions(geometry_tests PRIVATE
    SHADELAB_OBJ_QUIRKS_DIR="${PROJECT_SOURCE_DIR}/tests/data/obj-quirks")
gtest_discover_tests(geometry_tests)
