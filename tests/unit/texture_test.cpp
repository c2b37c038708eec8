// Lighting maps on the CPU: reading PNG and JPEG files (every bad file named), the mip levels
// phonglab makes, and GL's filtering and level of detail as the reference samples them.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "image/builtin_maps.h"
#include "image/map_source.h"
#include "image/png_io.h"
#include "image/texture_file.h"
#include "image/texture_sampler.h"
#include "support/png_bytes.h"
#include "support/test_folder.h"
#include "util/regular_file.h"
#include "util/sanitizers.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
const fs::path kMaps = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/maps";

// The message a bad map is refused with ("" when it is taken).
std::string mapRefusal(const std::string& bytes) {
    try {
        (void)decodeTexture(bytes, "map.png");
    } catch (const InputFileError& e) {
        return e.what();
    }
    return "";
}

TEST(TextureFile, ReadsPngJpegGreyAndSixteenBitMaps) {
    Image img(3, 2, {10, 20, 30, 255});
    img.at(2, 1) = {200, 100, 50, 128};
    const Image back = decodeTexture(test::pngBytesOf(img), "map.png");
    EXPECT_EQ(back, img);  // odd widths, alpha, rows top first
    const Image one = decodeTexture(test::pngBytesOf(Image(1, 1, {7, 8, 9, 255})), "one.png");
    EXPECT_EQ(one.width(), 1);
    EXPECT_EQ(one.at(0, 0), (Rgba8{7, 8, 9, 255}));
    // A 16-bit grey PNG: converted to 8 bits, grey into each channel.
    const Image grey = readTextureFile(kMaps / "grey16.png");
    ASSERT_EQ(grey.width(), 4);
    ASSERT_EQ(grey.height(), 3);
    EXPECT_EQ(grey.at(0, 0).r, grey.at(0, 0).g);
    EXPECT_EQ(grey.at(0, 0).r, 0);
    EXPECT_EQ(grey.at(0, 2).r, 255);
    const Image jpeg = readTextureFile(kMaps / "orange.jpg");
    ASSERT_EQ(jpeg.width(), 8);
    EXPECT_NEAR(jpeg.at(4, 4).r, 200, 3);
    EXPECT_NEAR(jpeg.at(4, 4).g, 100, 3);
    EXPECT_NEAR(jpeg.at(4, 4).b, 50, 3);
    // The largest side is taken (a non-power-of-two width too).
    EXPECT_EQ(decodeTexture(test::pngBytesOf(Image(kMaxTextureSide, 1)), "wide.png").width(),
              kMaxTextureSide);
}

