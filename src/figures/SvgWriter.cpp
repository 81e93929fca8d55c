// SPDX-License-Identifier: MIT
#include "figures/SvgWriter.h"

#include <cstdio>

#include "figures/Font.h"

namespace shadelab::figures {

std::string escapeXml(std::string_view text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&#39;"; // valid in XML and in every HTML version, unlike &apos;
            break;
        default:
            out += c;
        }
    }
    return out;
}

static std::string hex(Color c) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c.r, c.g, c.b);
    return buffer;
}

// Two decimals are far below a pixel, and keep the files small and diffable.
static std::string num(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f", value);
    std::string s = buffer;
    while (s.back() == '0') {
        s.pop_back();
    }
    if (s.back() == '.') {
        s.pop_back();
    }
    return s == "-0" ? "0" : s;
}

std::string toSvg(const Drawing& drawing) {
    const std::string w = std::to_string(drawing.width), h = std::to_string(drawing.height);
    std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + w +
           "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
    svg += "<rect x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\" fill=\"" +
           hex(drawing.background) + "\"/>\n";
    for (const Element& element : drawing.elements) {
        if (const auto* rect = std::get_if<FilledRect>(&element)) {
            svg += "<rect x=\"" + num(rect->x) + "\" y=\"" + num(rect->y) + "\" width=\"" +
                   num(rect->width) + "\" height=\"" + num(rect->height) + "\" fill=\"" +
                   hex(rect->fill) + "\"/>\n";
        } else if (const auto* line = std::get_if<Polyline>(&element)) {
            svg += "<polyline fill=\"none\" stroke=\"" + hex(line->color) + "\" stroke-width=\"" +
                   num(line->width) +
                   "\" stroke-linejoin=\"round\" stroke-linecap=\"round\" points=\"";
            for (std::size_t i = 0; i < line->points.size(); ++i) {
                svg += (i ? " " : "") + num(line->points[i].x) + "," + num(line->points[i].y);
            }
            svg += "\"/>\n";
        } else if (const auto* text = std::get_if<Text>(&element)) {
            const char* anchor = text->anchor == Anchor::Start    ? "start"
                                 : text->anchor == Anchor::Middle ? "middle"
                                                                  : "end";
            svg += "<text x=\"" + num(text->at.x) + "\" y=\"" + num(text->at.y) +
                   "\" font-family=\"" + svgFontFamily + "\" font-size=\"" + num(text->size) +
                   "\" fill=\"" + hex(text->color) + "\" text-anchor=\"" + anchor + "\">" +
                   escapeXml(text->text) + "</text>\n";
        }
    }
    svg += "</svg>\n";
    return svg;
}

} // namespace shadelab::figures
