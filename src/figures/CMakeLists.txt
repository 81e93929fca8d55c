# Teaching figures: comparison grids, shininess and lobe plots, the lecture's pitfalls.
# Plots are built as a Drawing and written by two back ends (SVG, raster); the grid and the
# pitfalls are rendered with the ordinary Renderer and labelled with a Debian TrueType font.
add_library(shadelab_figures STATIC
    Drawing.cpp Font.cpp Raster.cpp SvgWriter.cpp PlotText.cpp
    ShininessPlot.cpp LobePlot.cpp MaterialOptions.cpp
    ContactSheet.cpp CellMaterials.cpp CompareFigure.cpp SweepFigure.cpp Pitfalls.cpp PitfallScenes.cpp ShadowPitfalls.cpp FilterPitfall.cpp IndexHtml.cpp
    CommandSupport.cpp SlideOptions.cpp CompareCommand.cpp SweepCommand.cpp PlotCommand.cpp PitfallsCommand.cpp)
target_include_directories(shadelab_figures PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_figures
    PUBLIC shadelab_cli shadelab_render shadelab_io
    PRIVATE shadelab_platform shadelab_scene shadelab_lighting PkgConfig::STB glm::glm
            shadelab_warnings)
# The pitfalls' scenes are the JSON files of scenes/pitfalls/, embedded like the built-in scenes.
file(GLOB SHADELAB_PITFALL_SCENE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/pitfalls/*.json)
set(SHADELAB_EMBEDDED_PITFALL_SCENES ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedPitfallScenes.inc)
string(REPLACE ";" "|" SHADELAB_PITFALL_SCENE_FILES_JOINED "${SHADELAB_PITFALL_SCENE_FILES}")
add_custom_command(
    OUTPUT ${SHADELAB_EMBEDDED_PITFALL_SCENES}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SHADELAB_EMBEDDED_PITFALL_SCENES}
            "-DINPUTS=${SHADELAB_PITFALL_SCENE_FILES_JOINED}"
            -P ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake
    DEPENDS ${SHADELAB_PITFALL_SCENE_FILES} ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake
    COMMENT "Embedding the pitfalls' scenes" VERBATIM)
target_sources(shadelab_figures PRIVATE ${SHADELAB_EMBEDDED_PITFALL_SCENES})
target_include_directories(shadelab_figures PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
