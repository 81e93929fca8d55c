add_executable(geometry_tests MeshTest.cpp ShapesTest.cpp TeapotTest.cpp PlantsTest.cpp
    UvMappingTest.cpp SmoothNormalsTest.cpp)
target_link_libraries(geometry_tests PRIVATE shadelab_geometry GTest::gtest_main shadelab_warnings)
gtest_discover_tests(geometry_tests)
