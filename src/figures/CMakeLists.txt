# SPDX-License-Identifier: MIT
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
shadelab_embed(TARGET shadelab_figures OUTPUT EmbeddedPitfallScenes.inc
               COMMENT "Embedding the pitfalls' scenes" FILES ${SHADELAB_PITFALL_SCENE_FILES})
