// SPDX-License-Identifier: MIT
#include "figures/ContactSheet.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "figures/Raster.h"

namespace shadelab::figures {

namespace {
constexpr double rowLabelSize = 15;
constexpr int classicCellHeight = 180; // the cell height the classic text sizes were set for
constexpr int rowLabelPadding = 14;
// About 0.72 em of DejaVu Sans is what the eye reads as the text's height (capitals and
// x-height), so half of it below the box's middle centres the text by eye.
constexpr double opticalHalfHeight = 0.36;
} // namespace

SheetStyle sheetStyle(Theme theme, double textScale) {
    SheetStyle style;
    if (theme == Theme::Light) {
        style.captionPaper = {244, 244, 244};
    }
    style.textScale = textScale;
    return style;
}

bool themeOverridesBackground(Theme theme) {
    return theme == Theme::Light;
}

double textScaleFor(int cellHeight) {
    return std::max(1.0, static_cast<double>(cellHeight) / classicCellHeight);
}

void scaleLabelStrips(GridLayout& layout, double textScale) {
    const auto scaled = [textScale](int pixels) {
        return static_cast<int>(std::lround(pixels * textScale));
    };
    layout.margin = scaled(layout.margin);
    layout.gap = scaled(layout.gap);
    layout.titleHeight = scaled(layout.titleHeight);
    layout.headerHeight = scaled(layout.headerHeight);
    layout.captionHeight = scaled(layout.captionHeight);
}

int rowLabelWidthFor(const std::vector<std::string>& rows, const Font& font, double textScale) {
    double widest = 0.0;
    for (const std::string& row : rows) {
        widest = std::max(widest, font.width(row, rowLabelSize * textScale));
    }
    return static_cast<int>(std::ceil(widest + rowLabelPadding * textScale));
}

void drawFittedText(io::Image& image, const Font& font, const std::string& text,
                    const PixelRect& box, double size, Color color) {
    while (size > 8.0 && font.width(text, size) > box.width - 6) {
        size -= 0.5;
    }
    const double baseline = box.y + box.height / 2.0 + opticalHalfHeight * size;
    font.draw(image, text, box.x + box.width / 2.0, baseline, size, color, Anchor::Middle);
}

io::Image composeContactSheet(const GridLayout& layout, const std::vector<io::Image>& cells,
                              const GridLabels& labels, const Font& font, const SheetStyle& style) {
    const auto count = static_cast<std::size_t>(layout.rows * layout.columns);
    if (cells.size() != count || labels.captions.size() != count ||
        labels.rows.size() != static_cast<std::size_t>(layout.rows) ||
        labels.columns.size() != static_cast<std::size_t>(layout.columns)) {
        throw std::logic_error("composeContactSheet: cells and labels do not match the layout");
    }
    const double k = style.textScale;
    io::Image sheet(layout.width(), layout.height(), toRgba(style.paper));
    drawFittedText(sheet, font, labels.title, layout.title(), 17 * k, style.ink);
    for (int c = 0; c < layout.columns; ++c) {
        drawFittedText(sheet, font, labels.columns[static_cast<std::size_t>(c)],
                       layout.columnLabel(c), 15 * k, style.ink);
    }
    for (int r = 0; r < layout.rows; ++r) {
        const PixelRect box = layout.rowLabel(r);
        // Right-aligned against the cells, centred on the image part of the row.
        font.draw(sheet, labels.rows[static_cast<std::size_t>(r)],
                  box.x + box.width - rowLabelPadding * k / 2.0,
                  box.y + layout.cellHeight / 2.0 + opticalHalfHeight * rowLabelSize * k,
                  rowLabelSize * k, style.ink, Anchor::End);
        for (int c = 0; c < layout.columns; ++c) {
            const std::size_t i = static_cast<std::size_t>(r * layout.columns + c);
            const PixelRect cell = layout.cell(r, c);
            if (cells[i].width() != cell.width || cells[i].height() != cell.height) {
                throw std::logic_error("composeContactSheet: a cell image has the wrong size");
            }
            sheet.blit(cells[i], cell.x, cell.y);
            if (layout.captionHeight == 0) {
                continue;
            }
            const PixelRect caption = layout.caption(r, c);
            fillRect(sheet, caption.x, caption.y, caption.width, caption.height,
                     style.captionPaper);
            drawFittedText(sheet, font, labels.captions[i], caption, 11.5 * k, style.captionInk);
        }
    }
    return sheet;
}

} // namespace shadelab::figures