TEST(TextureFile, BadMapsAreNamedWithTheFile) {
    const std::string good = test::pngBytesOf(Image(16, 16, {1, 2, 3, 255}));
    EXPECT_NE(mapRefusal("").find("map.png: empty"), std::string::npos);
    EXPECT_NE(mapRefusal("GIF89a....").find("map.png: not a PNG or JPEG"), std::string::npos);
    EXPECT_NE(mapRefusal(good.substr(0, good.size() / 2)).find("map.png: cannot decode the PNG"),
              std::string::npos)
        << mapRefusal(good.substr(0, good.size() / 2));
    std::string corrupt = good;
    for (std::size_t i = 40; i < corrupt.size(); ++i) corrupt[i] = static_cast<char>(0x5a);
    EXPECT_NE(mapRefusal(corrupt).find("map.png: cannot decode"), std::string::npos);
    EXPECT_NE(mapRefusal(test::claimedPngHeader(100000, 100000))
                  .find("map.png: is 100000x100000; a map's sides "
                        "are 1 to 16384 pixels"),
              std::string::npos)
        << mapRefusal(test::claimedPngHeader(100000, 100000));
    EXPECT_NE(mapRefusal(test::claimedPngHeader(16384, 16385)).find("is 16384x16385"),
              std::string::npos);
    EXPECT_NE(mapRefusal(std::string("\xff\xd8\xff\xe0", 4)).find("map.png: cannot read its JPEG"),
              std::string::npos)
        << mapRefusal(std::string("\xff\xd8\xff\xe0", 4));
    // Files: not there, a folder.
    const fs::path dir = test::freshTestFolder("texture-file");
    try {
        (void)readTextureFile(dir / "none.png");
        ADD_FAILURE() << "a missing map was read";
    } catch (const InputFileError& e) {
        EXPECT_NE(std::string(e.what()).find("none.png"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)readTextureFile(dir), InputFileError);
}

// The largest map a file may be, 16384 a side, is read whole (one more is refused: above);
// about 10 s here, most of it the 1 GiB of RGBA.
TEST(TextureFile, ASixteenThousandSidedMapIsRead) {
#if defined(PHONGLAB_ASAN)
    // The release tests read it; under AddressSanitizer its 2 GiB of pixels take a minute of
    // the CI's budget and check nothing more.
    GTEST_SKIP() << "a 16384x16384 map is read in the release tests";
#endif
    const Image big = decodeTexture(test::storedGreyPng(16384), "big.png");
    ASSERT_EQ(big.width(), 16384);
    ASSERT_EQ(big.height(), 16384);
    EXPECT_EQ(big.at(0, 0), (Rgba8{0, 0, 0, 255}));
    EXPECT_EQ(big.at(16383, 16383), (Rgba8{255, 255, 255, 255}));
    EXPECT_EQ(decodeTexture(test::storedGreyPng(5), "small.png").at(1, 0),
              (Rgba8{255, 255, 255, 255}));
}

// The maps' sources: what text names one, and loadMap's keeping: a built-in made once, a file
// read again when it changes, a file that fails not kept (mended, it is read), a registered map
// before a file of the same name.
TEST(MapSource, NamesAreCheckedAndFilesReadAgainWhenTheyChange) {
    EXPECT_TRUE(isMapSource("builtin:crate"));
    EXPECT_TRUE(isMapSource("maps/wood.png"));
    EXPECT_FALSE(isMapSource("builtin:wood"));
    EXPECT_FALSE(isMapSource("none"));
    EXPECT_FALSE(isMapSource(""));
    EXPECT_EQ(loadMap("builtin:crate"), loadMap("builtin:crate"));  // made once

    const fs::path dir = test::freshTestFolder("map-source");
    const fs::path file = dir / "m.png";
    // Files of clearly different lengths: a change within the clock's tick keeps the time.
    auto patterned = [](int w, int h) {
        Image img(w, h);
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                img.at(x, y) = {static_cast<std::uint8_t>(x * 37 + y * 11),
                                static_cast<std::uint8_t>(x * 5 + y * 91), 7, 255};
            }
        }
        return img;
    };
    writePng(file, patterned(4, 4));
    const auto first = loadMap(file.string());
    EXPECT_EQ(loadMap(file.string()), first);  // unchanged: the same chain
    writePng(file, patterned(64, 16));         // another file: read again
    const auto second = loadMap(file.string());
    ASSERT_NE(second, first);
    EXPECT_EQ(second->level(0).width(), 64);
    EXPECT_EQ(mapReadProblem(file.string()), "");
    // Broken once read (a save half done): its last good read, and why.
    std::ofstream(file, std::ios::binary) << "not an image";
    EXPECT_EQ(loadMap(file.string()), second);
    EXPECT_NE(mapReadProblem(file.string()).find(file.string() + ": "), std::string::npos)
        << mapReadProblem(file.string());
    fs::remove(file);  // moved away: the same
    EXPECT_EQ(loadMap(file.string()), second);
    EXPECT_NE(mapReadProblem(file.string()), "");
    writePng(file, Image(2, 2, {70, 80, 90, 255}));  // mended: read
    EXPECT_EQ(loadMap(file.string())->level(0).at(0, 0), (Rgba8{70, 80, 90, 255}));
    EXPECT_EQ(mapReadProblem(file.string()), "");
    // A file never read that cannot be read is refused.
    EXPECT_THROW((void)loadMap((dir / "none.png").string()), InputFileError);
    std::ofstream(dir / "bad.png", std::ios::binary) << "not an image";
    EXPECT_THROW((void)loadMap((dir / "bad.png").string()), InputFileError);

    registerMap((dir / "given.png").string(), Image(3, 3, {1, 2, 3, 255}));
    EXPECT_EQ(loadMap((dir / "given.png").string())->level(0).width(), 3);  // no such file
}

