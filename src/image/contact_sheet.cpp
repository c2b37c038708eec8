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
    if (labels_.wrap < 0 || (labels_.wrap > 0 && !labels_.rows.empty())) {
        throw std::invalid_argument("a wrapped contact sheet has one axis");
    }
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
    if (wrapped()) {
        // Each row has its labels over it: the first row's are where the column labels were.
        captionHeight_ = font.lineHeight(kLabelPixels) + kPad;
    }
}

int ContactSheet::columns() const {
    const int n = static_cast<int>(labels_.columns.size());
    return wrapped() ? std::min(n, labels_.wrap) : n;
}

int ContactSheet::rows() const {
    if (wrapped()) {
        const int n = static_cast<int>(labels_.columns.size());
        return (n + labels_.wrap - 1) / labels_.wrap;
    }
    return labels_.rows.empty() ? 1 : static_cast<int>(labels_.rows.size());
}

int ContactSheet::width() const {
    return left_ + columns() * (columnWidth_ + kGap);
}
int ContactSheet::height() const {
    return cellY(rows()) - captionHeight_;
}

Image ContactSheet::compose(const std::vector<Image>& cells) const {
    if (cells.size() != static_cast<std::size_t>(cellCount())) {
        throw std::invalid_argument("a contact sheet's cells do not fill its grid");
    }
    Image sheet(width(), height(), kPaper);
    const Font& font = Font::sans();
    const int lineHeight = font.lineHeight(kLabelPixels);
    for (std::size_t i = 0; i < labels_.columns.size(); ++i) {
        // Centred over the column; a label wider than its cell starts at the cell's left edge.
        const int c = static_cast<int>(i) % columns(), r = static_cast<int>(i) / columns();
        if (!wrapped() && r > 0) break;
        const std::string& label = labels_.columns[i];
        const int w = font.width(label, kLabelPixels);
        const int y = wrapped() ? cellY(r) - lineHeight - kPad : kGap;
        font.draw(sheet, cellX(c) + (cellWidth_ - w) / 2, y, label, kInk, kLabelPixels);
    }
    for (int r = 0; r < static_cast<int>(labels_.rows.size()); ++r) {
        font.draw(sheet, kGap, cellY(r) + (cellHeight_ - lineHeight) / 2,
                  labels_.rows[static_cast<std::size_t>(r)], kInk, kLabelPixels);
    }
    for (int r = 0; r < rows(); ++r) {
        for (int c = 0; c < columns() && r * columns() + c < cellCount(); ++c) {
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
