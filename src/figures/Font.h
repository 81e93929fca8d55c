// SPDX-License-Identifier: MIT
#pragma once
// Text for figures: a TrueType font (stb_truetype) measured and drawn onto io::Image.
//
// The same Font measures text for the SVG back end, so labels are laid out identically in the
// SVG and the PNG of a figure.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "figures/Drawing.h"
#include "io/Image.h"

namespace shadelab::figures {

class FontError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Debian's fonts-dejavu-core installs it here; figures name "DejaVu Sans" in SVG too.
inline constexpr const char* defaultFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr const char* svgFontFamily = "DejaVu Sans, Verdana, sans-serif";

class Font {
public:
    // Throws FontError with the path and the package to install.
    explicit Font(const std::filesystem::path& file = defaultFontFile);
    ~Font();
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    // Advance width of `text` at em size `size` pixels.
    double width(std::string_view text, double size) const;
    // Distance from the baseline up to the top of the tallest glyphs, and down (positive).
    double ascent(double size) const;
    double descent(double size) const;

    // Draws `text` with its baseline at y, blending by coverage over what is there.
    void draw(io::Image& image, std::string_view text, double x, double y, double size, Color color,
              Anchor anchor = Anchor::Start) const;

    // Greedy word wrap to lines no wider than maxWidth (a single long word stays whole).
    std::vector<std::string> wrap(std::string_view text, double size, double maxWidth) const;

private:
    struct Data;
    std::unique_ptr<Data> data_;
};

// One UTF-8 string as code points; malformed bytes become U+FFFD.
std::vector<char32_t> decodeUtf8(std::string_view text);

} // namespace shadelab::figures
