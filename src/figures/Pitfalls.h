// SPDX-License-Identifier: MIT
#pragma once
// The lecture's classic mistakes (a)-(g), the shadow maps' (h)-(l), texture filtering's (m)
// and the sky light's (n), each rendered for real with the mistake in place
// (render/Teaching.h, Camera::setProjectionOverride, a texture's "filter") beside the same
// scene done right.

#include <string>
#include <vector>

#include "figures/Font.h"
#include "io/Image.h"
#include "render/Renderer.h"
#include "scene/Scene.h"

namespace shadelab::figures {

enum class PanelRole { Mistake, Fix, Reference };

struct PitfallPanel {
    PanelRole role;
    std::string label; // what this panel does, e.g. "glEnable(GL_DEPTH_TEST)"
    io::Image image;   // the raw render, before labelling
};

struct PitfallFigure {
    char letter;         // 'a' .. 'n', as in the issues and the lecture notes
    std::string slug;    // file name stem, e.g. "a-no-depth-test"
    std::string title;   // e.g. "(a) The depth test is off"
    std::string caption; // one line for index.html and under the figure
    std::vector<PitfallPanel> panels;
    io::Image figure; // panels side by side, labelled
};

inline constexpr scene::ImageSize defaultPanelSize{300, 210};

// Renders all fourteen, (a) to (n), with `samples` MSAA samples per pixel. The renderer's teaching
// mistakes are back to none afterwards, also when a render throws.
std::vector<PitfallFigure> renderPitfalls(render::Renderer& renderer, const Font& font,
                                          scene::ImageSize panelSize = defaultPanelSize,
                                          int samples = 4);

// The panels side by side under the title, each labelled with its role, the caption below.
io::Image composePitfall(const PitfallFigure& pitfall, const Font& font);

} // namespace shadelab::figures
