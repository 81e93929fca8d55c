# SPDX-License-Identifier: MIT
# The proof that a new material parameter is one row: the lighting layer, the scene loader and
# writer, the models listing, the figure options and the MaterialBlock are compiled again here
# with SHADELAB_TEST_PARAMETER, which adds one field to lighting::Material and one row to
# lighting/Parameters.cpp and nothing else. ParameterRowTest.cpp then finds the parameter loaded,
# saved, listed, parsed and uploaded. Only layers that never see a Material (geometry, io, gl,
# platform) are linked as they are.
function(shadelab_sources_of target out)
    get_target_property(dir ${target} SOURCE_DIR)
    get_target_property(sources ${target} SOURCES)
    set(result)
    foreach(source IN LISTS sources)
        if(source MATCHES "\\.inc$")
            continue() # generated headers, included by the sources
        endif()
        if(IS_ABSOLUTE "${source}")
            list(APPEND result "${source}")
        else()
            list(APPEND result "${dir}/${source}")
        endif()
    endforeach()
    set(${out} ${result} PARENT_SCOPE)
endfunction()
shadelab_sources_of(shadelab_lighting SHADELAB_ROW_LIGHTING)
shadelab_sources_of(shadelab_scene SHADELAB_ROW_SCENE)

add_executable(parameter_row_tests ParameterRowTest.cpp ${SHADELAB_ROW_LIGHTING}
    ${SHADELAB_ROW_SCENE} ${PROJECT_SOURCE_DIR}/src/cli/ModelsListing.cpp
    ${PROJECT_SOURCE_DIR}/src/cli/Arguments.cpp ${PROJECT_SOURCE_DIR}/src/figures/MaterialOptions.cpp
    ${PROJECT_SOURCE_DIR}/src/render/MaterialBlock.cpp)
target_compile_definitions(parameter_row_tests PRIVATE SHADELAB_TEST_PARAMETER)
get_target_property(SHADELAB_ROW_SCENE_BINARY shadelab_scene BINARY_DIR)
target_include_directories(parameter_row_tests PRIVATE ${PROJECT_SOURCE_DIR}/src
                                                       ${SHADELAB_ROW_SCENE_BINARY})
target_link_libraries(parameter_row_tests PRIVATE shadelab_geometry shadelab_io shadelab_platform
    shadelab_gl glm::glm nlohmann_json::nlohmann_json GTest::gtest_main shadelab_warnings)
add_dependencies(parameter_row_tests shadelab_scene) # its embedded scenes and assets
gtest_discover_tests(parameter_row_tests PROPERTIES ENVIRONMENT "${SHADELAB_GL_TEST_ENVIRONMENT}"
                     LABELS gl)
