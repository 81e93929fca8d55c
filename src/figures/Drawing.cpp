// SPDX-License-Identifier: MIT
#include "figures/Drawing.h"

#include <array>
#include <cmath>

namespace shadelab::figures {

std::vector<Polyline> dashed(const Polyline& line, double dash, double gap) {
    std::vector<Polyline> dashes;
    Polyline current{{}, line.color, line.width};
    if (line.points.empty()) {
        return dashes;
    }
    current.points.push_back(line.points.front());
    bool drawing = true;
    double left = dash; // length still to go in the current dash or gap
    for (std::size_t i = 1; i < line.points.size(); ++i) {
        Point a = line.points[i - 1];
        const Point b = line.points[i];
        double length = std::hypot(b.x - a.x, b.y - a.y);
        while (length > left) {
            const double t = left / length;
            const Point cut{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
            if (drawing) {
                current.points.push_back(cut);
                dashes.push_back(current);
                current.points.clear();
            } else {
                current.points.assign(1, cut); // where the next dash starts
            }
            length -= left;
            a = cut;
            drawing = !drawing;
            left = drawing ? dash : gap;
        }
        left -= length;
        if (drawing) {
            current.points.push_back(b);
        }
    }
    if (drawing && current.points.size() >= 2) {
        dashes.push_back(current);
    }
    return dashes;
}

Color curveColor(std::size_t index) {
    // Ten hues that stay distinguishable on white.
    static constexpr std::array<Color, 10> palette{{{31, 119, 180},
                                                    {255, 127, 14},
                                                    {44, 160, 44},
                                                    {214, 39, 40},
                                                    {148, 103, 189},
                                                    {140, 86, 75},
                                                    {227, 119, 194},
                                                    {80, 80, 80},
                                                    {188, 189, 34},
                                                    {23, 190, 207}}};
    return palette[index % palette.size()];
}

} // namespace shadelab::figures
