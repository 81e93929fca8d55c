// SPDX-License-Identifier: MIT
#pragma once
// Paints a GridLayout: the cells' images, and every title, row, column and cell label.

#include <string>
#include <vector>

#include "figures/Font.h"
#include "figures/GridLayout.h"
#include "io/Image.h"

namespace shadelab::figures {

// The sheet's colours and text size. The defaults are the classic figure: dark renders on white
// paper, text sized for cells about 180 pixels high.
struct SheetStyle {
    Color paper{255, 255, 255};
    Color ink{25, 25, 25};
    Color captionPaper{236, 236, 236};
    Color captionInk{50, 50, 50};
    double textScale = 1.0; // every text size and label strip grows by this factor
};

// --theme: dark keeps each scene's own (dark) background; light renders on white for white
// slides, with the caption strips a lighter grey.
enum class Theme { Dark, Light };
SheetStyle sheetStyle(Theme theme, double textScale);
// The background a theme gives the renders, or none to keep the scene's.
bool themeOverridesBackground(Theme theme);
inline constexpr float lightThemeBackground = 1.0f;

// Text grows with the cells, so a figure rendered large for a slide stays readable; it never
// shrinks below the classic size, which is already the smallest that reads well.
double textScaleFor(int cellHeight);

// Scales a layout's margins and label strips by `style.textScale`.
void scaleLabelStrips(GridLayout& layout, double textScale);

struct GridLabels {
    std::string title;
    std::vector<std::string> rows;
    std::vector<std::string> columns;
    std::vector<std::string> captions; // row-major, one per cell
};

// The row-label width that fits the longest of `rows` at the sheet's row-label size.
int rowLabelWidthFor(const std::vector<std::string>& rows, const Font& font,
                     double textScale = 1.0);

// `cells` are row-major and each exactly cellWidth x cellHeight. A layout whose captionHeight
// is 0 has no caption strips, and its captions are ignored.
io::Image composeContactSheet(const GridLayout& layout, const std::vector<io::Image>& cells,
                              const GridLabels& labels, const Font& font,
                              const SheetStyle& style = {});

// Draws `text` centred in `box`, shrinking the size (to no less than 8 px) until it fits.
void drawFittedText(io::Image& image, const Font& font, const std::string& text,
                    const PixelRect& box, double size, Color color);

} // namespace shadelab::figures
