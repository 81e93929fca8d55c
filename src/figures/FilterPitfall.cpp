#include "figures/FilterPitfall.h"

#include <string>

#include "scene/SceneLoader.h"

namespace shadelab::figures {
namespace {

// A ground 120 units across, its checker repeated so that a square is half a unit, seen
// from 0.6 above it: near the camera a texel covers many pixels, at the horizon hundreds of
// texels fall into one pixel, which is where the filters part.
std::string groundScene(const std::string& sampling) {
    return R"({
  "camera": {"eye": [0, 0.6, 4], "target": [0, 0.25, -6], "fovY": 50, "far": 200},
  "sky": {"gradient": {"zenith": [0.25, 0.45, 0.8], "horizon": [0.8, 0.85, 0.9]}},
  "ambient": 0.35,
  "lights": [{"type": "directional", "direction": [0.3, -1, -0.4], "color": 0.75}],
  "objects": [
    {"name": "ground", "mesh": "plane",
     "material": {"model": "lambert", "rd": 1,
                  "texture": {"checker": {"squares": [8, 8], "colors": [[0.95, 0.95, 0.9], [0.08, 0.1, 0.15]]},
                              )" +
           sampling + R"(},
                  "uvScale": [30, 30]},
     "transform": [{"scale": 60}]}]
})";
}

struct FilterPanel {
    PanelRole role;
    std::string label;
    std::string sampling; // the texture's keys beside its checker
};

} // namespace

PitfallFigure renderFilterPitfall(render::Renderer& renderer, const Font& font,
                                  scene::ImageSize panelSize, int samples) {
    const FilterPanel panels[] = {
        {PanelRole::Mistake, "\"filter\": \"nearest\"", R"("filter": "nearest")"},
        // The default: neither the mistake nor the fix, the picture most scenes get.
        {PanelRole::Reference, "\"trilinear\", the default", R"("filter": "trilinear")"},
        {PanelRole::Fix, "\"anisotropic\", 16x", R"("filter": "anisotropic", "anisotropy": 16)"},
    };
    PitfallFigure figure{
        'm',
        "m-texture-filtering",
        "(m) Texture filtering on a ground at a grazing angle",
        "Nearest reads one texel per pixel: far away, where hundreds of texels fall into a "
        "pixel, the checker breaks into moire (MSAA does not help: it shades once a pixel). "
        "Trilinear averages the mipmap level that the footprint's long side asks for, so the "
        "distance fades to grey. 16x anisotropic takes up to 16 samples along that side and "
        "keeps the squares much further out. A texture's \"filter\" key picks one.",
        {},
        {}};
    for (const FilterPanel& panel : panels) {
        scene::Scene scene = scene::parseScene(groundScene(panel.sampling), "pitfall (m)", ".");
        scene.name = figure.slug;
        figure.panels.push_back(
            {panel.role, panel.label,
             render::renderOffscreen(renderer, scene, panelSize, 0.0, samples)});
    }
    figure.figure = composePitfall(figure, font);
    return figure;
}

} // namespace shadelab::figures