// An edit that keeps the file's size and time is still seen: saved as editors save (a new file
// renamed over it: another inode), or in place within the time stamp's tick (read again once
// the tick has surely passed).
TEST(MapSource, AnEditOfTheSameSizeAndTimeIsReadAgain) {
    const fs::path dir = test::freshTestFolder("map-source-same");
    const fs::path file = dir / "m.png";
    writePng(file, Image(4, 4, {10, 20, 30, 255}));
    const auto written = fs::last_write_time(file);
    EXPECT_EQ(loadMap(file.string())->level(0).at(0, 0), (Rgba8{10, 20, 30, 255}));
    writePng(dir / "saving.png", Image(4, 4, {40, 50, 60, 255}));
    ASSERT_EQ(fs::file_size(dir / "saving.png"), fs::file_size(file));
    fs::last_write_time(dir / "saving.png", written);
    fs::rename(dir / "saving.png", file);
    EXPECT_EQ(loadMap(file.string())->level(0).at(0, 0), (Rgba8{40, 50, 60, 255}));
    // In place, the time set back: the change time may fall in the same tick as the read's.
    writePng(file, Image(4, 4, {70, 80, 90, 255}));
    fs::last_write_time(file, written);
    std::this_thread::sleep_for(std::chrono::milliseconds(2100));
    EXPECT_EQ(loadMap(file.string())->level(0).at(0, 0), (Rgba8{70, 80, 90, 255}));
}

// The maps kept are bounded: chains nobody holds are dropped past the budget, the least
// recently used first; a chain in use is kept whatever it costs (dropped, it would be read
// again each frame).
TEST(MapSource, ChainsNobodyHoldsAreDroppedPastTheBudget) {
    const fs::path dir = test::freshTestFolder("map-source-budget");
    std::vector<std::string> files;
    for (int i = 0; i < 3; ++i) {
        files.push_back((dir / ("m" + std::to_string(i) + ".png")).string());
        writePng(files.back(), Image(64, 64, {static_cast<std::uint8_t>(i), 0, 0, 255}));
    }
    const std::size_t chainBytes = MipChain(Image(64, 64)).bytes();
    EXPECT_EQ(chainBytes,
              std::size_t{4} * (64 * 64 + 32 * 32 + 16 * 16 + 8 * 8 + 4 * 4 + 2 * 2 + 1));
    const std::size_t was = keepMapBytes(chainBytes + chainBytes / 2);  // room for one
    std::weak_ptr<const MipChain> first = loadMap(files[0]);
    EXPECT_FALSE(first.expired());
    const std::shared_ptr<const MipChain> held = loadMap(files[1]);
    EXPECT_TRUE(first.expired());  // it and the new one do not fit: the loose one dropped
    std::weak_ptr<const MipChain> third = loadMap(files[2]);
    EXPECT_FALSE(third.expired());                         // the held one costs nothing more kept
    EXPECT_EQ(loadMap(files[1]), held);                    // held: kept, not read again
    EXPECT_EQ(loadMap(files[0])->level(0).at(0, 0).r, 0);  // dropped: read again
    EXPECT_TRUE(third.expired());                          // the least recently used loose one
    keepMapBytes(was);
}

// How much a sample hangs on the filter's weights: nothing on a flat map or under nearest, the
// texels' spread at a sharp edge.
TEST(TextureSampler, TheContrastIsTheBlendedTexelsSpread) {
    const MipChain flat(Image(8, 8, {100, 100, 100, 255}));
    EXPECT_EQ(sampleContrast(flat, TextureFilter::Linear, {0.3f, 0.3f}, {}), 0.0f);
    Image halves(8, 8, {0, 0, 0, 255});
    for (int y = 0; y < 8; ++y) {
        for (int x = 4; x < 8; ++x) halves.at(x, y) = {255, 255, 255, 255};
    }
    const MipChain edge(std::move(halves));
    // At the edge (u = 0.5) bilinear blends a black and a white texel; inside a half, none.
    EXPECT_FLOAT_EQ(sampleContrast(edge, TextureFilter::Linear, {0.5f, 0.5f}, {}), 1.0f);
    EXPECT_EQ(sampleContrast(edge, TextureFilter::Linear, {0.75f, 0.5f}, {}), 0.0f);
    EXPECT_EQ(sampleContrast(edge, TextureFilter::Nearest, {0.5f, 0.5f}, {}), 0.0f);
}

