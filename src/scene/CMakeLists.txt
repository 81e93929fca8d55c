# SPDX-License-Identifier: MIT
# Transform, Camera, Light, Scene and the scene-file loader. No GL at all.
add_library(shadelab_scene STATIC
    Transform.cpp BezierPath.cpp Camera.cpp Frame.cpp Lights.cpp Scene.cpp MaterialTable.cpp Texture.cpp
    Suggestions.cpp
    Text.cpp Budget.cpp OutputName.cpp FiniteCheck.cpp Placement.cpp BlendOrder.cpp
    SceneLoader.cpp SceneWriter.cpp MaterialJson.cpp BuiltinScenes.cpp SceneEdits.cpp ModelScene.cpp LightTypeNames.cpp
    loader/JsonPaths.cpp loader/Messages.cpp loader/PositionedJson.cpp loader/Positions.cpp
    loader/LineMap.cpp loader/Validator.cpp
    loader/CameraReader.cpp loader/LightReader.cpp loader/MaterialReader.cpp loader/BrdfMaterialReader.cpp
    loader/BrdfFileReader.cpp
    loader/MeshReader.cpp loader/MeshFileReader.cpp loader/ModelFiles.cpp
    loader/ModelMaterials.cpp loader/ModelMaps.cpp loader/MtlImages.cpp loader/ModelParts.cpp
    loader/GltfFileReader.cpp loader/GltfMaterials.cpp loader/GltfParts.cpp loader/GltfLights.cpp loader/TransformReader.cpp loader/AssetReader.cpp
    loader/TextureReader.cpp loader/ObjectReader.cpp loader/ShadowReader.cpp
    loader/InlineMaterials.cpp)
target_include_directories(shadelab_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_scene
    PUBLIC shadelab_lighting shadelab_geometry shadelab_io glm::glm
    PRIVATE shadelab_warnings nlohmann_json::nlohmann_json)
shadelab_precompile(shadelab_scene <nlohmann/json.hpp> <glm/mat4x4.hpp> <glm/vec3.hpp>)
# The built-in scenes are the JSON files of scenes/, embedded at build time so the binary
# needs no data directory and the files can never drift from what `render` uses.
file(GLOB SHADELAB_SCENE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.json)
shadelab_embed(TARGET shadelab_scene OUTPUT EmbeddedScenes.inc
               COMMENT "Embedding the built-in scenes" FILES ${SHADELAB_SCENE_FILES})

# The images and models the built-in scenes use (scenes/textures/, scenes/models/), embedded
# the same way as byte arrays.
file(GLOB SHADELAB_ASSET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/textures/*.png
     ${PROJECT_SOURCE_DIR}/scenes/models/*.obj
     ${PROJECT_SOURCE_DIR}/scenes/models/*.mtl ${PROJECT_SOURCE_DIR}/scenes/models/*.png
     ${PROJECT_SOURCE_DIR}/scenes/models/*.gltf ${PROJECT_SOURCE_DIR}/scenes/models/*.glb
     ${PROJECT_SOURCE_DIR}/scenes/models/*.bin)
# The page leaves the large images (the Earth, the sky's faces: over 64 KiB each) out of its
# .wasm, so that a first picture does not wait for them: they are copied beside the page as
# assets/PATH and fetched when a scene first names them (docs/web.md, "Size and speed").
set(SHADELAB_LAZY_ASSET_FILES "")
if(EMSCRIPTEN)
    foreach(asset IN LISTS SHADELAB_ASSET_FILES)
        file(SIZE ${asset} bytes)
        if(bytes GREATER 65536)
            list(APPEND SHADELAB_LAZY_ASSET_FILES ${asset})
            file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR}/scenes ${asset})
            configure_file(${asset} ${PROJECT_BINARY_DIR}/assets/${relative} COPYONLY)
        endif()
    endforeach()
    if(SHADELAB_LAZY_ASSET_FILES)
        list(REMOVE_ITEM SHADELAB_ASSET_FILES ${SHADELAB_LAZY_ASSET_FILES})
    endif()
endif()
shadelab_embed(TARGET shadelab_scene OUTPUT EmbeddedAssets.inc BINARY BASE ${PROJECT_SOURCE_DIR}/scenes
               COMMENT "Embedding the built-in scenes' images" FILES ${SHADELAB_ASSET_FILES}
               LAZY ${SHADELAB_LAZY_ASSET_FILES})
