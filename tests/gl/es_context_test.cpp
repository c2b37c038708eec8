// The renderer on an OpenGL ES 3.0 context (WebGL2's API), without a browser: its shaders are
// GLSL ES 3.00 from the same files, every variant builds, and the reference table's images
// match the CPU reference as on desktop GL; the wireframe without glPolygonMode is the edges.
#include <gtest/gtest.h>

#include "gl/gl_error.h"
#include "gl/gl_features.h"
#include "gl/gl_fixture.h"
#include "gl/gl_reference.h"
#include "lighting/mistake.h"
#include "lighting/term_view.h"
#include "reference/pixel_ledger.h"
#include "reference/reference_renderer.h"
#include "render/gpu_ledger.h"
#include "render/render_image.h"
#include "scene/scene_flags.h"
#include "support/reference_cases.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

using test::compareWithReference;
using test::describe;
using test::SceneCase;
using test::withinSpine;

class EsContext : public test::EsGlTest {};

TEST_F(EsContext, IsAnEsContextWithoutPolygonMode) {
    const gl::GlFeatures f = gl::queryFeatures();
    EXPECT_TRUE(f.es);
    EXPECT_FALSE(f.polygonMode);
    EXPECT_NE(gl::versionString().find("OpenGL ES 3"), std::string::npos) << gl::versionString();
}

TEST_F(EsContext, EveryVariantBuildsAsGlslEs300) {
    SceneRenderer renderer;
    EXPECT_TRUE(renderer.shaders().es());
    const Scene scene =
        sceneFromArgs({"--light", "point", "--light", "spot", "--light", "directional"});
    EXPECT_NO_THROW(renderer.compileAll(scene));
    const gl::ShaderStage stage =
        renderer.shaders().stage(GL_FRAGMENT_SHADER, "object.frag", {"TERM_VIEW 0"});
    EXPECT_EQ(stage.text.rfind("#version 300 es\nprecision highp float;", 0), 0u)
        << stage.text.substr(0, 80);
}

TEST_F(EsContext, AWireframeShowsTheBackgroundInsideTheFaces) {
    // The chapter's view of the +z face: its middle is the background in a wireframe, the
    // diagonal through it aside, and its border is drawn in the lit colour.
    Scene scene = sceneFromArgs({"--size", "320x240", "--camera", "0,0,3", "--target", "0,0,0"});
    SceneRenderer renderer;
    const Image solid = renderImage(renderer, scene);
    const Image wire = renderImage(renderer, scene, DrawDescription{}.withWireframe(true));
    const Rgba8 background = wire.at(5, 5);
    EXPECT_FALSE(solid.at(200, 100) == background);
    EXPECT_TRUE(wire.at(200, 100) == background);  // inside a triangle of the face
    int drawn = 0;
    for (int y = 0; y < scene.height; ++y) {
        for (int x = 0; x < scene.width; ++x) drawn += !(wire.at(x, y) == background);
    }
    EXPECT_GT(drawn, 300);   // the edges
    EXPECT_LT(drawn, 6000);  // and not the faces
}

TEST_F(EsContext, EveryTermViewAndMistakeMatchesTheCpuReference) {
    // The web page's test scene for these (tests/web/web_page_test.cpp).
    const std::vector<std::string> base = {"--size",   "240x180",
                                           "--mesh",   "sphere",
                                           "--scale",  "0.6,1,0.8",
                                           "--rotate", "35,1,0.2,0.4",
                                           "--camera", "0.7,0.9,2.1",
                                           "--target", "0.45,0,0",
                                           "--light",  "point:position=1.7,0.5,0.3",
                                           "--light",  "directional:direction=-0.4,-0.6,-1"};
    SceneRenderer renderer;
    std::vector<std::vector<std::string>> cases;
    for (const std::string_view v : kTermViewNames) cases.push_back({"--view", std::string(v)});
    for (const std::string_view m : kMistakeNames) cases.push_back({"--mistake", std::string(m)});
    for (const auto& extra : cases) {
        std::vector<std::string> args = base;
        args.insert(args.end(), extra.begin(), extra.end());
        const Scene scene = sceneFromArgs(args);
        const ReferenceImage expected = renderReference(scene);
        const Image actual = renderImage(renderer, scene);
        const auto c = compareWithReference(actual, expected);
        EXPECT_GT(c.object.pixels, 2000u) << extra[1];
        if (!withinSpine(c)) {
            ADD_FAILURE() << extra[1] << ": " << describe(c) << " images in "
                          << test::writeArtifacts("es-" + extra[1], actual, expected.color);
        }
    }
}

TEST_F(EsContext, ThePixelLedgersFiguresAreTheReferences) {
    // The inspect tool's GL figures (eight float targets) on WebGL2's API.
    Scene scene = test::sceneNamed("large_highlight_phong");
    SceneRenderer renderer;
    const PixelLedger cpu = referenceLedger(scene, 120, 150);
    ASSERT_EQ(cpu.hit, SurfaceKind::Object);
    const PixelLedger gpu = gpuLedger(renderer, scene, 120, 150, cpu);
    EXPECT_LE(ledgerDifference(cpu, gpu), 1e-4);
    EXPECT_GT(gpu.lights.at(0).diffuse.x, 0.1f);  // not a ledger of zeros
}

class EsReferenceMatch : public test::EsGlTestWithParam<SceneCase> {};

TEST_P(EsReferenceMatch, InteriorPixelsMatchTheCpuReference) {
    // The thresholds are the desktop table's (src/reference/reference_check.h): the web page
    // draws the same math, and its images are held to the same figures.
    SceneRenderer renderer;
    const auto c = test::expectGlMatchesReference(renderer, test::makeScene(GetParam()),
                                                  "es-reference-" + GetParam().name);
    EXPECT_GT(c.object.pixels, 3000u) << describe(c);
}

INSTANTIATE_TEST_SUITE_P(Scenes, EsReferenceMatch, ::testing::ValuesIn(test::referenceCases()),
                         [](const auto& p) { return p.param.name; });

}  // namespace
}  // namespace phonglab