// Each level as llvmpipe's glGenerateMipmap makes it: a lerp of each pair by half, rounded in
// 8-bit steps (255 and 0 make 128, not the mean's 127.5 rounded either way).
TEST(MipChain, HalvesEachLevelDownToOneTexelAsMesasBlitDoes) {
    Image base(4, 2, {0, 0, 0, 255});
    base.at(0, 0) = {255, 0, 0, 255};
    base.at(1, 1) = {1, 0, 0, 255};
    const MipChain chain(base);
    ASSERT_EQ(chain.levelCount(), 3);  // 4x2, 2x1, 1x1
    EXPECT_EQ(chain.level(1).width(), 2);
    EXPECT_EQ(chain.level(1).height(), 1);
    // lerp(255, 0) = 255 - (255 * 128 - 128) / 256 = 128; lerp(0, 1) = 1 (0.5 rounds up);
    // lerp(128, 1) = 128 - (127 * 128 - 128) / 256 = 65.
    EXPECT_EQ(chain.level(1).at(0, 0).r, 65);
    EXPECT_EQ(chain.level(2).width(), 1);
    EXPECT_EQ(chain.level(2).height(), 1);
    // lerp(65, 0) = 65 - (65 * 128 - 128) / 256 = 33.
    EXPECT_EQ(chain.level(2).at(0, 0).r, 33);
}

// An odd side (LearnOpenGL's 500x500 specular map: 125 to 62) is sampled at each texel's centre
// scaled to the level below: 5 to 2 puts texel 0's centre 0.75 (192/256) of the way from texel 0
// to texel 1.
TEST(MipChain, AnOddSideIsSampledAtTheScaledCentre) {
    Image base(5, 2, {0, 0, 0, 255});
    base.at(0, 0) = {255, 0, 0, 255};
    base.at(1, 1) = {1, 0, 0, 255};
    const MipChain chain(base);
    ASSERT_EQ(chain.levelCount(), 3);  // 5x2, 2x1, 1x1
    EXPECT_EQ(chain.level(1).width(), 2);
    // Row 0: 255 - (255 * 192 - 128) / 256 = 64; row 1: (192 + 128) / 256 = 1; then
    // lerp(64, 1) = 64 - (63 * 128 - 128) / 256 = 33.
    EXPECT_EQ(chain.level(1).at(0, 0).r, 33);
    // Texel 1's centre at 3.25: texels 3 and 4 (both 0).
    EXPECT_EQ(chain.level(1).at(1, 0).r, 0);
}

TEST(TextureSampler, FiltersAndWrapsAsGlDoes) {
    Image img(4, 1, {0, 0, 0, 255});
    img.at(0, 0).r = 0;
    img.at(1, 0).r = 100;
    img.at(2, 0).r = 200;
    img.at(3, 0).r = 40;
    const MipChain chain(img);
    const UvDerivatives none;
    // Nearest: the texel the coordinate falls in, wrapped (1.3 is 0.3).
    EXPECT_FLOAT_EQ(sampleTexture(chain, TextureFilter::Nearest, {0.3f, 0.5f}, none).x,
                    100.0f / 255.0f);
    EXPECT_FLOAT_EQ(sampleTexture(chain, TextureFilter::Nearest, {1.3f, 0.5f}, none).x,
                    100.0f / 255.0f);
    // Bilinear: halfway between texel centres 1 and 2 (u = 0.5) is their mean; at u = 0 the
    // repeat blends the last texel with the first.
    EXPECT_NEAR(sampleTexture(chain, TextureFilter::Linear, {0.5f, 0.5f}, none).x, 150.0f / 255.0f,
                1e-6f);
    EXPECT_NEAR(sampleTexture(chain, TextureFilter::Linear, {0.0f, 0.5f}, none).x, 20.0f / 255.0f,
                1e-6f);
}

