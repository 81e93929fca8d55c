# SPDX-License-Identifier: MIT
# The repository's generated data matches its generator.
add_executable(tools_tests GeneratedTexturesTest.cpp)
target_link_libraries(tools_tests PRIVATE shadelab_texture_generator shadelab_io GTest::gtest_main
                                          shadelab_warnings)
target_compile_definitions(tools_tests PRIVATE SHADELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(tools_tests)

# The sample model scenes/models/vase.obj is what scripts/make-vase.py writes (python3 is in
# Debian's base system; without it the test cannot run, so it is not added).
find_program(SHADELAB_PYTHON3 python3)
if(SHADELAB_PYTHON3)
    add_test(NAME generated_vase_model
             COMMAND ${SHADELAB_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/make-vase.py --check)
endif()
# The OBJ quirk files of tests/data/obj-quirks are what scripts/make-obj-quirks.py writes.
if(SHADELAB_PYTHON3)
    add_test(NAME generated_obj_quirks
             COMMAND ${SHADELAB_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/make-obj-quirks.py --check)
endif()
# The OBJ models of tests/data/obj-models and the built-in crate are what
# scripts/make-obj-models.py writes.
if(SHADELAB_PYTHON3)
    add_test(NAME generated_obj_models
             COMMAND ${SHADELAB_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/make-obj-models.py --check)
endif()
# The glTF models of tests/data/gltf-models, the built-in gem and the fuzz seeds are what
# scripts/make-gltf-models.py writes.
if(SHADELAB_PYTHON3)
    add_test(NAME generated_gltf_models
             COMMAND ${SHADELAB_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/make-gltf-models.py --check)
endif()
