// Lighting maps on the CPU: reading PNG and JPEG files (every bad file named), the mip levels
// phonglab makes, and GL's filtering and level of detail as the reference samples them.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "image/builtin_maps.h"
#include "image/png_io.h"
#include "image/texture_file.h"
#include "image/texture_sampler.h"
#include "support/test_folder.h"
#include "util/regular_file.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
const fs::path kMaps = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/maps";

std::string pngBytesOf(const Image& img) {
    const std::vector<std::uint8_t> png = encodePng(img);
    return std::string(png.begin(), png.end());
}

// The message a bad map is refused with ("" when it is taken).
std::string mapRefusal(const std::string& bytes) {
    try {
        (void)decodeTexture(bytes, "map.png");
    } catch (const InputFileError& e) {
        return e.what();
    }
    return "";
}

// A PNG header (signature and IHDR) that claims a size, with no image data after it.
std::string claimedPngHeader(std::uint32_t w, std::uint32_t h) {
    std::string s = "\x89PNG\r\n\x1a\n";
    auto be32 = [&](std::uint32_t v) {
        for (int k = 3; k >= 0; --k) s += static_cast<char>((v >> (8 * k)) & 0xffu);
    };
    be32(13);
    s += "IHDR";
    be32(w);
    be32(h);
    s += std::string("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA
    be32(0);                                      // the CRC (stb does not check it)
    return s;
}

TEST(TextureFile, ReadsPngJpegGreyAndSixteenBitMaps) {
    Image img(3, 2, {10, 20, 30, 255});
    img.at(2, 1) = {200, 100, 50, 128};
    const Image back = decodeTexture(pngBytesOf(img), "map.png");
    EXPECT_EQ(back, img);  // odd widths, alpha, rows top first
    const Image one = decodeTexture(pngBytesOf(Image(1, 1, {7, 8, 9, 255})), "one.png");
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
    EXPECT_EQ(decodeTexture(pngBytesOf(Image(kMaxTextureSide, 1)), "wide.png").width(),
              kMaxTextureSide);
}

TEST(TextureFile, BadMapsAreNamedWithTheFile) {
    const std::string good = pngBytesOf(Image(16, 16, {1, 2, 3, 255}));
    EXPECT_NE(mapRefusal("").find("map.png: empty"), std::string::npos);
    EXPECT_NE(mapRefusal("GIF89a....").find("map.png: not a PNG or JPEG"), std::string::npos);
    EXPECT_NE(mapRefusal(good.substr(0, good.size() / 2)).find("map.png: cannot decode the PNG"),
              std::string::npos)
        << mapRefusal(good.substr(0, good.size() / 2));
    std::string corrupt = good;
    for (std::size_t i = 40; i < corrupt.size(); ++i) corrupt[i] = static_cast<char>(0x5a);
    EXPECT_NE(mapRefusal(corrupt).find("map.png: cannot decode"), std::string::npos);
    EXPECT_NE(mapRefusal(claimedPngHeader(100000, 100000))
                  .find("map.png: is 100000x100000; a map's sides "
                        "are 1 to 16384 pixels"),
              std::string::npos)
        << mapRefusal(claimedPngHeader(100000, 100000));
    EXPECT_NE(mapRefusal(claimedPngHeader(16384, 16385)).find("is 16384x16385"), std::string::npos);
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

// A PNG of `side` x `side` one-bit grey pixels, all white but the first row's first pixel
// black: its deflate stream in stored blocks, so that it is written in no time at any size.
std::string storedGreyPng(std::uint32_t side) {
    auto be32 = [](std::string& s, std::uint32_t v) {
        for (int k = 3; k >= 0; --k) s += static_cast<char>((v >> (8 * k)) & 0xffu);
    };
    std::uint32_t table[256];
    for (std::uint32_t n = 0; n < 256; ++n) {
        std::uint32_t c = n;
        for (int k = 0; k < 8; ++k) c = c & 1u ? 0xedb88320u ^ (c >> 1) : c >> 1;
        table[n] = c;
    }
    auto chunk = [&](std::string& out, const char* type, const std::string& data) {
        be32(out, static_cast<std::uint32_t>(data.size()));
        const std::string body = type + data;
        std::uint32_t crc = 0xffffffffu;
        for (const char ch : body)
            crc = table[(crc ^ static_cast<unsigned char>(ch)) & 0xffu] ^ (crc >> 8);
        out += body;
        be32(out, crc ^ 0xffffffffu);
    };
    std::string ihdr;
    be32(ihdr, side);
    be32(ihdr, side);
    ihdr += std::string("\x01\x00\x00\x00\x00", 5);  // 1 bit, grey
    const std::size_t row = 1 + (side + 7) / 8;      // the filter byte, then the bits
    std::string raw(row * side, static_cast<char>(0xff));
    for (std::size_t y = 0; y < side; ++y) raw[y * row] = 0;  // filter: none
    raw[1] = static_cast<char>(0x7f);                         // the first pixel black
    std::string z = "\x78\x01";
    std::uint32_t a = 1, b = 0;
    for (const char ch : raw) {
        a = (a + static_cast<unsigned char>(ch)) % 65521u;
        b = (b + a) % 65521u;
    }
    for (std::size_t at = 0; at < raw.size(); at += 65535) {
        const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
        z += static_cast<char>(at + n == raw.size() ? 1 : 0);
        z += static_cast<char>(n & 0xff);
        z += static_cast<char>(n >> 8);
        z += static_cast<char>(~n & 0xff);
        z += static_cast<char>((~n >> 8) & 0xff);
        z.append(raw, at, n);
    }
    be32(z, (b << 16) | a);
    std::string png = "\x89PNG\r\n\x1a\n";
    chunk(png, "IHDR", ihdr);
    chunk(png, "IDAT", z);
    chunk(png, "IEND", "");
    return png;
}

// The largest map a file may be, 16384 a side, is read whole (one more is refused: above);
// about 10 s here, most of it the 1 GiB of RGBA.
TEST(TextureFile, ASixteenThousandSidedMapIsRead) {
    const Image big = decodeTexture(storedGreyPng(16384), "big.png");
    ASSERT_EQ(big.width(), 16384);
    ASSERT_EQ(big.height(), 16384);
    EXPECT_EQ(big.at(0, 0), (Rgba8{0, 0, 0, 255}));
    EXPECT_EQ(big.at(16383, 16383), (Rgba8{255, 255, 255, 255}));
    EXPECT_EQ(decodeTexture(storedGreyPng(5), "small.png").at(1, 0), (Rgba8{255, 255, 255, 255}));
}

TEST(MipChain, HalvesEachLevelDownToOneTexelWithTheRoundedMean) {
    Image base(5, 2, {0, 0, 0, 255});
    base.at(0, 0) = {255, 0, 0, 255};
    base.at(1, 0) = {0, 0, 0, 255};
    base.at(0, 1) = {0, 0, 0, 255};
    base.at(1, 1) = {1, 0, 0, 255};
    const MipChain chain(base);
    ASSERT_EQ(chain.levelCount(), 3);  // 5x2, 2x1, 1x1
    EXPECT_EQ(chain.level(1).width(), 2);
    EXPECT_EQ(chain.level(1).height(), 1);
    EXPECT_EQ(chain.level(1).at(0, 0).r, 64);  // (255 + 0 + 0 + 1 + 2) / 4
    EXPECT_EQ(chain.level(2).width(), 1);
    EXPECT_EQ(chain.level(2).height(), 1);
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
