// ContactSheet: images of one size in a labelled grid, a column per value of one parameter and
// a row per value of another ("shininess = 32" over each column, "specular = 0.5" left of each
// row), for figures such as exercise 2's row of shininess values.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"

namespace phonglab {

struct SheetLabels {
    std::vector<std::string> columns;  // one per column, never empty
    std::vector<std::string> rows;     // one per row; empty: one row and no row labels
    // More than 0 (and no rows): the columns' values laid in rows of at most this many cells,
    // each with its own label over it (the table's 24 materials as a 6 x 4 sheet).
    int wrap = 0;
};

class ContactSheet {
  public:
    ContactSheet(int cellWidth, int cellHeight, SheetLabels labels);

    int columns() const;
    int rows() const;
    // How many cells the sheet holds: columns * rows, less a wrapped sheet's empty places.
    int cellCount() const {
        return static_cast<int>(labels_.columns.size()) * (wrapped() ? 1 : rows());
    }
    int width() const;
    int height() const;
    // The top-left pixel of a cell in the sheet. A column is as wide as its widest label, so
    // that labels never run into each other; its cell sits in its middle.
    int cellX(int column) const {
        return left_ + column * (columnWidth_ + kGap) + (columnWidth_ - cellWidth_) / 2;
    }
    int cellY(int row) const { return top_ + row * (cellHeight_ + kGap + captionHeight_); }

    // The sheet with the labels and `cells` (row by row, each cellWidth x cellHeight; a wrapped
    // sheet's cells in its values' order).
    Image compose(const std::vector<Image>& cells) const;

    static constexpr int kGap = 4;                // between cells, and round the sheet
    static constexpr float kLabelPixels = 16.0f;  // the labels' line height
    static constexpr Rgba8 kPaper{255, 255, 255, 255};
    static constexpr Rgba8 kInk{20, 20, 20, 255};

  private:
    int cellWidth_, cellHeight_;
    SheetLabels labels_;
    int columnWidth_ = 0;    // the cell's width, or the widest column label's
    int left_ = 0;           // where the first column starts: after the row labels
    int top_ = 0;            // where the first row starts: under the column labels
    int captionHeight_ = 0;  // a wrapped sheet's label over each row of cells
    bool wrapped() const { return labels_.wrap > 0; }
};

}  // namespace phonglab
