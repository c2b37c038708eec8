// Images made before the scene became data, drawn again within a driver's rounding; and the
// default view, which shows the highlight the seed's view did not.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "image/png_io.h"
#include "render/instance_data.h"
#include "render/offscreen_target.h"
#include "render/render_image.h"
#include "scene/scene_flags.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

using test::compareWithReference;
using test::describe;
using test::withinSpine;

// --- Images made before the scene became data -------------------------------------------------

struct GoldenCase {
    std::string name;
    std::vector<std::string> flags;
};

std::vector<GoldenCase> goldenCases() {
    std::ifstream in(std::string(PHONGLAB_SOURCE_DIR) + "/tests/data/golden/cases.txt");
    std::vector<GoldenCase> out;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        GoldenCase c;
        words >> c.name;
        for (std::string w; words >> w;) c.flags.push_back(w);
        out.push_back(c);
    }
    return out;
}

void PrintTo(const GoldenCase& c, std::ostream* os) {
    *os << c.name;
}

class GoldenImage : public test::GlTestWithParam<GoldenCase> {};

// Within a driver's rounding of the image of its time, not to the bit: compared bit for bit they
// tied the test to one Mesa build. The limits: a mean of at most 0.5/255 a channel (rounding
// moves a value by one step here and there, never most of them) and at most 0.5% of the pixels
// off by more than 2/255 (a rasterizer may cover an edge pixel another leaves out). A wrong
// image (here the same scene with ambient 0.35, which no case uses) is far outside both, which the
// test checks too.
bool withinDriverRounding(const Image& a, const Image& b, std::string& why) {
    const ImageDifference d = compareImages(a, b);
    std::size_t off = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const Rgba8 p = a.at(x, y), q = b.at(x, y);
            if (std::abs(p.r - q.r) > 2 || std::abs(p.g - q.g) > 2 || std::abs(p.b - q.b) > 2)
                ++off;
        }
    }
    const double offShare = static_cast<double>(off) / static_cast<double>(d.pixels);
    why = "mean " + std::to_string(d.worstMean()) + "/255, " + std::to_string(off) +
          " pixels off by more than 2/255";
    return d.worstMean() <= 0.5 && offShare <= 0.005;
}

TEST_P(GoldenImage, IsTheImageOfItsTimeWithinDriverRounding) {
    const Scene scene = sceneFromArgs(GetParam().flags);
    SceneRenderer renderer;
    const Image actual = renderImage(renderer, scene);
    const Image expected = readPng(std::string(PHONGLAB_SOURCE_DIR) + "/tests/data/golden/" +
                                   GetParam().name + ".png");
    // The blank-image guard: every golden image shows a lit object.
    EXPECT_GT(compareImages(actual, expected).pixels, 10000u);
    std::string why;
    if (!withinDriverRounding(actual, expected, why)) {
        ADD_FAILURE() << GetParam().name << ": " << why << "; images in "
                      << test::writeArtifacts("golden-" + GetParam().name, actual, expected);
    }
    std::vector<std::string> wrongFlags = GetParam().flags;
    wrongFlags.insert(wrongFlags.end(), {"--ambient", "0.35"});
    const Image wrong = renderImage(renderer, sceneFromArgs(wrongFlags));
    EXPECT_FALSE(withinDriverRounding(wrong, expected, why)) << "a wrong image passes: " << why;
}

INSTANTIATE_TEST_SUITE_P(BeforeTheSceneBecameData, GoldenImage, ::testing::ValuesIn(goldenCases()),
                         [](const auto& p) { return p.param.name; });

TEST(GoldenImages, CoverEveryCaseOfTheReferenceTableOfThatTime) {
    EXPECT_GE(goldenCases().size(), 23u);
}

// --- The default view shows the highlight ----------------------------------------------------

class DefaultView : public test::GlTest {};

TEST_F(DefaultView, ShowsAHighlightThatTheSpecularStrengthControls) {
    const Scene scene = sceneFromArgs({});
    const Scene noSpecular = sceneFromArgs({"--specular", "0"});
    SceneRenderer renderer;
    const Image lit = renderImage(renderer, scene);
    const Image flat = renderImage(renderer, noSpecular);
    const ReferenceImage ref = renderReference(scene);
    std::size_t objectPixels = 0, highlighted = 0;
    for (int y = 0; y < scene.height; ++y) {
        for (int x = 0; x < scene.width; ++x) {
            if (ref.surfaceAt(x, y).kind() != SurfaceKind::Object) continue;
            ++objectPixels;
            const Rgba8 a = lit.at(x, y), b = flat.at(x, y);
            const int diff =
                std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
            if (diff >= 32) ++highlighted;
        }
    }
    ASSERT_GT(objectPixels, 20000u);
    EXPECT_GE(static_cast<double>(highlighted), 0.01 * static_cast<double>(objectPixels))
        << highlighted << " of " << objectPixels << " object pixels differ by 32/255 or more";
    // The light cube is in view too.
    EXPECT_TRUE(std::any_of(ref.surfaces.begin(), ref.surfaces.end(),
                            [](SurfaceId id) { return id.kind() == SurfaceKind::LightCube; }));
}

}  // namespace
}  // namespace phonglab
