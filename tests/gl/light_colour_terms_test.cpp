// A light's ambient, diffuse and specular colours (the Materials chapter's Light struct) on a
// real GL driver: GL matches the CPU reference with them, a term given the light's own colour
// draws what the one colour draws, and each term's colour changes only its term.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "gl/gl_reference.h"
#include "render/render_image.h"
#include "scene/scene_flags.h"
#include "scene/usage_error.h"
#include "support/reference_cases.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

using test::compareWithReference;
using test::describe;
using test::withinSpine;

struct TermsCase {
    std::string name;
    std::string base;  // a scene of the reference table
    bool secondLight = false;
};

// The Materials chapter's light (ambient 0.2, diffuse 0.5, specular 1) in colours of its own,
// on the table's scenes; with a second light of one colour beside it, so that the programs'
// per-light constant is tried both ways in one frame.
Scene termsScene(const TermsCase& c) {
    Scene s = test::sceneNamed(c.base);
    s.lights[0].ambient = glm::vec3(0.2f, 0.15f, 0.1f);
    s.lights[0].diffuse = glm::vec3(0.5f, 0.6f, 0.9f);
    s.lights[0].specular = glm::vec3(1.0f, 0.9f, 0.4f);
    s.materials[0].ambient = 1.0f;
    if (c.secondLight) {
        Light l;
        l.position = {-1.5f, 0.8f, 1.5f};
        l.color = {0.4f, 0.2f, 0.2f};
        s.lights.push_back(l);
    }
    return s;
}

class LightColourTerms : public test::GlTestWithParam<TermsCase> {};

TEST_P(LightColourTerms, MatchTheReference) {
    const Scene scene = termsScene(GetParam());
    SceneRenderer renderer;
    Image actual;
    const auto c =
        test::expectGlMatchesReference(renderer, scene, "light-terms-" + GetParam().name, &actual);
    EXPECT_GT(c.object.pixels, 3000u) << describe(c);
    // Not the one-colour image: the terms' colours show.
    Scene one = scene;
    one.lights[0].ambient.reset();
    one.lights[0].diffuse.reset();
    one.lights[0].specular.reset();
    EXPECT_GT(compareImages(actual, renderImage(renderer, one)).maxDiff, 30);
}

INSTANTIATE_TEST_SUITE_P(Scenes, LightColourTerms,
                         ::testing::Values(TermsCase{"phong_world", "phong_world"},
                                           TermsCase{"phong_view", "phong_view"},
                                           TermsCase{"gouraud_world", "gouraud_world"},
                                           TermsCase{"blinn_view", "blinn_view"},
                                           TermsCase{"sphere_blinn", "sphere_blinn_low_shininess"},
                                           TermsCase{"two_lights", "phong_world", true},
                                           TermsCase{"two_lights_gouraud_view", "gouraud_view",
                                                     true}),
                         [](const auto& p) { return p.param.name; });

// Each term given the light's own colour is the one colour: the same image (within the float
// order of a sum: the three terms added, or their factors added and multiplied once).
TEST_F(LightColourTerms, TheLightsOwnColourForEachTermIsTheOneColour) {
    Scene one = test::sceneNamed("phong_world");
    one.lights[0].color = {0.9f, 0.7f, 0.5f};
    Scene terms = one;
    terms.lights[0].ambient = terms.lights[0].diffuse = terms.lights[0].specular =
        one.lights[0].color;
    SceneRenderer renderer;
    const ImageDifference d =
        compareImages(renderImage(renderer, terms), renderImage(renderer, one));
    EXPECT_LE(d.maxDiff, 1) << "at " << d.worstX << "," << d.worstY;
}

