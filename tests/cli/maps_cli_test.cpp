// Lighting map files on the command line: every bad image (missing, empty, cut off, damaged,
// not an image, a header claiming 100000x100000) refused with the file's name and the map it is,
// exit 2 and nothing written; the odd but good ones (1x1, 16-bit, JPEG, grey, a size that is not
// a power of two) drawn, their texels where the diffuse-map view shows them.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "image/png_io.h"
#include "image/texture_file.h"
#include "support/png_bytes.h"
#include "support/run_process.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
const fs::path kMaps = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/maps";

struct BadMap {
    std::string name;
    std::string bytes;     // written as the map; "-" for no file at all
    std::string expected;  // in the message, after the file's name
};
void PrintTo(const BadMap& b, std::ostream* os) {
    *os << b.name;
}

std::vector<BadMap> badMaps() {
    const std::string good = test::pngBytesOf(Image(32, 32, {90, 60, 30, 255}));
    std::string corrupt = good;
    for (std::size_t i = 40; i < corrupt.size(); ++i) corrupt[i] = static_cast<char>(0x5a);
    return {
        {"missing", "-", "map.png: no such file"},
        {"empty", "", "map.png: empty"},
        {"truncated", good.substr(0, good.size() / 2), "map.png: cannot decode the PNG"},
        {"corrupt", corrupt, "map.png: cannot decode"},
        {"gif", "GIF89a\x01\x00\x01\x00", "map.png: not a PNG or JPEG image"},
        {"huge_header", test::claimedPngHeader(100000, 100000),
         "map.png: is 100000x100000; a map's sides are 1 to 16384 pixels"},
        {"one_too_tall", test::claimedPngHeader(16384, 16385), "map.png: is 16384x16385"},
        {"jpeg_cut", std::string("\xff\xd8\xff\xe0", 4), "map.png: cannot read its JPEG"},
    };
}

class BadMapFile : public testing::TestWithParam<BadMap> {};

