#include "figures/ContactSheet.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "figures/Raster.h"

namespace shadelab::figures {

namespace {
constexpr Color paper{255, 255, 255};
constexpr Color ink{25, 25, 25};
constexpr Color captionPaper{236, 236, 236};
constexpr Color captionInk{50, 50, 50};
constexpr double rowLabelSize = 15;
constexpr int rowLabelPadding = 14;
// About 0.72 em of DejaVu Sans is what the eye reads as the text's height (capitals and
// x-height), so half of it below the box's middle centres the text by eye.
constexpr double opticalHalfHeight = 0.36;
} // namespace

int rowLabelWidthFor(const std::vector<std::string>& rows, const Font& font) {
    double widest = 0.0;
    for (const std::string& row : rows) {
        widest = std::max(widest, font.width(row, rowLabelSize));
    }
    return static_cast<int>(std::ceil(widest)) + rowLabelPadding;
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
                              const GridLabels& labels, const Font& font) {
    const auto count = static_cast<std::size_t>(layout.rows * layout.columns);
    if (cells.size() != count || labels.captions.size() != count ||
        labels.rows.size() != static_cast<std::size_t>(layout.rows) ||
        labels.columns.size() != static_cast<std::size_t>(layout.columns)) {
        throw std::logic_error("composeContactSheet: cells and labels do not match the layout");
    }
    io::Image sheet(layout.width(), layout.height(), toRgba(paper));
    drawFittedText(sheet, font, labels.title, layout.title(), 17, ink);
    for (int c = 0; c < layout.columns; ++c) {
        drawFittedText(sheet, font, labels.columns[static_cast<std::size_t>(c)],
                       layout.columnLabel(c), 15, ink);
    }
    for (int r = 0; r < layout.rows; ++r) {
        const PixelRect box = layout.rowLabel(r);
        // Right-aligned against the cells, centred on the image part of the row.
        font.draw(sheet, labels.rows[static_cast<std::size_t>(r)],
                  box.x + box.width - rowLabelPadding / 2.0,
                  box.y + layout.cellHeight / 2.0 + opticalHalfHeight * rowLabelSize, rowLabelSize,
                  ink, Anchor::End);
        for (int c = 0; c < layout.columns; ++c) {
            const std::size_t i = static_cast<std::size_t>(r * layout.columns + c);
            const PixelRect cell = layout.cell(r, c);
            if (cells[i].width() != cell.width || cells[i].height() != cell.height) {
                throw std::logic_error("composeContactSheet: a cell image has the wrong size");
            }
            sheet.blit(cells[i], cell.x, cell.y);
            const PixelRect caption = layout.caption(r, c);
            fillRect(sheet, caption.x, caption.y, caption.width, caption.height, captionPaper);
            drawFittedText(sheet, font, labels.captions[i], caption, 11.5, captionInk);
        }
    }
    return sheet;
}

} // namespace shadelab::figures