// A term's colour changes that term alone: the ambient view with a red ambient light is red,
// and the diffuse and specular views are those of the one colour.
TEST_F(LightColourTerms, EachColourChangesItsTermAlone) {
    Scene one = test::sceneNamed("phong_world");
    Scene red = one;
    red.lights[0].ambient = glm::vec3(1.0f, 0.0f, 0.0f);
    SceneRenderer renderer;
    for (const TermView v : {TermView::Ambient, TermView::Diffuse, TermView::Specular}) {
        one.shading.view = red.shading.view = v;
        const Image a = renderImage(renderer, red), b = renderImage(renderer, one);
        const ImageDifference d = compareImages(a, b);
        if (v == TermView::Ambient) {
            EXPECT_GT(d.maxDiff, 20);
            // Red: the green and blue of the object's ambient are gone.
            const ReferenceImage ref = renderReference(red);
            for (int y = 0; y < a.height(); y += 7) {
                for (int x = 0; x < a.width(); x += 7) {
                    if (ref.surfaces[static_cast<std::size_t>(y * a.width() + x)].kind() !=
                        SurfaceKind::Object)
                        continue;
                    EXPECT_EQ(a.at(x, y).g, 0) << x << "," << y;
                    EXPECT_EQ(a.at(x, y).b, 0) << x << "," << y;
                }
            }
        } else {
            EXPECT_EQ(d.maxDiff, 0) << static_cast<int>(v);
        }
    }
}

// The Materials chapter's light colour animation: at each time the reference's image, the light
// cube in the colour (sin 2t, sin 0.7t, sin 1.3t) (clamped, as the framebuffer clamps), and the
// image changing with the time.
TEST_F(LightColourTerms, TheColourAnimationMatchesTheReferenceAtEachTime) {
    SceneRenderer renderer;
    Image last;
    for (const float t : {0.4f, 1.0f, 2.5f, 4.2f}) {
        SCOPED_TRACE(t);
        Scene s = test::sceneNamed("phong_world");
        s.lightColorAnimation = true;
        s.colorTime = t;
        const Image actual = renderImage(renderer, s);
        const ReferenceImage expected = renderReference(s);
        const auto c = compareWithReference(actual, expected);
        EXPECT_TRUE(withinSpine(c)) << describe(c);
        EXPECT_GT(c.lightCube.pixels, 100u) << describe(c);
        const glm::vec3 colour = glm::clamp(
            glm::vec3(std::sin(2.0f * t), std::sin(0.7f * t), std::sin(1.3f * t)), 0.0f, 1.0f);
        for (std::size_t i = 0; i < expected.surfaces.size(); ++i) {
            if (expected.surfaces[i].kind() != SurfaceKind::LightCube) continue;
            const Rgba8 p = actual.at(static_cast<int>(i) % s.width, static_cast<int>(i) / s.width);
            EXPECT_NEAR(p.r, colour.x * 255.0f, 1.0f);
            EXPECT_NEAR(p.g, colour.y * 255.0f, 1.0f);
            EXPECT_NEAR(p.b, colour.z * 255.0f, 1.0f);
            break;
        }
        if (last.width() > 0) {
            EXPECT_GT(compareImages(actual, last).maxDiff, 10);
        }
        last = actual;
    }
}

// Given on the command line as the --light keys, and read back from the scene file it saves.
TEST(LightColourTermsFlags, TheLightKeysSetThemAndNoneIsTheLightsColour) {
    const Scene s =
        sceneFromArgs({"--light", "point:ambient=0.2,0.2,0.2:diffuse=0.5,0.5,0.5:specular=color"});
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].ambient, glm::vec3(0.2f));
    EXPECT_EQ(s.lights[0].diffuse, glm::vec3(0.5f));
    EXPECT_FALSE(s.lights[0].specular.has_value());
    for (const char* bad : {"point:ambient=-0.1,0,0", "point:diffuse=1,2", "point:specular=nan,0,0",
                            "point:ambient=colour", "point:diffuse=11,0,0"}) {
        EXPECT_THROW(sceneFromArgs({"--light", bad}), UsageError) << bad;
    }
}

}  // namespace
}  // namespace phonglab