// As --diffuse-map, --specular-map and --emission-map and from a scene file: the message names
// the material, the map and the file, and no image is written.
TEST_P(BadMapFile, IsRefusedNamingTheFileAndWritesNothing) {
    const BadMap& c = GetParam();
    const fs::path dir = test::freshTestFolder("bad-map-" + c.name);
    if (c.bytes != "-") std::ofstream(dir / "map.png", std::ios::binary) << c.bytes;
    for (const char* slot : {"diffuse", "specular", "emission"}) {
        const std::string flag = std::string("--") + slot + "-map";
        const auto r =
            test::runPhonglab({"render", "--size", "32x24", flag, (dir / "map.png").string(), "-o",
                               (dir / "out.png").string()});
        EXPECT_EQ(r.exitCode, 2) << flag << ": " << r.err;
        EXPECT_NE(r.err.find("material 0's " + std::string(slot) + " map (" + flag + ")"),
                  std::string::npos)
            << r.err;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir / "out.png")) << flag;
    }
    std::ofstream(dir / "scene.json") << R"({"format": "phonglab-scene", "version": 1,
        "materials": [{}, {"emission-map": "map.png"}], "objects": [{"material": 1}]})";
    const auto r = test::runPhonglab(
        {"render", "--scene", (dir / "scene.json").string(), "-o", (dir / "out.png").string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(
        r.err.find("material 1's emission map (--emission-map) " + (dir / "map.png").string()),
        std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
    // Nothing else is left in the folder either (no temporary image).
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
    EXPECT_EQ(files, c.bytes == "-" ? 1u : 2u);
}

INSTANTIATE_TEST_SUITE_P(Files, BadMapFile, testing::ValuesIn(badMaps()),
                         [](const auto& p) { return p.param.name; });

// A map's text that names no map is refused as the flag's value, with what is accepted.
TEST(MapFlags, ABuiltinThatIsNotOneIsRefusedWithTheList) {
    const auto r = test::runPhonglab({"render", "--diffuse-map", "builtin:wood", "-o", "x.png"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--diffuse-map \"builtin:wood\": expected none, builtin:crate, "
                         "builtin:crate-specular, builtin:crate-emission, "
                         "builtin:crate-specular-inverted, builtin:crate-specular-colour, "
                         "builtin:crate-specular-colour-red, or a PNG or JPEG file"),
              std::string::npos)
        << r.err;
    // Gouraud lights the vertices; the maps are per fragment.
    const auto g = test::runPhonglab(
        {"render", "--diffuse-map", "builtin:crate", "--evaluate", "vertex", "-o", "x.png"});
    EXPECT_EQ(g.exitCode, 2);
    EXPECT_NE(g.err.find("--evaluate: vertex (Gouraud)"), std::string::npos) << g.err;
}

struct GoodMap {
    std::string name;
    fs::path file;
    Rgba8 texel;  // every texel of the map, as the 8-bit GL texture has it
};

// Odd maps that are fine: the diffuse-map view shows their one texel on the whole cube.
TEST(MapFlags, OneByOneSixteenBitJpegAndNonPowerOfTwoMapsAreDrawn) {
    const fs::path dir = test::freshTestFolder("good-maps");
    writePng(dir / "one.png", Image(1, 1, {200, 40, 90, 255}));
    writePng(dir / "npot.png", Image(37, 23, {30, 160, 220, 255}));
    const std::vector<GoodMap> maps = {
        {"1x1", dir / "one.png", {200, 40, 90, 255}},
        {"37x23", dir / "npot.png", {30, 160, 220, 255}},
    };
    for (const GoodMap& m : maps) {
        const fs::path out = dir / (m.name + ".png");
        const auto r =
            test::runPhonglab({"render", "--size", "64x48", "--diffuse-map", m.file.string(),
                               "--view", "diffuse-map", "--no-light-cube", "-o", out.string()});
        ASSERT_EQ(r.exitCode, 0) << m.name << ": " << r.err;
        const Image img = readPng(out);
        // The object's pixels are the texel, to the bit; the background is not.
        std::size_t on = 0;
        for (int y = 0; y < img.height(); ++y) {
            for (int x = 0; x < img.width(); ++x) {
                if (img.at(x, y) == m.texel) ++on;
            }
        }
        EXPECT_GT(on, 300u) << m.name;
    }
    // 16-bit grey and a JPEG: read (the 16-bit one converted to 8 bits) and drawn as their
    // texels, nearest, on the cube's front face seen straight on: the 16-bit map's black and
    // white texels, the JPEG's first texel, are pixels of the image.
    for (const char* file : {"grey16.png", "orange.jpg"}) {
        const fs::path out = dir / (std::string(file) + ".png");
        const auto r = test::runPhonglab({"render", "--size", "64x48", "--diffuse-map",
                                          (kMaps / file).string(), "--view", "diffuse-map",
                                          "--filter", "nearest", "--camera", "0,0,1.6", "--target",
                                          "0,0,0", "--no-light-cube", "-o", out.string()});
        ASSERT_EQ(r.exitCode, 0) << file << ": " << r.err;
        const Image img = readPng(out);
        const Image map = readTextureFile(kMaps / file);
        std::vector<Rgba8> wanted = {map.at(0, 0)};
        if (std::string(file) == "grey16.png") wanted = {{0, 0, 0, 255}, {255, 255, 255, 255}};
        for (const Rgba8& w : wanted) {
            std::size_t found = 0;
            for (int y = 0; y < img.height(); ++y) {
                for (int x = 0; x < img.width(); ++x) found += img.at(x, y) == w ? 1 : 0;
            }
            EXPECT_GT(found, 10u) << file << ": no pixel of texel " << int(w.r) << "," << int(w.g)
                                  << "," << int(w.b);
        }
    }
}

}  // namespace
}  // namespace phonglab
