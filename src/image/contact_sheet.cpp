// Laying out and drawing a contact sheet.
#include "image/contact_sheet.h"

#include <algorithm>
#include <stdexcept>

#include "image/font.h"

namespace phonglab {

namespace {
constexpr int kPad = 6;  // between a label and its cells
}

ContactSheet::ContactSheet(int cellWidth, int cellHeight, SheetLabels labels)
    : cellWidth_(cellWidth), cellHeight_(cellHeight), labels_(std::move(labels)) {
    if (labels_.columns.empty()) throw std::invalid_argument("a contact sheet needs a column");
    const Font& font = Font::sans();
    int labelWidth = 0;
    for (const std::string& r : labels_.rows)
        labelWidth = std::max(labelWidth, font.width(r, kLabelPixels));
    left_ = kGap + (labels_.rows.empty() ? 0 : labelWidth + kPad);
    columnWidth_ = cellWidth_;
    for (const std::string& c : labels_.columns) {
        columnWidth_ = std::max(columnWidth_, font.width(c, kLabelPixels) + kPad);
    }
    top_ = kGap + font.lineHeight(kLabelPixels) + kPad;
}

int ContactSheet::width() const {
    return left_ + columns() * (columnWidth_ + kGap);
}
int ContactSheet::height() const {
    return cellY(rows());
}

Image ContactSheet::compose(const std::vector<Image>& cells) const {
    if (cells.size() != static_cast<std::size_t>(columns() * rows())) {
        throw std::invalid_argument("a contact sheet's cells do not fill its grid");
    }
    Image sheet(width(), height(), kPaper);
    const Font& font = Font::sans();
    const int lineHeight = font.lineHeight(kLabelPixels);
    for (int c = 0; c < columns(); ++c) {
        // Centred over the column; a label wider than its cell starts at the cell's left edge.
        const std::string& label = labels_.columns[static_cast<std::size_t>(c)];
        const int w = font.width(label, kLabelPixels);
        font.draw(sheet, cellX(c) + (cellWidth_ - w) / 2, kGap, label, kInk, kLabelPixels);
    }
    for (int r = 0; r < static_cast<int>(labels_.rows.size()); ++r) {
        font.draw(sheet, kGap, cellY(r) + (cellHeight_ - lineHeight) / 2,
                  labels_.rows[static_cast<std::size_t>(r)], kInk, kLabelPixels);
    }
    for (int r = 0; r < rows(); ++r) {
        for (int c = 0; c < columns(); ++c) {
            const Image& cell = cells[static_cast<std::size_t>(r * columns() + c)];
            if (cell.width() != cellWidth_ || cell.height() != cellHeight_) {
                throw std::invalid_argument("a contact sheet's cell has the wrong size");
            }
            for (int y = 0; y < cellHeight_; ++y) {
                for (int x = 0; x < cellWidth_; ++x)
                    sheet.at(cellX(c) + x, cellY(r) + y) = cell.at(x, y);
            }
        }
    }
    return sheet;
}

}  // namespace phonglab
