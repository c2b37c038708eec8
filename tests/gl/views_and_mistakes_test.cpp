// Term views and the classic mistakes on a real GL driver against the CPU reference, for every
// shading shorthand in both spaces; each check is also shown to fail against the wrong answer.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "render/offscreen_target.h"
#include "render/render_image.h"
#include "scene/scene_flags.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

using test::compareWithReference;
using test::describe;
using test::withinSpine;

// A non-uniformly scaled, rotated sphere beside a cube, close to an attenuated light and a
// directional one: every view and every mistake changes something visible here.
Scene testScene(ShadingModel model, LightingSpace space) {
    Scene s = sceneFromArgs({"--size", "160x120", "--camera", "0.7,0.9,2.1", "--target", "0.45,0,0",
                             "--light", "point:position=1.7,0.5,0.3", "--light",
                             "directional:direction=-0.4,-0.6,-1:color=0.3,0.3,0.35"});
    s.objects[0].mesh = meshSpecOf("sphere");
    s.objects[0].scale = {0.6f, 1.0f, 0.8f};
    s.objects[0].rotate = {35.0f, {1.0f, 0.2f, 0.4f}};
    Object cube;
    cube.translate = {0.95f, -0.25f, -0.2f};
    cube.scale = glm::vec3(0.5f);
    cube.rotate = {25.0f, {0.0f, 1.0f, 0.0f}};
    s.objects.push_back(cube);
    test::useShading(s, model);
    s.shading.space = space;
    // Face normals make every triangle of the sphere a surface of its own, whose edges are left
    // out of the comparison: a larger image keeps enough of each facet's inside.
    if (model == ShadingModel::Flat) {
        s.width = 320;
        s.height = 240;
    }
    return s;
}

struct Case {
    std::string name;
    ShadingModel model;
    LightingSpace space;
    TermView view = TermView::Lit;
    Mistake mistake = Mistake::None;
};

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.name;
}

std::string caseName(ShadingModel m, LightingSpace sp, std::string_view what) {
    std::string name = std::string(kShadingShorthands[static_cast<std::size_t>(m)].name) + "_" +
                       std::string(kLightingSpaceNames[static_cast<std::size_t>(sp)]) + "_";
    for (const char c : what) name += c == '-' ? '_' : c;
    return name;
}

template <typename Each>
void forEveryShading(Each each) {
    for (const ShadingModel m :
         {ShadingModel::Phong, ShadingModel::Gouraud, ShadingModel::Blinn, ShadingModel::Flat}) {
        for (const LightingSpace sp : {LightingSpace::World, LightingSpace::View}) each(m, sp);
    }
}

std::vector<Case> viewCases() {
    std::vector<Case> out;
    forEveryShading([&](ShadingModel m, LightingSpace sp) {
        for (std::size_t v = 0; v < kTermViews.size(); ++v) {
            out.push_back({caseName(m, sp, kTermViews[v].name), m, sp, static_cast<TermView>(v)});
        }
    });
    return out;
}

std::vector<Case> mistakeCases() {
    std::vector<Case> out;
    forEveryShading([&](ShadingModel m, LightingSpace sp) {
        for (std::size_t k = 1; k < kMistakes.size(); ++k) {
            out.push_back({caseName(m, sp, kMistakes[k].name), m, sp, TermView::Lit,
                           static_cast<Mistake>(k)});
        }
    });
    return out;
}

Scene sceneOf(const Case& c) {
    Scene s = testScene(c.model, c.space);
    s.shading.view = c.view;
    s.shading.mistake = c.mistake;
    return s;
}

// The GL image of `c` matches the reference of `c` and not the reference of `wrong`.
void expectMatchesOnlyItsOwnReference(const Case& c, const Scene& wrong) {
    const Scene scene = sceneOf(c);
    SceneRenderer renderer;
    const Image actual = renderImage(renderer, scene);
    const ReferenceImage expected = renderReference(scene);
    const auto right = compareWithReference(actual, expected);
    // The blank-image guard: the objects cover a good part of the image, and enough of it is
    // compared (face normals make each triangle a surface of its own, with edges left out).
    const auto objectPixels =
        std::count_if(expected.surfaces.begin(), expected.surfaces.end(),
                      [](const SurfaceId& id) { return id.kind() == SurfaceKind::Object; });
    EXPECT_GT(objectPixels, 2500) << describe(right);
    EXPECT_GT(right.object.pixels, 1000u) << describe(right);
    if (!withinSpine(right)) {
        ADD_FAILURE() << c.name << ": " << describe(right) << "; images in "
                      << test::writeArtifacts(c.name, actual, expected.color);
    }
    const auto other = compareWithReference(actual, renderReference(wrong));
    EXPECT_FALSE(withinSpine(other))
        << c.name << " is not told from the wrong answer: " << describe(other);
}

class TermViews : public test::GlTestWithParam<Case> {};

