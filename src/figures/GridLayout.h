// SPDX-License-Identifier: MIT
#pragma once
// Where everything goes in a labelled grid of equal cells (the compare figure): a title, a
// header of column labels, a column of row labels, and a caption strip under every cell.
//
//   margin | row labels | cell | gap | cell | ... | cell | margin
//
// Pure arithmetic, so tests can check the geometry without rendering anything.

namespace shadelab::figures {

struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
    bool operator==(const PixelRect&) const = default;
};

struct GridLayout {
    int rows = 1;
    int columns = 1;
    int cellWidth = 160;
    int cellHeight = 120;
    int rowLabelWidth = 120; // wide enough for the longest row label
    int margin = 12;
    int gap = 8; // between cells, across and down
    int titleHeight = 34;
    int headerHeight = 24;  // column labels
    int captionHeight = 18; // the strip under each cell that names it

    int width() const {
        return 2 * margin + rowLabelWidth + columns * cellWidth + (columns - 1) * gap;
    }
    int height() const {
        return 2 * margin + titleHeight + headerHeight + rows * (cellHeight + captionHeight) +
               (rows - 1) * gap;
    }

    PixelRect title() const { return {margin, margin, width() - 2 * margin, titleHeight}; }
    PixelRect columnLabel(int column) const {
        return {cell(0, column).x, margin + titleHeight, cellWidth, headerHeight};
    }
    PixelRect rowLabel(int row) const {
        return {margin, cell(row, 0).y, rowLabelWidth, cellHeight + captionHeight};
    }
    PixelRect cell(int row, int column) const {
        return {margin + rowLabelWidth + column * (cellWidth + gap),
                margin + titleHeight + headerHeight + row * (cellHeight + captionHeight + gap),
                cellWidth, cellHeight};
    }
    PixelRect caption(int row, int column) const {
        const PixelRect c = cell(row, column);
        return {c.x, c.y + cellHeight, cellWidth, captionHeight};
    }
};

} // namespace shadelab::figures
