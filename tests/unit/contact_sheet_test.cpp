// The contact sheet's layout and labels, and the TrueType font under them.
#include "image/contact_sheet.h"

#include <gtest/gtest.h>

#include "image/font.h"

namespace phonglab {
namespace {

// Pixels in [x0, x1) x [y0, y1) that are not paper.
int inkIn(const Image& img, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) n += img.at(x, y) == ContactSheet::kPaper ? 0 : 1;
    }
    return n;
}

TEST(Font, WiderTextIsWiderAndDrawsAntialiasedInk) {
    const Font& f = Font::sans();
    EXPECT_EQ(f.width("", 16.0f), 0);
    EXPECT_GT(f.width("shininess = 256", 16.0f), f.width("shininess = 2", 16.0f));
    EXPECT_GT(f.width("W", 32.0f), f.width("W", 16.0f));
    EXPECT_GE(f.lineHeight(16.0f), 16);
    Image img(100, 30, {255, 255, 255, 255});
    f.draw(img, 2, 2, "Phong", {0, 0, 0, 255}, 16.0f);
    int black = 0, grey = 0;
    for (int y = 0; y < img.height(); ++y) {
        for (int x = 0; x < img.width(); ++x) {
            const int v = img.at(x, y).r;
            black += v < 40 ? 1 : 0;
            grey += v >= 40 && v < 215 ? 1 : 0;
        }
    }
    EXPECT_GT(black, 30);  // the strokes
    EXPECT_GT(grey, 10);   // their edges: coverage, not a bitmap font
    // Nothing right of the text's width.
    for (int y = 0; y < img.height(); ++y) {
        for (int x = 2 + f.width("Phong", 16.0f) + 1; x < img.width(); ++x) {
            EXPECT_EQ(img.at(x, y).r, 255) << x << "," << y;
        }
    }
}

TEST(Font, AFileThatIsNoFontIsAnErrorNamingIt) {
    try {
        Font f("/nonexistent/font.ttf");
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos);
    }
    EXPECT_THROW(Font(PHONGLAB_SOURCE_DIR "/README.md"), std::runtime_error);
}

TEST(ContactSheet, CellsSitInAGridUnderTheirLabels) {
    const ContactSheet sheet(60, 30, {{"a = 1", "a = 2", "a = 3"}, {"b = 10", "b = 20"}});
    ASSERT_EQ(sheet.columns(), 3);
    ASSERT_EQ(sheet.rows(), 2);
    std::vector<Image> cells;
    for (int i = 0; i < 6; ++i) {
        cells.emplace_back(60, 30, Rgba8{static_cast<std::uint8_t>(10 * i), 100, 200, 255});
    }
    const Image img = sheet.compose(cells);
    EXPECT_EQ(img.width(), sheet.cellX(2) + 60 + ContactSheet::kGap);
    EXPECT_EQ(img.height(), sheet.cellY(1) + 30 + ContactSheet::kGap);
    EXPECT_EQ(sheet.cellX(1) - sheet.cellX(0), 60 + ContactSheet::kGap);
    for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 3; ++c) {
            const Rgba8 want = cells[static_cast<std::size_t>(r * 3 + c)].at(0, 0);
            for (int y = 0; y < 30; ++y) {
                for (int x = 0; x < 60; ++x) {
                    ASSERT_EQ(img.at(sheet.cellX(c) + x, sheet.cellY(r) + y), want) << r << c;
                }
            }
        }
    }
    // Each column has its label above it, each row its label left of it, and the labels
    // differ where their text does.
    for (int c = 0; c < 3; ++c) {
        EXPECT_GT(inkIn(img, sheet.cellX(c), 0, sheet.cellX(c) + 60, sheet.cellY(0)), 20) << c;
    }
    for (int r = 0; r < 2; ++r) {
        EXPECT_GT(inkIn(img, 0, sheet.cellY(r), sheet.cellX(0), sheet.cellY(r) + 30), 20) << r;
    }
    auto band = [&](int c) {
        std::vector<Rgba8> px;
        for (int y = 0; y < sheet.cellY(0); ++y) {
            for (int x = 0; x < 60; ++x) px.push_back(img.at(sheet.cellX(c) + x, y));
        }
        return px;
    };
    EXPECT_NE(band(0), band(1));
    // The gaps between cells stay paper.
    EXPECT_EQ(inkIn(img, sheet.cellX(0) + 60, sheet.cellY(0), sheet.cellX(1), img.height()), 0);
}

TEST(ContactSheet, LabelsWiderThanTheirCellsWidenTheColumnsAndNeverOverlap) {
    const std::vector<std::string> labels = {"shininess = 2", "shininess = 256",
                                             "shininess = 1024"};
    const ContactSheet sheet(24, 24, {labels, {}});
    const Font& f = Font::sans();
    for (int c = 0; c + 1 < 3; ++c) {
        // The right end of this column's label is left of the next one's start.
        const int end =
            sheet.cellX(c) + 12 + f.width(labels[static_cast<std::size_t>(c)], 16.0f) / 2;
        const int next =
            sheet.cellX(c + 1) + 12 - f.width(labels[static_cast<std::size_t>(c + 1)], 16.0f) / 2;
        EXPECT_LT(end, next) << c;
    }
    const Image img = sheet.compose(std::vector<Image>(3, Image(24, 24, {0, 0, 0, 255})));
    // The last label is inside the sheet: the column right of it is paper.
    for (int y = 0; y < sheet.cellY(0); ++y)
        EXPECT_EQ(img.at(img.width() - 1, y), ContactSheet::kPaper);
}

TEST(ContactSheet, OneAxisHasOneRowAndNoRowLabels) {
    const ContactSheet sheet(60, 10, {{"x = 1", "x = 2"}, {}});
    EXPECT_EQ(sheet.rows(), 1);
    EXPECT_EQ(sheet.cellX(0), ContactSheet::kGap);
    EXPECT_THROW((void)sheet.compose({Image(60, 10)}), std::invalid_argument);
    EXPECT_THROW((void)sheet.compose({Image(60, 10), Image(61, 10)}), std::invalid_argument);
}

}  // namespace
}  // namespace phonglab
