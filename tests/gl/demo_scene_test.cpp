// The demo scenes: each one's switch changes a large part of its image where the default view
// shows nothing of it, and each matches the CPU reference with the switch either way.
#include <string>

#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "image/image_compare.h"
#include "render/render_image.h"
#include "scene/demo_scene.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

Scene small(Scene s) {
    s.width = 320;
    s.height = 240;
    return s;
}

// The demo's switch turned (the flag its table row names).
Scene switched(Scene s, std::string_view demo) {
    if (demo == "guard") s.shading.specularGuard = false;
    if (demo == "normal-matrix") s.shading.normalMatrix = false;
    if (demo == "gouraud") s.shading.evaluate = Evaluate::Vertex;
    if (demo == "materials") s.lightColorAnimation = false;
    if (demo == "lighting-maps") s.materials[0].maps = {};
    // The chapters' lights: the sun made a lamp at 5.2's place, the falloff taken away, the
    // flashlight's cone opened to a hemisphere, Multiple lights' point lights put out.
    if (demo == "light-casters-directional") {
        s.lights[0].kind = LightKind::Point;
        s.lights[0].position = {1.2f, 1.0f, 2.0f};
    }
    if (demo == "light-casters-point") s.lights[0].attenuation = {1.0f, 0.0f, 0.0f};
    if (demo == "light-casters-spot" || demo == "light-casters-spot-soft") {
        s.lights[0].cutoffDegrees = {90.0f, 90.0f};
    }
    if (demo == "multiple-lights") {
        for (Light& l : s.lights) {
            if (l.kind == LightKind::Point) l.ambient = l.diffuse = l.specular = glm::vec3(0.0f);
        }
    }
    return s;
}

// Over 3 steps: more than the GL tests' own tolerance, a difference a learner sees.
constexpr int kVisible = 3;

class DemoScenes : public test::GlTestWithParam<std::size_t> {};

TEST_P(DemoScenes, TheSwitchChangesAtLeastAFifthOfTheObject) {
    const DemoSceneInfo& info = kDemoScenes[GetParam()];
    const Scene on = small(demoScene(GetParam()));
    const Scene off = switched(on, info.name);
    ASSERT_NE(on, off) << info.name << ": the test's switch is not the demo's";
    SceneRenderer renderer;
    const Image a = renderImage(renderer, on);
    const Image b = renderImage(renderer, off);
    // The object's pixels: those not the background's colour (the corner's in every demo; the
    // light cube adds a few).
    std::size_t object = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) object += a.at(x, y) == a.at(0, 0) ? 0 : 1;
    }
    ASSERT_GT(object, 0u) << info.name << ": a blank image";
    const std::size_t changed = pixelsOver(a, b, kVisible);
    // A fifth: measured at 320x240, the guard changes 99% of the plane, the normal matrix 90%
    // of the sphere, Gouraud 47% of the cube, sphere and light cube; a demo whose switch showed
    // on a few pixels would not be a demo.
    EXPECT_GT(changed * 5, object) << info.name << ": " << changed << " of " << object
                                   << " object pixels change by over " << kVisible;
    if (changed * 5 <= object) test::writeArtifacts("demo-" + std::string(info.name), b, a);
}

TEST_P(DemoScenes, MatchesTheReferenceWithTheSwitchEitherWay) {
    const DemoSceneInfo& info = kDemoScenes[GetParam()];
    SceneRenderer renderer;
    for (Scene s :
         {small(demoScene(GetParam())), switched(small(demoScene(GetParam())), info.name)}) {
        s.edges = false;  // an overlay of lines the reference does not trace
        const Image img = renderImage(renderer, s);
        const ReferenceImage ref = renderReference(s);
        const auto c = test::compareWithReference(img, ref);
        EXPECT_TRUE(test::withinSpine(c)) << info.name << ": " << test::describe(c);
        if (!test::withinSpine(c))
            test::writeArtifacts("demo-ref-" + std::string(info.name), img, ref.color);
    }
}

INSTANTIATE_TEST_SUITE_P(All, DemoScenes, ::testing::Range<std::size_t>(0, kDemoScenes.size()),
                         [](const auto& p) {
                             std::string n(kDemoScenes[p.param].name);
                             for (char& ch : n)
                                 if (ch == '-') ch = '_';
                             return n;
                         });

// Where the demos are needed: in the default view G and N change no pixel at all.
class DemoScenesNeeded : public test::GlTest {};

TEST_F(DemoScenesNeeded, InTheDefaultViewTheGuardAndTheNormalMatrixChangeNothing) {
    SceneRenderer renderer;
    const Scene s = small(Scene{});
    const Image a = renderImage(renderer, s);
    EXPECT_EQ(pixelsOver(a, renderImage(renderer, switched(s, "guard")), 0), 0u);
    EXPECT_EQ(pixelsOver(a, renderImage(renderer, switched(s, "normal-matrix")), 0), 0u);
}

}  // namespace
}  // namespace phonglab
