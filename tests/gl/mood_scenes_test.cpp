// The Multiple lights chapter's moods (docs/scenes/*.json): each is the exercise's set of lights
// (a directional light, four point lights and a spot light) over its ten cubes, and draws as
// the CPU reference does.
#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "gl/gl_reference.h"
#include "io/scene_file.h"
#include "render/render_image.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using test::describe;

const fs::path kScenes = fs::path(PHONGLAB_SOURCE_DIR) / "docs/scenes";
const std::vector<std::string> kMoods = {"desert", "factory", "horror", "biochemical-lab"};

class MoodScene : public test::GlTestWithParam<std::string> {};

TEST_P(MoodScene, HasTheExercisesLightsAndMatchesTheReference) {
    Scene scene = loadSceneFile(kScenes / (GetParam() + ".json"));
    std::map<LightKind, int> kinds;
    for (const Light& l : scene.lights) ++kinds[l.kind];
    EXPECT_EQ(kinds[LightKind::Directional], 1);
    EXPECT_EQ(kinds[LightKind::Point], 4);
    EXPECT_EQ(kinds[LightKind::Spot], 1);
    EXPECT_EQ(scene.objects.size(), 10u);
    // Smaller than the README's images: the same scene, a quarter of the pixels.
    scene.width = 400;
    scene.height = 300;
    SceneRenderer renderer;
    const auto c = test::expectGlMatchesReference(renderer, scene, "mood-" + GetParam());
    EXPECT_GT(c.object.pixels, 10000u) << describe(c);  // the cubes are in view
    EXPECT_GT(c.lightCube.pixels, 20u) << describe(c);  // and some of the point lights
}

INSTANTIATE_TEST_SUITE_P(Moods, MoodScene, ::testing::ValuesIn(kMoods), [](const auto& p) {
    std::string n = p.param;
    for (char& ch : n) ch = ch == '-' ? '_' : ch;
    return n;
});

// Every scene file in docs/scenes is one of the moods above: a new one gets its test.
TEST(MoodScenes, EveryFileInTheFolderIsTested) {
    int files = 0;
    for (const auto& e : fs::directory_iterator(kScenes)) {
        if (e.path().extension() != ".json") continue;
        const std::string name = e.path().stem().string();
        EXPECT_NE(std::find(kMoods.begin(), kMoods.end(), name), kMoods.end())
            << name << ".json has no test";
        ++files;
    }
    EXPECT_EQ(files, static_cast<int>(kMoods.size()));
}

}  // namespace
}  // namespace phonglab
