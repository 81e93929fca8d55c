#pragma once
// Paints a GridLayout: the cells' images, and every title, row, column and cell label.

#include <string>
#include <vector>

#include "figures/Font.h"
#include "figures/GridLayout.h"
#include "io/Image.h"

namespace shadelab::figures {

struct GridLabels {
    std::string title;
    std::vector<std::string> rows;
    std::vector<std::string> columns;
    std::vector<std::string> captions; // row-major, one per cell
};

// The row-label width that fits the longest of `rows` at the sheet's row-label size.
int rowLabelWidthFor(const std::vector<std::string>& rows, const Font& font);

// `cells` are row-major and each exactly cellWidth x cellHeight.
io::Image composeContactSheet(const GridLayout& layout, const std::vector<io::Image>& cells,
                              const GridLabels& labels, const Font& font);

// Draws `text` centred in `box`, shrinking the size (to no less than 8 px) until it fits.
void drawFittedText(io::Image& image, const Font& font, const std::string& text,
                    const PixelRect& box, double size, Color color);

} // namespace shadelab::figures
