# SPDX-License-Identifier: MIT
#Argument parsing and the options that choose a scene, shared by every command : app /, viewer /
#and figures / all parse through it, so it sits below them and includes only scene and lighting.
add_library(shadelab_cli STATIC AnimationPlan.cpp Arguments.cpp ModelsListing.cpp SceneOptions.cpp SceneWarnings.cpp)
    target_include_directories(shadelab_cli PUBLIC ${PROJECT_SOURCE_DIR} / src)
        target_link_libraries(
            shadelab_cli PUBLIC shadelab_scene shadelab_lighting PRIVATE shadelab_warnings)
