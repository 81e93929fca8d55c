// SPDX-License-Identifier: MIT
#include "figures/LobePlot.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "figures/MaterialOptions.h"
#include "figures/PlotText.h"
#include "lighting/Registry.h"

namespace shadelab::figures {

namespace {
constexpr Color ink{30, 30, 30};
constexpr Color gridInk{222, 222, 222};
constexpr Color lightInk{200, 120, 0};
constexpr Color mutedInk{110, 110, 110};
constexpr double radians = std::numbers::pi / 180.0;

// The scale is set by the curves away from grazing: Ward's original form grows without bound
// as N.V -> 0, and a spike there would flatten every other curve to nothing.
constexpr double scaleLimitDegrees = 80.0;

// A direction in the plane spanned by N and `along`, `degrees` from N towards `along`.
glm::dvec3 inPlane(const glm::dvec3& N, const glm::dvec3& along, double degrees) {
    return std::cos(degrees * radians) * N + std::sin(degrees * radians) * along;
}

// The smallest of 1, 2, 2.5, 5 times a power of ten that splits `maximum` into at most 5 rings.
double ringStep(double maximum) {
    const double magnitude = std::pow(10.0, std::floor(std::log10(maximum / 5.0)));
    for (const double m : {1.0, 2.0, 2.5, 5.0}) {
        if (maximum / (m * magnitude) <= 5.0) {
            return m * magnitude;
        }
    }
    return 10.0 * magnitude;
}
} // namespace

double lobeSampleDegrees(int sample) {
    return -89.875 + 0.25 * sample;
}

std::vector<double> sampleLobe(lighting::ModelId model, const lighting::Material& material,
                               double incidenceDegrees, LobePlane plane) {
    const lighting::ModelInfo& info = lighting::model(model);
    lighting::Frame frame;
    frame.N = {0, 0, 1};
    frame.T = {1, 0, 0};
    frame.B = {0, 1, 0};
    const glm::dvec3 along = plane == LobePlane::Tangent ? frame.T : frame.B;
    // The light comes from the negative side, so the mirror direction is at +incidence.
    frame.L = inPlane(frame.N, along, -incidenceDegrees);
    lighting::Material m = material;
    m.model = model;
    std::vector<double> radiance;
    radiance.reserve(lobeSamples);
    for (int i = 0; i < lobeSamples; ++i) {
        frame.V = inPlane(frame.N, along, lobeSampleDegrees(i));
        const glm::dvec3 c = info.reflect(m, frame);
        const double y = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
        radiance.push_back(std::isfinite(y) ? std::max(y, 0.0) : 0.0);
    }
    return radiance;
}

Drawing lobePlot(const LobeRequest& request, const Font& font) {
    bool anisotropic = false;
    for (const lighting::ModelId id : request.models) {
        anisotropic = anisotropic || lighting::model(id).needsTangents;
    }
    std::vector<LobePlane> planes{LobePlane::Tangent};
    if (anisotropic) {
        planes.push_back(LobePlane::Bitangent);
    }

    // All curves share one radial scale, so models and planes compare at a glance.
    std::vector<std::vector<std::vector<double>>> curves; // [plane][model][sample]
    double maximum = 0.0;
    for (const LobePlane plane : planes) {
        auto& perModel = curves.emplace_back();
        for (const lighting::ModelId id : request.models) {
            perModel.push_back(sampleLobe(id, request.material, request.incidenceDegrees, plane));
            for (int s = 0; s < lobeSamples; ++s) {
                if (std::abs(lobeSampleDegrees(s)) <= scaleLimitDegrees) {
                    maximum = std::max(maximum, perModel.back()[static_cast<std::size_t>(s)]);
                }
            }
        }
    }
    if (maximum <= 0.0) {
        maximum = 1.0; // everything black: still draw the axes
    }
    const double step = ringStep(maximum);
    const double outer = std::ceil(maximum / step - 1e-9) * step;
    // Models whose grazing values run past the outer ring are drawn clipped to it, and say so.
    std::vector<bool> clipped(request.models.size(), false);
    for (const auto& perModel : curves) {
        for (std::size_t m = 0; m < perModel.size(); ++m) {
            clipped[m] = clipped[m] ||
                         *std::max_element(perModel[m].begin(), perModel[m].end()) > outer * 1.0001;
        }
    }

    const double radius = 210, sideMargin = 64, panelWidth = 2 * radius + 2 * sideMargin;
    const double panelTop = 96; // above: the title, the subtitle and the panel title
    const double originY = panelTop + 40 + radius;

    // The legend runs in rows under the panels; each entry is as wide as its text.
    std::vector<std::string> entries;
    for (const lighting::ModelId id : request.models) {
        const std::string params = describeParameters(id, request.material);
        entries.push_back(std::string(lighting::model(id).name) +
                          (params.empty() ? "" : " (" + params + ")") +
                          (clipped[entries.size()] ? ", clipped at the rim near grazing" : ""));
    }
    Drawing d;
    // One panel alone is too narrow for the title; it is centred in a wider figure then.
    const double content = panelWidth * static_cast<double>(planes.size());
    d.width = static_cast<int>(std::max(content, 780.0));
    const double offsetX = (d.width - content) / 2;
    const double legendTop = originY + 58, entryGap = 26, rowHeight = 22;
    double legendX = 24, legendY = legendTop;
    std::vector<Point> entryAt;
    for (const std::string& entry : entries) {
        const double width = 34 + font.width(entry, 13);
        if (legendX > 24 && legendX + width > d.width - 24) {
            legendX = 24;
            legendY += rowHeight;
        }
        entryAt.push_back({legendX, legendY});
        legendX += width + entryGap;
    }
    d.height = static_cast<int>(legendY + 20);

    d.add(Text{{d.width / 2.0, 30},
               "Reflected light c(L) in the plane of incidence, L at " +
                   formatDegrees(request.incidenceDegrees) + " from N",
               18,
               ink,
               Anchor::Middle});
    d.add(Text{{d.width / 2.0, 54},
               "radius: luminance of c(L) towards V, one scale for every curve; rd " +
                   describeColour(request.material.rd) + ", rs " +
                   describeColour(request.material.rs),
               13,
               mutedInk,
               Anchor::Middle});

    for (std::size_t p = 0; p < planes.size(); ++p) {
        const double cx = offsetX + panelWidth * static_cast<double>(p) + panelWidth / 2;
        auto at = [&](double degrees, double r) {
            return Point{cx + r * std::sin(degrees * radians),
                         originY - r * std::cos(degrees * radians)};
        };
        const char* title = !anisotropic ? "plane of incidence"
                            : planes[p] == LobePlane::Tangent
                                ? "plane of N and T (tangent direction)"
                                : "plane of N and B (bitangent direction)";
        d.add(Text{{cx, panelTop}, title, 15, ink, Anchor::Middle});

        // Rings with their values along the right-hand surface line.
        for (double value = step; value <= outer + 1e-9; value += step) {
            Polyline ring{{}, gridInk, 1};
            for (int a = -90; a <= 90; a += 2) {
                ring.points.push_back(at(a, radius * value / outer));
            }
            d.add(ring);
            d.add(Text{{cx + radius * value / outer, originY + 19},
                       formatNumber(value),
                       12,
                       mutedInk,
                       Anchor::Middle});
        }
        for (int a = -60; a <= 60; a += 30) {
            d.add(Polyline{{at(0, 0), at(a, radius)}, gridInk, 1});
        }
        for (int a = -90; a <= 90; a += 30) {
            const Point label = at(a, radius + 12);
            d.add(Text{{label.x, label.y + (a == 0 ? -2 : 4)},
                       formatDegrees(a),
                       12,
                       mutedInk,
                       a < 0   ? Anchor::End
                       : a > 0 ? Anchor::Start
                               : Anchor::Middle});
        }
        // The surface, the normal, the light and the mirror direction.
        d.add(Polyline{{{cx - radius - 8, originY}, {cx + radius + 8, originY}}, ink, 1.5});
        for (double x = cx - radius + 6; x <= cx + radius + 6; x += 12) {
            d.add(Polyline{{{x, originY + 1}, {x - 6, originY + 7}}, mutedInk, 1}); // hatching
        }
        for (const Polyline& dash :
             dashed(Polyline{{at(0, 0), at(0, radius)}, mutedInk, 1.2}, 5, 4)) {
            d.add(dash);
        }
        d.add(Text{{cx + 6, originY - radius + 14}, "N", 13, mutedInk, Anchor::Start});
        const double i = request.incidenceDegrees;
        d.add(Polyline{{at(-i, radius), at(-i, 0)}, lightInk, 2});
        // An arrow head at P: the light travels towards the surface.
        d.add(Polyline{{at(-i - 5, 20), at(-i, 0), at(-i + 5, 20)}, lightInk, 2});
        const Point lLabel = at(-i, radius * 0.82);
        d.add(Text{{lLabel.x - 8, lLabel.y}, "L", 15, lightInk, Anchor::End});
        for (const Polyline& dash :
             dashed(Polyline{{at(0, 0), at(i, radius)}, lightInk, 1.2}, 6, 5)) {
            d.add(dash);
        }
        const Point rLabel = at(i, radius * 0.82);
        d.add(Text{{rLabel.x + 8, rLabel.y}, "R", 15, lightInk, Anchor::Start});

        for (std::size_t m = 0; m < request.models.size(); ++m) {
            Polyline curve{{}, curveColor(m), 2.2};
            const std::vector<double>& samples = curves[p][m];
            for (int s = 0; s < lobeSamples; ++s) {
                const double value = std::min(samples[static_cast<std::size_t>(s)], outer);
                curve.points.push_back(at(lobeSampleDegrees(s), radius * value / outer));
            }
            d.add(curve);
        }
    }

    for (std::size_t m = 0; m < entries.size(); ++m) {
        const Point e = entryAt[m];
        d.add(Polyline{{{e.x, e.y - 4.5}, {e.x + 26, e.y - 4.5}}, curveColor(m), 2.5});
        d.add(Text{{e.x + 34, e.y}, entries[m], 13, ink, Anchor::Start});
    }
    return d;
}

} // namespace shadelab::figures
