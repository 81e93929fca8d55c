add_library(shadelab_geometry STATIC
    Sphere.cpp Plane.cpp Cube.cpp Triangle.cpp Tangents.cpp ObjLoader.cpp SmoothNormals.cpp ObjText.cpp PolygonTriangulation.cpp RegularFile.cpp
    Frustum.cpp Cylinder.cpp Cone.cpp Torus.cpp SphericalSurface.cpp Icosphere.cpp
    TeapotPatches.cpp Teapot.cpp PlantParts.cpp Tree.cpp Bush.cpp)
target_include_directories(shadelab_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_geometry PUBLIC glm::glm PRIVATE shadelab_warnings tinyobjloader::tinyobjloader)
