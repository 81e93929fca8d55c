// SPDX-License-Identifier: MIT
#include "figures/Raster.h"

#include <algorithm>
#include <cmath>

namespace shadelab::figures {

io::Rgba toRgba(Color color) {
    return {color.r, color.g, color.b, 255};
}

void fillRect(io::Image& image, int x, int y, int width, int height, Color color) {
    const int x0 = std::max(x, 0), y0 = std::max(y, 0);
    const int x1 = std::min(x + width, image.width()), y1 = std::min(y + height, image.height());
    for (int py = y0; py < y1; ++py) {
        for (int px = x0; px < x1; ++px) {
            image.set(px, py, toRgba(color));
        }
    }
}

static double distanceToSegment(double px, double py, Point a, Point b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double lengthSquared = dx * dx + dy * dy;
    double t = lengthSquared > 0.0 ? ((px - a.x) * dx + (py - a.y) * dy) / lengthSquared : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(px - (a.x + t * dx), py - (a.y + t * dy));
}

void strokePolyline(io::Image& image, const Polyline& line) {
    if (line.points.empty()) {
        return;
    }
    const double reach = line.width / 2.0 + 1.0;
    double minX = line.points[0].x, maxX = minX, minY = line.points[0].y, maxY = minY;
    for (const Point& p : line.points) {
        minX = std::min(minX, p.x);
        maxX = std::max(maxX, p.x);
        minY = std::min(minY, p.y);
        maxY = std::max(maxY, p.y);
    }
    const int x0 = std::max(0, static_cast<int>(std::floor(minX - reach)));
    const int y0 = std::max(0, static_cast<int>(std::floor(minY - reach)));
    const int x1 = std::min(image.width() - 1, static_cast<int>(std::ceil(maxX + reach)));
    const int y1 = std::min(image.height() - 1, static_cast<int>(std::ceil(maxY + reach)));
    if (x1 < x0 || y1 < y0) {
        return;
    }
    const auto w = static_cast<std::size_t>(x1 - x0 + 1);
    auto index = [&](int x, int y) {
        return static_cast<std::size_t>(y - y0) * w + static_cast<std::size_t>(x - x0);
    };
    std::vector<float> coverage(w * static_cast<std::size_t>(y1 - y0 + 1), 0.0f);
    const std::size_t segments = line.points.size() == 1 ? 1 : line.points.size() - 1;
    for (std::size_t s = 0; s < segments; ++s) {
        const Point a = line.points[s];
        const Point b = line.points[std::min(s + 1, line.points.size() - 1)];
        const int sx0 = std::max(x0, static_cast<int>(std::floor(std::min(a.x, b.x) - reach)));
        const int sx1 = std::min(x1, static_cast<int>(std::ceil(std::max(a.x, b.x) + reach)));
        const int sy0 = std::max(y0, static_cast<int>(std::floor(std::min(a.y, b.y) - reach)));
        const int sy1 = std::min(y1, static_cast<int>(std::ceil(std::max(a.y, b.y) + reach)));
        for (int y = sy0; y <= sy1; ++y) {
            for (int x = sx0; x <= sx1; ++x) {
                // A pixel is covered by the part of its unit square within width/2 of the
                // centre line; 0.5 + width/2 - distance approximates that area well enough.
                const double d = distanceToSegment(x + 0.5, y + 0.5, a, b);
                const auto c = static_cast<float>(std::clamp(line.width / 2.0 + 0.5 - d, 0.0, 1.0));
                coverage[index(x, y)] = std::max(coverage[index(x, y)], c);
            }
        }
    }
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const float c = coverage[index(x, y)];
            if (c <= 0.0f) {
                continue;
            }
            const io::Rgba under = image.at(x, y);
            auto mix = [c](std::uint8_t a, std::uint8_t b) {
                return static_cast<std::uint8_t>(std::lround(a * (1.0f - c) + b * c));
            };
            image.set(x, y,
                      {mix(under.r, line.color.r), mix(under.g, line.color.g),
                       mix(under.b, line.color.b), under.a});
        }
    }
}

io::Image rasterise(const Drawing& drawing, const Font& font) {
    io::Image image(drawing.width, drawing.height, toRgba(drawing.background));
    for (const Element& element : drawing.elements) {
        if (const auto* rect = std::get_if<FilledRect>(&element)) {
            fillRect(image, static_cast<int>(std::lround(rect->x)),
                     static_cast<int>(std::lround(rect->y)),
                     static_cast<int>(std::lround(rect->width)),
                     static_cast<int>(std::lround(rect->height)), rect->fill);
        } else if (const auto* line = std::get_if<Polyline>(&element)) {
            strokePolyline(image, *line);
        } else if (const auto* text = std::get_if<Text>(&element)) {
            font.draw(image, text->text, text->at.x, text->at.y, text->size, text->color,
                      text->anchor);
        }
    }
    return image;
}

} // namespace shadelab::figures