// Each view against the reference of that view; and against the lit reference (the lit view
// against the ambient one), which the check must refuse.
TEST_P(TermViews, MatchTheReferenceAndNotAnotherView) {
    const Case& c = GetParam();
    Scene wrong = sceneOf(c);
    wrong.shading.view = c.view == TermView::Lit ? TermView::Ambient : TermView::Lit;
    expectMatchesOnlyItsOwnReference(c, wrong);
}

INSTANTIATE_TEST_SUITE_P(EveryShading, TermViews, ::testing::ValuesIn(viewCases()),
                         [](const auto& p) { return p.param.name; });

class Mistakes : public test::GlTestWithParam<Case> {};

// Where a mistake changes nothing: in view space the camera is at the origin, so viewPos left at
// (0, 0, 0) is right; Blinn has no R to reflect with the wrong sign; face normals come from the
// edges, with no normal matrix to leave out.
bool noMistakeHere(const Case& c) {
    return (c.mistake == Mistake::ViewPosOrigin && c.space == LightingSpace::View) ||
           (c.mistake == Mistake::ReflectSign && c.model == ShadingModel::Blinn) ||
           (c.mistake == Mistake::NoNormalMatrix && c.model == ShadingModel::Flat);
}

// Each mistake against the reference making the same mistake; and against the right answer,
// which the check must refuse, except where the mistake is no mistake: there the two images are
// the same.
TEST_P(Mistakes, MatchTheReferenceAndNotTheRightAnswer) {
    const Case& c = GetParam();
    Scene right = sceneOf(c);
    right.shading.mistake = Mistake::None;
    if (noMistakeHere(c)) {
        const Scene scene = sceneOf(c);
        SceneRenderer renderer;
        const ImageDifference d =
            compareImages(renderImage(renderer, scene), renderImage(renderer, right));
        EXPECT_EQ(d.maxDiff, 0) << c.name << " is no mistake";
        return;
    }
    expectMatchesOnlyItsOwnReference(c, right);
}

INSTANTIATE_TEST_SUITE_P(EveryShading, Mistakes, ::testing::ValuesIn(mistakeCases()),
                         [](const auto& p) { return p.param.name; });

class ViewIdentities : public test::GlTest {};

// In a float target, nothing clamped: ambient + diffuse + specular = lit, pixel by pixel, for
// per-fragment and per-vertex evaluation.
TEST_F(ViewIdentities, AmbientPlusDiffusePlusSpecularIsLitBeforeClamping) {
    for (const ShadingModel m : {ShadingModel::Phong, ShadingModel::Gouraud}) {
        Scene s = testScene(m, LightingSpace::World);
        s.lightCubes = false;
        auto floats = [&](TermView v) {
            s.shading.view = v;
            OffscreenTarget target(s.width, s.height, TargetFormat::Rgba32F);
            target.bind();
            SceneRenderer renderer;
            renderer.draw(s);
            auto out = target.readbackFloats();
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            return out;
        };
        const auto lit = floats(TermView::Lit);
        const auto a = floats(TermView::Ambient);
        const auto d = floats(TermView::Diffuse);
        const auto sp = floats(TermView::Specular);
        int covered = 0;
        int brighterThanOne = 0;
        double worst = 0.0;
        const float background = s.background.x;
        for (std::size_t i = 0; i < lit.size(); i += 4) {
            if (lit[i] == background && lit[i + 1] == background) continue;  // not the object
            ++covered;
            for (std::size_t k = 0; k < 3; ++k) {
                const double sum = a[i + k] + d[i + k] + sp[i + k];
                worst = std::max(worst, std::abs(sum - lit[i + k]) / std::max(1.0f, lit[i + k]));
                if (lit[i + k] > 1.0f) ++brighterThanOne;
            }
        }
        EXPECT_GT(covered, 2000);
        // Unclamped indeed: the target holds values a window could not.
        EXPECT_GT(brighterThanOne, 100);
        // Float rounding only: the four are interpolated separately (per vertex) or summed in
        // another order; a missing or doubled term is off by 1e-1 and more.
        EXPECT_LE(worst, 1e-4) << kShadingShorthands[static_cast<std::size_t>(m)].name;
    }
}

// With the chapter's defaults 0.5 + 1.0 + 0.5 times an object red of 1.0 exceeds 1: most of the
// lit faces clip in red, and the clip view says so in magenta.
TEST_F(ViewIdentities, TheChaptersDefaultsClipOnMostOfTheLitFaces) {
    const Scene lit = sceneFromArgs({"--size", "160x120"});
    const Scene clip = sceneFromArgs({"--size", "160x120", "--view", "clip"});
    const ReferenceImage ref = renderReference(lit);
    SceneRenderer renderer;
    const Image image = renderImage(renderer, clip);
    int object = 0;
    int magenta = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            if (ref.surfaceAt(x, y).kind() != SurfaceKind::Object) continue;
            ++object;
            if (image.at(x, y) == Rgba8{255, 0, 255, 255}) ++magenta;
        }
    }
    EXPECT_GT(object, 1000);
    EXPECT_GT(magenta, object / 2);
}

}  // namespace
}  // namespace phonglab
