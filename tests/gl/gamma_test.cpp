// --gamma srgb on a real GL driver: the encoded images match the CPU reference encoded the same
// way, and are the linear images passed through the sRGB curve; linear is left as it was.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "gl/gl_reference.h"
#include "lighting/gamma.h"
#include "render/learner_program.h"
#include "render/pipeline_key.h"
#include "render/render_image.h"
#include "scene/lighting_frame.h"
#include "support/reference_cases.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

using test::compareWithReference;
using test::describe;
using test::withinSpine;

// The reference table's scenes in sRGB: each shading model, both spaces, a sphere, a light
// brighter than 1 (clamped before the curve), and two lights of other colours.
Scene srgbScene(const std::string& name) {
    Scene s = name == "two_lights" ? test::sceneNamed("phong_world") : test::sceneNamed(name);
    if (name == "two_lights") {
        s.lights.push_back(s.lights[0]);
        s.lights[0].color = {1.0f, 0.6f, 0.3f};
        s.lights[1].position = {-1.5f, 0.5f, 1.5f};
        s.lights[1].color = {0.3f, 0.5f, 1.0f};
    }
    s.shading.gamma = Gamma::Srgb;
    return s;
}

class SrgbOutput : public test::GlTestWithParam<std::string> {};

TEST_P(SrgbOutput, SrgbMatchesTheReferenceEncodedTheSameWay) {
    SceneRenderer renderer;
    const auto c =
        test::expectGlMatchesReference(renderer, srgbScene(GetParam()), "gamma-" + GetParam());
    EXPECT_GT(c.object.pixels, 3000u) << describe(c);
    EXPECT_GT(c.background.pixels, 10000u) << describe(c);
}

// The sRGB image is the linear one through the curve: each channel within what the linear
// image's rounding allows (its value is known to half a step, and the curve is steep near black:
// 12.92 steps a step there), plus one step for the encoded image's own rounding and GL's pow.
TEST_P(SrgbOutput, SrgbIsTheLinearImageThroughTheCurve) {
    Scene scene = srgbScene(GetParam());
    SceneRenderer renderer;
    const Image srgb = renderImage(renderer, scene);
    scene.shading.gamma = Gamma::Linear;
    const Image linear = renderImage(renderer, scene);
    ASSERT_EQ(srgb.width(), linear.width());
    const auto curve = [](double v) { return 255.0 * srgbEncode(static_cast<float>(v / 255.0)); };
    int worst = 0, brighter = 0, over = 0;
    for (int y = 0; y < srgb.height(); ++y) {
        for (int x = 0; x < srgb.width(); ++x) {
            const Rgba8 s = srgb.at(x, y), l = linear.at(x, y);
            const int sc[] = {s.r, s.g, s.b}, lc[] = {l.r, l.g, l.b};
            for (int k = 0; k < 3; ++k) {
                const double lo = std::floor(curve(std::max(lc[k] - 0.5, 0.0)) + 0.5) - 1.0;
                const double hi = std::floor(curve(std::min(lc[k] + 0.5, 255.0)) + 0.5) + 1.0;
                if (sc[k] < lo || sc[k] > hi) {
                    ++over;
                    worst = std::max(worst, static_cast<int>(std::max(lo - sc[k], sc[k] - hi)));
                }
                brighter += sc[k] > lc[k] ? 1 : 0;
            }
        }
    }
    if (over > 0) test::writeArtifacts("gamma-curve-" + GetParam(), srgb, linear);
    EXPECT_EQ(over, 0) << "channels off the curve, by up to " << worst << " steps";
    // Not the linear image again: the curve lifts every channel between black and white (the
    // background's 0.1 becomes 0.35).
    EXPECT_GT(brighter, srgb.width() * srgb.height()) << "the image was not encoded";
}

INSTANTIATE_TEST_SUITE_P(Scenes, SrgbOutput,
                         ::testing::Values("phong_world", "phong_view", "gouraud_world",
                                           "gouraud_view", "blinn_view", "flat_world",
                                           "sphere_blinn_low_shininess", "over_bright_light",
                                           "two_lights"),
                         [](const auto& p) { return p.param; });

// Your own program writes its colour as it is: with srgb chosen (the lab keeps the switch while
// your program draws), the background and the light cubes beside it are not encoded either, so
// the image is the same as with linear.
TEST_F(SrgbOutput, YourProgramsImageIsLeftLinearWhole) {
    const std::string dir = std::string(PHONGLAB_SOURCE_DIR) + "/tests/data/exercises/";
    const LearnerProgram mine = LearnerProgram::build({dir + "phong.vert", dir + "phong.frag"});
    Scene scene = test::sceneNamed("phong_world");
    SceneRenderer renderer;
    const Image linear = renderImage(renderer, scene, DrawDescription{}.withProgram(mine));
    scene.shading.gamma = Gamma::Srgb;
    const Image srgb = renderImage(renderer, scene, DrawDescription{}.withProgram(mine));
    const ImageDifference d = compareImages(srgb, linear);
    EXPECT_EQ(d.maxDiff, 0) << "at " << d.worstX << "," << d.worstY;
    // And phonglab's own shading is encoded in the same scene: the check can fail.
    EXPECT_GT(compareImages(renderImage(renderer, scene), linear).maxDiff, 40);
}

// Linear, the default, is the chapter's output: its programs have no encoding at all (so the
// images of every other test are those from before the switch), and the light cubes' neither.
TEST(GammaDefines, LinearProgramsEncodeNothing) {
    const Scene scene = test::sceneNamed("phong_world");
    const auto defines = [&](phonglab::Gamma g) {
        Shading sh = scene.shading;
        sh.gamma = g;
        return shaderDefines(pipelineKey(sh, lightingFrame(scene), std::nullopt));
    };
    const auto has = [](const std::vector<std::string>& d) {
        return std::find(d.begin(), d.end(), "ENCODE_SRGB") != d.end();
    };
    EXPECT_FALSE(has(defines(Gamma::Linear)));
    EXPECT_TRUE(has(defines(Gamma::Srgb)));
}

}  // namespace
}  // namespace phonglab
