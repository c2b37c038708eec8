// The check's battery shows each classic mistake: for every exercise, each mistake that touches a
// term of the exercise draws an image outside the thresholds of the right one in at least three
// scenes, so a learner's mistake cannot pass by the battery's luck (the CPU reference, no GL).
#include <string>

#include <gtest/gtest.h>

#include "exercise/expected_scene.h"
#include "reference/reference_check.h"
#include "reference/reference_renderer.h"

namespace phonglab {
namespace {

// Mistakes that change nothing in an exercise, as their rows say (MistakeNeeds): the specular
// ones where there is no specular term; reflect() where Blinn has none; viewPos at the origin
// where view space puts the viewer there anyway.
bool mistakeTouches(const ExerciseTraits& t, Mistake m) {
    const unsigned needs = kMistakes[static_cast<std::size_t>(m)].needs;
    if ((needs & kNeedsSpecular) != 0 && !t.specular) return false;
    if ((needs & kNeedsReflect) != 0 && t.specularModel == SpecularModel::Blinn) return false;
    if ((needs & kNeedsWorldViewer) != 0 && t.space == LightingSpace::View) return false;
    return true;
}

// One case an exercise: each is some 20 s of reference images under the sanitizers, the ten
// together past a case's time limit there.
class ExerciseBattery : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ExerciseBattery, EachMistakeIsVisibleInAtLeastThreeScenes) {
    const std::size_t ei = GetParam();
    const Exercise e(ei);
    // The constants the images are graded at: the chapter's (ambient 0.1, specular 0.5,
    // shininess 32, no guard), or where phonglab sets the uniforms, those as set.
    const LearnerConstants chapter =
        e->traits.setsUniforms() ? kConstantsAsSet : LearnerConstants{};
    const std::vector<BatteryScene> battery = exerciseBattery(e);
    ASSERT_GE(battery.size(), 12u);
    std::vector<ReferenceImage> right;
    for (const BatteryScene& b : battery) {
        right.push_back(renderReference(expectedScene(e, b, chapter)));
    }
    for (std::size_t mi = 1; mi < kMistakes.size(); ++mi) {
        const auto m = static_cast<Mistake>(mi);
        int visible = 0;
        for (std::size_t i = 0; i < battery.size(); ++i) {
            const ReferenceImage wrong = renderReference(expectedScene(e, battery[i], chapter, m));
            visible += withinSpine(compareWithReference(wrong.color, right[i])) ? 0 : 1;
        }
        if (mistakeTouches(e->traits, m)) {
            EXPECT_GE(visible, 3) << e.name() << ", " << kMistakes[mi].name;
        } else {
            // The exemption must be true: the mistake really draws the same images.
            EXPECT_EQ(visible, 0) << e.name() << ", " << kMistakes[mi].name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(EveryExercise, ExerciseBattery,
                         ::testing::Range<std::size_t>(0, exerciseRows().size()),
                         [](const ::testing::TestParamInfo<std::size_t>& p) {
                             std::string name(exerciseRows()[p.param].name);
                             for (char& c : name) {
                                 if (c == '-') c = '_';
                             }
                             return name;
                         });

}  // namespace
}  // namespace phonglab
