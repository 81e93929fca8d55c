# SPDX-License-Identifier: MIT
add_library(shadelab_geometry STATIC
    Sphere.cpp Plane.cpp Cube.cpp Triangle.cpp Tangents.cpp ObjLoader.cpp SmoothNormals.cpp ObjText.cpp
    FloatText.cpp PolygonTriangulation.cpp RegularFile.cpp ObjParts.cpp MtlText.cpp MtlMapText.cpp TextLines.cpp
    GltfModel.cpp GltfAccessors.cpp GltfNodes.cpp GltfPreflight.cpp
    Frustum.cpp Cylinder.cpp Cone.cpp Torus.cpp SphericalSurface.cpp Icosphere.cpp
    TeapotPatches.cpp Teapot.cpp PlantParts.cpp Tree.cpp Bush.cpp MeshDistance.cpp)
target_include_directories(shadelab_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
if(SHADELAB_FUZZ)
    # The fuzz build compiles tinyobjloader from Debian's header into the targets, with the
    # same sanitizers and coverage instrumentation as our code, so libFuzzer steers by the
    # parser's branches and ASan sees its reads (docs/security.md). -w: its warnings are not ours.
    # tinygltf the same way, without stb (GltfModel.cpp decodes no image itself).
    add_library(shadelab_tinyobjloader STATIC TinyObjLoaderImplementation.cpp)
    target_compile_options(shadelab_tinyobjloader PRIVATE -w)
    target_link_libraries(shadelab_tinyobjloader PRIVATE shadelab_warnings)
    add_library(shadelab_tinygltf STATIC TinyGltfImplementation.cpp)
    target_compile_definitions(shadelab_tinygltf PUBLIC TINYGLTF_NO_STB_IMAGE
                                                        TINYGLTF_NO_STB_IMAGE_WRITE)
    target_compile_options(shadelab_tinygltf PRIVATE -w)
    target_link_libraries(shadelab_tinygltf PRIVATE shadelab_warnings nlohmann_json::nlohmann_json)
    target_link_libraries(shadelab_geometry PUBLIC glm::glm PRIVATE shadelab_warnings
                                                                    shadelab_tinyobjloader
                                                                    shadelab_tinygltf
                                                                    nlohmann_json::nlohmann_json)
else()
    # The normal build links Debian's shared libraries (the browser's are compiled in
    # cmake/Web.cmake under the same names).
    target_link_libraries(shadelab_geometry PUBLIC glm::glm PRIVATE shadelab_warnings
                                                                    tinyobjloader::tinyobjloader
                                                                    TinyGLTF::TinyGLTF
                                                                    nlohmann_json::nlohmann_json)
endif()
