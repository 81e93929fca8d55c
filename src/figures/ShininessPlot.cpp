// SPDX-License-Identifier: MIT
#include "figures/ShininessPlot.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "figures/PlotText.h"

namespace shadelab::figures {

namespace {
constexpr Color ink{30, 30, 30};
constexpr Color gridInk{225, 225, 225};
constexpr Color mutedInk{90, 90, 90};
} // namespace

Drawing shininessPlot(const std::vector<double>& exponents) {
    Drawing d;
    d.width = 760;
    d.height = 460;
    const double left = 70, top = 62, right = 590, bottom = 390;
    auto toX = [&](double degrees) { return left + (degrees + 90.0) / 180.0 * (right - left); };
    auto toY = [&](double value) { return bottom - value * (bottom - top); };

    d.add(Text{{d.width / 2.0, 30},
               "Phong\u2019s specular falloff: cos(\u03b8)^h for shininess h",
               18,
               ink,
               Anchor::Middle});

    // Grid and ticks first, so the curves lie on top of them.
    for (int degrees = -90; degrees <= 90; degrees += 30) {
        const double x = toX(degrees);
        d.add(Polyline{{{x, top}, {x, bottom}}, gridInk, 1});
        d.add(Polyline{{{x, bottom}, {x, bottom + 5}}, ink, 1});
        d.add(Text{{x, bottom + 21}, formatDegrees(degrees), 13, ink, Anchor::Middle});
    }
    for (int quarter = 0; quarter <= 4; ++quarter) {
        const double y = toY(quarter / 4.0);
        d.add(Polyline{{{left, y}, {right, y}}, gridInk, 1});
        d.add(Polyline{{{left - 5, y}, {left, y}}, ink, 1});
        d.add(Text{{left - 9, y + 4.5}, formatNumber(quarter / 4.0), 13, ink, Anchor::End});
    }
    d.add(Polyline{{{left, top}, {left, bottom}, {right, bottom}}, ink, 1.2});
    d.add(Text{{left, top - 12}, "cos(\u03b8)^h", 14, ink, Anchor::Start});
    d.add(Text{{(left + right) / 2, bottom + 45},
               "\u03b8: angle between the mirror direction R and the view direction V",
               14,
               ink,
               Anchor::Middle});

    const double legendX = right + 28;
    d.add(Text{{legendX, top + 4}, "shininess", 14, ink, Anchor::Start});
    for (std::size_t i = 0; i < exponents.size(); ++i) {
        const double h = exponents[i];
        Polyline curve{{}, curveColor(i), 2.0};
        for (int step = 0; step <= 360; ++step) {
            const double degrees = -90.0 + step * 0.5;
            // At +-90 degrees cos is 0 exactly; pow(0, 0) = 1 makes h = 0 the constant 1.
            const double c =
                std::abs(degrees) == 90.0 ? 0.0 : std::cos(degrees * std::numbers::pi / 180.0);
            curve.points.push_back({toX(degrees), toY(std::pow(std::max(c, 0.0), h))});
        }
        d.add(curve);
        const double y = top + 28 + static_cast<double>(i) * 24;
        d.add(Polyline{{{legendX, y - 4.5}, {legendX + 28, y - 4.5}}, curveColor(i), 2.5});
        d.add(Text{{legendX + 36, y}, "h = " + formatNumber(h), 13, ink, Anchor::Start});
    }
    d.add(Text{{legendX, bottom}, "larger h:", 12, mutedInk, Anchor::Start});
    d.add(Text{{legendX, bottom + 16}, "a narrower highlight", 12, mutedInk, Anchor::Start});
    return d;
}

} // namespace shadelab::figures
