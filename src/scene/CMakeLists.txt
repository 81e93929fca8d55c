# Transform, Camera, Light, Scene and the scene-file loader. No GL at all.
add_library(shadelab_scene STATIC
    Transform.cpp BezierPath.cpp Camera.cpp Frame.cpp Lights.cpp Scene.cpp Texture.cpp Suggestions.cpp
    Text.cpp Budget.cpp OutputName.cpp FiniteCheck.cpp
    SceneLoader.cpp SceneWriter.cpp BuiltinScenes.cpp SceneEdits.cpp
    loader/JsonPaths.cpp loader/Messages.cpp loader/PositionedJson.cpp loader/Positions.cpp
    loader/LineMap.cpp loader/Validator.cpp
    loader/CameraReader.cpp loader/LightReader.cpp loader/MaterialReader.cpp
    loader/MeshReader.cpp loader/TransformReader.cpp loader/AssetReader.cpp
    loader/TextureReader.cpp loader/ObjectReader.cpp loader/ShadowReader.cpp)
target_include_directories(shadelab_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_scene
    PUBLIC shadelab_lighting shadelab_geometry shadelab_io glm::glm
    PRIVATE shadelab_warnings nlohmann_json::nlohmann_json)
shadelab_precompile(shadelab_scene <nlohmann/json.hpp> <glm/mat4x4.hpp> <glm/vec3.hpp>)
# The built-in scenes are the JSON files of scenes/, embedded at build time so the binary
# needs no data directory and the files can never drift from what `render` uses.
file(GLOB SHADELAB_SCENE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.json)
set(SHADELAB_EMBEDDED_SCENES ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedScenes.inc)
# A CMake list would be split by the shell; pass it joined with "|".
string(REPLACE ";" "|" SHADELAB_SCENE_FILES_JOINED "${SHADELAB_SCENE_FILES}")
add_custom_command(
    OUTPUT ${SHADELAB_EMBEDDED_SCENES}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SHADELAB_EMBEDDED_SCENES}
            "-DINPUTS=${SHADELAB_SCENE_FILES_JOINED}"
            -P ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake
    DEPENDS ${SHADELAB_SCENE_FILES} ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake
    COMMENT "Embedding the built-in scenes" VERBATIM)
target_sources(shadelab_scene PRIVATE ${SHADELAB_EMBEDDED_SCENES})
target_include_directories(shadelab_scene PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

# The images and models the built-in scenes use (scenes/textures/, scenes/models/), embedded
# the same way as byte arrays.
file(GLOB SHADELAB_ASSET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/textures/*.png
     ${PROJECT_SOURCE_DIR}/scenes/models/*.obj)
set(SHADELAB_EMBEDDED_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedAssets.inc)
string(REPLACE ";" "|" SHADELAB_ASSET_FILES_JOINED "${SHADELAB_ASSET_FILES}")
add_custom_command(
    OUTPUT ${SHADELAB_EMBEDDED_ASSETS}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SHADELAB_EMBEDDED_ASSETS}
            "-DINPUTS=${SHADELAB_ASSET_FILES_JOINED}" -DBASE=${PROJECT_SOURCE_DIR}/scenes
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedBinary.cmake
    DEPENDS ${SHADELAB_ASSET_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedBinary.cmake
    COMMENT "Embedding the built-in scenes' images" VERBATIM)
target_sources(shadelab_scene PRIVATE ${SHADELAB_EMBEDDED_ASSETS})
