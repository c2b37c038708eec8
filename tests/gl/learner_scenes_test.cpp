// A correct program draws what phonglab draws outside the check too: each exercise's solution,
// run as the learner's program in the demos whose lights it handles (and the default scene),
// against phonglab's own image of the same scene as the exercise shades it.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "exercise/battery.h"
#include "exercise/expected_scene.h"
#include "gl_fixture.h"
#include "image/image_compare.h"
#include "render/render_image.h"
#include "render/scene_renderer.h"
#include "scene/demo_scene.h"
#include "scene/scene_flags.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

struct SolutionScenes {
    const char* exercise;
    const char* vertex;    // tests/data/exercises/, else exercises/ (a starter done already)
    const char* fragment;  // tests/data/exercises/
    // The scenes it is drawn in: "" the default, else a demo's name. A Basic Lighting program
    // lights one point light by lightColor; a Light casters program its one kind of light.
    std::vector<std::string> scenes;
    LearnerConstants constants = kConstantsAsSet;
};

// The Basic Lighting chapter's constants, as the solutions have them (its Gouraud's specular 1).
constexpr LearnerConstants kChapters{0.1f, 1.0f, 0.5f, 32.0f, false};
constexpr LearnerConstants kChaptersGouraud{0.1f, 1.0f, 1.0f, 32.0f, false};

// One point light, not attenuated.
const std::vector<std::string> kOnePointLight = {"",        "guard",     "normal-matrix",
                                                 "gouraud", "materials", "lighting-maps"};

const std::vector<SolutionScenes>& cases() {
    static const std::vector<SolutionScenes> c = {
        {"diffuse",
         "phong.vert",
         "diffuse.frag",
         {"", "guard", "normal-matrix", "gouraud"},
         kChapters},
        {"specular",
         "phong.vert",
         "phong.frag",
         {"", "guard", "normal-matrix", "gouraud"},
         kChapters},
        {"blinn", "phong.vert", "blinn.frag", {"", "normal-matrix", "gouraud"}, kChapters},
        {"view-space", "view_space.vert", "view_space.frag", {"", "normal-matrix"}, kChapters},
        {"gouraud", "gouraud.vert", "gouraud.frag", {"", "gouraud"}, kChaptersGouraud},
        {"materials", "phong.vert", "materials.frag", {"", "guard", "materials", "normal-matrix"}},
        // The maps' programs in scenes without maps too: they read a texel of the material's
        // colour there, and the material's strengths come in the light's terms.
        {"lighting-maps", "maps.vert", "lighting_maps.frag", kOnePointLight},
        {"emission", "maps.vert", "emission.frag", kOnePointLight},
        {"inverted-specular", "maps.vert", "inverted_specular.frag", {"lighting-maps"}},
        {"light-casters-directional",
         "maps.vert",
         "light_casters_directional.frag",
         {"light-casters-directional"}},
        {"light-casters-point",
         "maps.vert",
         "light_casters_point.frag",
         {"light-casters-point", "", "guard", "materials", "lighting-maps"}},
        {"light-casters-spot", "maps.vert", "light_casters_spot.frag", {"light-casters-spot"}},
        {"light-casters-spot-soft",
         "maps.vert",
         "light_casters_spot_soft.frag",
         {"light-casters-spot-soft"}},
        // Its helpers sum whatever lights the scene has: a struct the scene lacks is dark.
        {"multiple-lights",
         "maps.vert",
         "multiple_lights.frag",
         {"multiple-lights", "light-casters-directional", "light-casters-point", "lighting-maps",
          ""}},
    };
    return c;
}

std::string fileFor(const char* name) {
    const std::filesystem::path source(PHONGLAB_SOURCE_DIR);
    const std::filesystem::path data = source / "tests/data/exercises" / name;
    return (std::filesystem::exists(data) ? data : source / "exercises" / name).string();
}

void PrintTo(const SolutionScenes& c, std::ostream* os) {
    *os << c.exercise;
}

class LearnerScenes : public test::GlTestWithParam<SolutionScenes> {};

TEST_P(LearnerScenes, ASolutionDrawsWhatPhonglabDrawsInEachScene) {
    const SolutionScenes& c = GetParam();
    const Exercise e = exercise(c.exercise);
    const LearnerProgram program = LearnerProgram::build({fileFor(c.vertex), fileFor(c.fragment)});
    SceneRenderer renderer;
    for (const std::string& name : c.scenes) {
        SCOPED_TRACE(name.empty() ? "the default scene" : "demo:" + name);
        Scene scene = name.empty() ? Scene{} : demoScene(*demoSceneNamed(name));
        // A third of the demos' size: the crates' mip levels and every term still show.
        scene.width = 320;
        scene.height = 240;
        const Scene expected = expectedScene(e, BatteryScene{name, {}, scene}, c.constants);
        const Image ours = renderImage(renderer, expected);
        const Image theirs = renderImage(renderer, scene, DrawDescription{}.withProgram(program));
        const ImageDifference d = compareImages(theirs, ours);
        // The GL tests' tolerance: both are GL on one driver, the same equations in two
        // programs, their float operations in different orders.
        const bool same = d.maxDiff <= 3 && d.worstMean() <= 0.5;
        EXPECT_TRUE(same) << "max " << d.maxDiff << " at " << d.worstX << "," << d.worstY
                          << ", mean " << d.worstMean() << "; images in "
                          << test::writeArtifacts(std::string("learner-scenes-") + c.exercise +
                                                      "-" + (name.empty() ? "default" : name),
                                                  theirs, ours);
        // Not a blank pair: the objects are lit, so a program that drew nothing would differ.
        EXPECT_GT(compareImages(ours, Image(ours.width(), ours.height(), ours.at(0, 0))).maxDiff,
                  40);
    }
}

INSTANTIATE_TEST_SUITE_P(EachSolution, LearnerScenes, ::testing::ValuesIn(cases()),
                         [](const auto& p) {
                             std::string n = p.param.exercise;
                             for (char& ch : n) {
                                 if (ch == '-') ch = '_';
                             }
                             return n;
                         });

// `lab --exercise NAME` starts in the exercise's own scene: the battery's first, with its maps
// and lights, at the lab's size.
TEST(ExerciseScene, IsTheBatterysFirstSceneAtTheDefaultSize) {
    for (const ExerciseRow& r : exerciseRows()) {
        SCOPED_TRACE(std::string(r.name));
        const Exercise e = exercise(r.name);
        const Scene s = sceneFromArgs(exerciseSceneFlags(e));
        Scene battery = exerciseBattery(e).front().scene;
        EXPECT_EQ(s.width, Scene{}.width);
        battery.width = s.width;
        battery.height = s.height;
        EXPECT_EQ(s.materials, battery.materials);
        EXPECT_EQ(s.lights.size(), battery.lights.size());
        if (r.traits.usesMaps()) {
            EXPECT_FALSE(s.materials.at(0).maps[0].empty());
        }
    }
}

}  // namespace
}  // namespace phonglab
