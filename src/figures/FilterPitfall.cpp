// SPDX-License-Identifier: MIT
#include "figures/FilterPitfall.h"

#include <string>

#include "figures/PitfallScenes.h"
#include "scene/SceneEdits.h"

namespace shadelab::figures {
namespace {

struct FilterPanel {
    PanelRole role;
    std::string label;
    scene::Sampling sampling; // of the ground's texture; all else is the scene file's
};

} // namespace

PitfallFigure renderFilterPitfall(render::Renderer& renderer, const Font& font,
                                  scene::ImageSize panelSize, int samples) {
    const FilterPanel panels[] = {
        {PanelRole::Mistake, "\"filter\": \"nearest\"", {scene::TextureFilter::Nearest}},
        // The default: neither the mistake nor the fix, the picture most scenes get.
        {PanelRole::Reference, "\"trilinear\", the default", {scene::TextureFilter::Trilinear}},
        {PanelRole::Fix,
         "\"anisotropic\", 16x",
         {scene::TextureFilter::Anisotropic, scene::TextureWrap::Repeat, 16.0f}},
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
        // A ground 120 units across seen from 0.6 above: near the camera a texel covers many
        // pixels, at the horizon hundreds of texels fall into one, which is where filters part.
        scene::Scene scene = pitfallScene("grazing-checker");
        scene.name = figure.slug;
        scene::ownSurface(scene, 0).texture.sampling = panel.sampling;
        figure.panels.push_back(
            {panel.role, panel.label,
             render::renderOffscreen(renderer, scene, panelSize, 0.0, samples)});
    }
    figure.figure = composePitfall(figure, font);
    return figure;
}

} // namespace shadelab::figures
