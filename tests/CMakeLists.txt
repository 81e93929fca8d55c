find_package(GTest REQUIRED)
include(GoogleTest)

# Each folder holds the tests of one layer; GL tests (which need a context) are in gl/.
add_subdirectory(lighting)
add_subdirectory(scene)
add_subdirectory(geometry)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(viewer)
add_subdirectory(figures)