TEST(TextureSampler, TheLevelOfDetailIsLlvmpipesFastLog2OfTheQuadsLargestStep) {
    const MipChain chain(Image(64, 64, {255, 255, 255, 255}));
    // One texel per pixel: level 0; two: level 1; four: level 2 (exact at powers of two).
    EXPECT_FLOAT_EQ(levelOfDetail(chain, {{1.0f / 64.0f, 0.0f}, {0.0f, 1.0f / 64.0f}}), 0.0f);
    EXPECT_FLOAT_EQ(levelOfDetail(chain, {{2.0f / 64.0f, 0.0f}, {0.0f, 1.0f / 64.0f}}), 1.0f);
    EXPECT_FLOAT_EQ(levelOfDetail(chain, {{0.0f, 0.0f}, {0.0f, 4.0f / 64.0f}}), 2.0f);
    // Between them linear in rho squared: rho = sqrt(3) texels, rho^2 = 3 = 1.5 * 2^1, so
    // 0.5 * (0 + 1.5) = 0.75 where log2(sqrt(3)) is 0.79.
    EXPECT_FLOAT_EQ(levelOfDetail(chain, {{std::sqrt(3.0f) / 64.0f, 0.0f}, {0.0f, 0.0f}}), 0.75f);
    EXPECT_TRUE(std::isinf(levelOfDetail(chain, {})));
}

TEST(TextureSampler, TrilinearBlendsTheTwoLevelsAroundTheLevelOfDetail) {
    // Level 0 alternates 0 and 255 by column, so level 1 is grey 128 everywhere.
    Image img(8, 8);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            const std::uint8_t v = x % 2 == 0 ? 0 : 255;
            img.at(x, y) = {v, v, v, 255};
        }
    }
    const MipChain chain(img);
    const glm::vec2 atTexel0(0.5f / 8.0f, 0.5f / 8.0f);  // the centre of texel (0, 0)
    // Magnified: level 0's texel, 0.
    EXPECT_FLOAT_EQ(sampleTexture(chain, TextureFilter::Mipmap, atTexel0, {}).x, 0.0f);
    // rho = 2 texels: level 1 alone, 128.
    const UvDerivatives two{{2.0f / 8.0f, 0.0f}, {0.0f, 0.0f}};
    EXPECT_NEAR(sampleTexture(chain, TextureFilter::Mipmap, atTexel0, two).x, 128.0f / 255.0f,
                1e-6f);
    // rho^2 = 2 (lod 0.5): halfway between level 0's 0 and level 1's 128 at texel 0's centre.
    const UvDerivatives between{{std::sqrt(2.0f) / 8.0f, 0.0f}, {0.0f, 0.0f}};
    EXPECT_NEAR(sampleTexture(chain, TextureFilter::Mipmap, atTexel0, between).x, 64.0f / 255.0f,
                1e-6f);
}

// The built-in crate: its maps agree on where the steel is (bright in the specular map, dark
// in the emission map), the wood barely shines, every call gives the same texels.
TEST(BuiltinMaps, TheCratesMapsAgreeOnWhereTheSteelIs) {
    const auto crate = builtinMap("crate"), specular = builtinMap("crate-specular"),
               emission = builtinMap("crate-emission");
    ASSERT_TRUE(crate && specular && emission);
    EXPECT_EQ(crate->width(), 512);
    EXPECT_EQ(*builtinMap("crate"), *crate);
    EXPECT_FALSE(builtinMap("barrel").has_value());
    // The frame's corner (steel) and the middle of a plank (wood).
    const Rgba8 steel = specular->at(10, 200), wood = specular->at(150, 256);
    EXPECT_GT(steel.r, 150);
    EXPECT_LT(wood.r, 20);
    EXPECT_EQ(emission->at(10, 200), (Rgba8{0, 0, 0, 255}));
    // The wood is brown (red over green over blue); some of it glows.
    const Rgba8 brown = crate->at(150, 256);
    EXPECT_GT(brown.r, brown.g);
    EXPECT_GT(brown.g, brown.b);
    int glowing = 0;
    for (int y = 0; y < 512; y += 4) {
        for (int x = 0; x < 512; x += 4) glowing += emission->at(x, y).g > 100;
    }
    EXPECT_GT(glowing, 200);
    EXPECT_LT(glowing, 512 * 512 / 16 / 4);
}

}  // namespace
}  // namespace phonglab
