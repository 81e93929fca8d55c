// SPDX-License-Identifier: MIT
#include "figures/ShadowPitfalls.h"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>

#include "figures/PitfallScenes.h"

namespace shadelab::figures {
namespace {

// The scene is scenes/pitfalls/low-sun.json: a low sun over a floor with a sphere resting
// on it, a floating one and a post, for shadows near contact (peter-panning), long edges
// (aliasing, PCF) and a lit floor (acne).

enum class Show { Frame, Difference };

struct ShadowPanel {
    PanelRole role;
    std::string label;
    render::ShadowTuning tuning{};
    scene::ShadowMaps maps{};
    Show show = Show::Frame;
};

struct ShadowPitfall {
    char letter;
    std::string slug, title, caption;
    std::vector<ShadowPanel> panels;
};

render::ShadowTuning withBias(const render::ShadowBias& bias) {
    render::ShadowTuning tuning;
    tuning.directional = bias;
    return tuning;
}

render::ShadowTuning unsnapped(bool snap) {
    render::ShadowTuning tuning;
    tuning.snapToTexels = snap;
    return tuning;
}

const std::vector<ShadowPitfall>& shadowPitfalls() {
    using scene::ShadowFilter;
    static const std::vector<ShadowPitfall> specs{
        {'h',
         "h-shadow-acne",
         "(h) Shadow acne: no bias",
         "A surface compares its own depth with the map's, sampled a little beside it: without "
         "a bias half the comparisons fail and the lit floor shows stripes of false shadow. A "
         "slope-scaled depth bias and a normal offset of a texel or two remove them.",
         {{PanelRole::Mistake, "no bias", withBias({0.0f, 0.0f, 0.0f})},
          {PanelRole::Fix, "slope-scaled + normal offset"}}},
        {'i',
         "i-peter-panning",
         "(i) Peter-panning: too much bias",
         "A bias many times too large pushes every shadow away from its caster: light leaks "
         "under the sphere that rests on the floor, which seems to float. The bias must be the "
         "least that removes the acne.",
         {{PanelRole::Mistake, "constant depth bias 3e5 units", withBias({1.5f, 1.5f, 300000.0f})},
          {PanelRole::Fix, "slope-scaled + normal offset"}}},
        {'j',
         "j-map-resolution",
         "(j) A 128\u00b2 shadow map beside a 2048\u00b2 one",
         "The map's texels are the shadow's pixels: at 128\u00b2 over the same window each "
         "covers 16\u00d7 the floor of a 2048\u00b2 texel, and edges turn to blocks.",
         {{PanelRole::Mistake, "128 x 128, hard", {}, {128, ShadowFilter::Hard, 0.0f}},
          {PanelRole::Fix, "2048 x 2048, hard", {}, {2048, ShadowFilter::Hard, 0.0f}}}},
        {'k',
         "k-hard-versus-pcf",
         "(k) Hard shadow-map edges beside PCF",
         "One comparison per pixel gives a staircase of map texels (here a 512\u00b2 map); "
         "percentage-closer filtering averages a grid of comparisons over the radius and "
         "softens the edge by a few texels.",
         {{PanelRole::Mistake, "hard, 512 x 512", {}, {512, ShadowFilter::Hard, 0.0f}},
          {PanelRole::Fix, "PCF radius 2, 512 x 512", {}, {512, ShadowFilter::Pcf, 2.0f}}}},
        {'l',
         "l-shadow-swimming",
         "(l) The sun's map swimming without texel snapping",
         "The sun's map follows the view. Fitted for a camera moved by a fraction of a texel, an "
         "unsnapped map resamples the casters and shadow edges crawl (the difference of the two "
         "frames, \u00d732); snapped to whole texels, the frames are the same.",
         {{PanelRole::Mistake,
           "no snapping: frame difference x32",
           unsnapped(false),
           {},
           Show::Difference},
          {PanelRole::Fix, "snapped: frame difference x32", unsnapped(true), {}, Show::Difference},
          {PanelRole::Reference, "the frame"}}},
    };
    return specs;
}

// Restores the default tuning however the render ends.
class TuningInPlace {
public:
    TuningInPlace(render::Renderer& renderer, const render::ShadowTuning& tuning)
        : renderer_(renderer) {
        renderer_.shadowPass().setTuning(tuning);
    }
    ~TuningInPlace() { renderer_.shadowPass().setTuning({}); }
    TuningInPlace(const TuningInPlace&) = delete;
    TuningInPlace& operator=(const TuningInPlace&) = delete;

private:
    render::Renderer& renderer_;
};

io::Image renderFrame(render::Renderer& renderer, const ShadowPanel& panel,
                      const render::ShadowTuning& tuning, scene::ImageSize size, int samples) {
    const TuningInPlace inPlace(renderer, tuning);
    scene::Scene scene = pitfallScene("low-sun");
    scene.shadowMaps = panel.maps; // 128 too, which a scene file may not ask for
    return render::renderOffscreen(renderer, scene, size, 0.0, samples);
}

// |a - b| times 32, per channel: what moved between the frames.
io::Image difference(const io::Image& a, const io::Image& b) {
    io::Image out(a.width(), a.height());
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const io::Rgba p = a.at(x, y), q = b.at(x, y);
            const auto amplified = [](int u, int v) {
                return static_cast<std::uint8_t>(std::min(255, 32 * std::abs(u - v)));
            };
            out.set(x, y, {amplified(p.r, q.r), amplified(p.g, q.g), amplified(p.b, q.b), 255});
        }
    }
    return out;
}

io::Image renderShadowPanel(render::Renderer& renderer, const ShadowPanel& panel,
                            scene::ImageSize size, int samples) {
    if (panel.show == Show::Frame) {
        return renderFrame(renderer, panel, panel.tuning, size, samples);
    }
    // The second frame's map is fitted for a camera a third of a texel of the sun's map away.
    render::ShadowTuning moved = panel.tuning;
    moved.fittingShift = glm::vec3(0.011f, 0.0f, 0.007f);
    return difference(renderFrame(renderer, panel, panel.tuning, size, samples),
                      renderFrame(renderer, panel, moved, size, samples));
}

} // namespace

std::vector<PitfallFigure> renderShadowPitfalls(render::Renderer& renderer, const Font& font,
                                                scene::ImageSize panelSize, int samples) {
    std::vector<PitfallFigure> figures;
    for (const ShadowPitfall& spec : shadowPitfalls()) {
        PitfallFigure figure{spec.letter, spec.slug, spec.title, spec.caption, {}, {}};
        for (const ShadowPanel& panel : spec.panels) {
            figure.panels.push_back(
                {panel.role, panel.label, renderShadowPanel(renderer, panel, panelSize, samples)});
        }
        figure.figure = composePitfall(figure, font);
        figures.push_back(std::move(figure));
    }
    return figures;
}

} // namespace shadelab::figures
