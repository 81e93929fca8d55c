// SPDX-License-Identifier: MIT
#pragma once
// A vector figure as plain data: rectangles, polylines and text, in pixel units with y down.
//
// Plots are built once as a Drawing and then written by two small back ends, SvgWriter and
// Raster, so the SVG and the PNG of a figure can never disagree about layout.

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace shadelab::figures {

struct Color {
    std::uint8_t r = 0, g = 0, b = 0;
    bool operator==(const Color&) const = default;
};

struct Point {
    double x = 0.0, y = 0.0;
};

struct FilledRect {
    double x = 0.0, y = 0.0, width = 0.0, height = 0.0;
    Color fill;
};

struct Polyline {
    std::vector<Point> points;
    Color color;
    double width = 1.5; // stroke width in pixels
};

enum class Anchor { Start, Middle, End };

struct Text {
    Point at;           // x per `anchor`; y is the baseline
    std::string text;   // UTF-8
    double size = 14.0; // em size in pixels, as SVG's font-size
    Color color;
    Anchor anchor = Anchor::Start;
};

using Element = std::variant<FilledRect, Polyline, Text>;

// Elements are painted in the order they were added.
struct Drawing {
    int width = 0;
    int height = 0;
    Color background{255, 255, 255};
    std::vector<Element> elements;

    void add(Element element) { elements.push_back(std::move(element)); }
};

// Splits a polyline into dashes of `dash` pixels separated by `gap` pixels. Dashing is done
// here rather than in the back ends so that both draw the same dashes.
std::vector<Polyline> dashed(const Polyline& line, double dash, double gap);

// Distinct colours for up to ten overlaid curves; index i wraps around.
Color curveColor(std::size_t index);

} // namespace shadelab::figures
