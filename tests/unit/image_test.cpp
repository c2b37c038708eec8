// Images: PNG round trip, row order, atomic writes that leave nothing behind on failure.
#include <filesystem>

#include <gtest/gtest.h>

#include "support/test_folder.h"

#include "image/atomic_file.h"
#include "image/image_compare.h"
#include "image/png_io.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
    return test::freshTestFolder("image-" + name);
}

TEST(Image, PngRoundTripKeepsEveryPixelAndTheRowOrder) {
    Image img(7, 5);
    for (int y = 0; y < 5; ++y) {
        for (int x = 0; x < 7; ++x) {
            img.at(x, y) = {static_cast<std::uint8_t>(x * 30), static_cast<std::uint8_t>(y * 50),
                            static_cast<std::uint8_t>(x + y), 255};
        }
    }
    const fs::path dir = freshDir("roundtrip");
    writePng(dir / "a.png", img);
    const Image back = readPng(dir / "a.png");
    ASSERT_EQ(back.width(), 7);
    ASSERT_EQ(back.height(), 5);
    EXPECT_EQ(compareImages(img, back).maxDiff, 0);
    EXPECT_EQ(back.at(0, 4).g, 200);  // row 4 is the bottom row
    // Only the PNG is left in the folder: the temporary file was renamed.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(Image, FlipRowsSwapsTopAndBottom) {
    Image img(2, 3);
    img.at(1, 0) = {9, 9, 9, 255};
    img.flipRows();
    EXPECT_EQ(img.at(1, 2).r, 9);
    EXPECT_EQ(img.at(1, 0).r, 0);
}

TEST(Image, WritingIntoAMissingFolderFailsAndLeavesNothing) {
    const fs::path dir = freshDir("missing");
    EXPECT_THROW(writePng(dir / "nope" / "a.png", Image(2, 2)), std::runtime_error);
    EXPECT_FALSE(fs::exists(dir / "nope"));
    EXPECT_NE(whyOutputFolderUnusable(dir / "nope" / "a.png"), "");
    EXPECT_EQ(whyOutputFolderUnusable(dir / "a.png"), "");
    EXPECT_NE(whyOutputFolderUnusable(dir), "") << "a folder is not a file name";
}

TEST(Image, ReplacingAFileIsAtomic) {
    const fs::path dir = freshDir("replace");
    writePng(dir / "a.png", Image(4, 4, {255, 0, 0, 255}));
    writePng(dir / "a.png", Image(4, 4, {0, 255, 0, 255}));
    EXPECT_EQ(readPng(dir / "a.png").at(0, 0).g, 255);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(ImageCompare, MaskedStatisticsAndDifferenceImage) {
    Image a(3, 1, {10, 10, 10, 255});
    Image b = a;
    b.at(0, 0).r = 20;  // masked out below
    b.at(2, 0).g = 13;
    const std::vector<bool> mask = {false, true, true};
    const ImageDifference d = compareImages(a, b, mask);
    EXPECT_EQ(d.pixels, 2u);
    EXPECT_EQ(d.maxDiff, 3);
    EXPECT_EQ(d.worstX, 2);
    EXPECT_DOUBLE_EQ(d.meanDiff[1], 1.5);
    EXPECT_DOUBLE_EQ(d.meanDiff[0], 0.0);
    EXPECT_EQ(compareImages(a, b).maxDiff, 10);
    const Image diff = differenceImage(a, b, mask, 16);
    EXPECT_EQ(diff.at(2, 0).g, 48);
    EXPECT_EQ(diff.at(0, 0).b, 40);  // not compared: dark blue
}

}  // namespace
}  // namespace phonglab
