// The Light casters and Multiple lights demos against the chapters' own values, written out here
// from the chapters' programs (LearnOpenGL's 5.1 to 5.4 and 6), not from phonglab's tables: a
// constant wrong in the demo and the reference alike still fails here.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lighting/learner_lights.h"
#include "scene/demo_scene.h"
#include "scene/lighting_frame.h"

namespace phonglab {
namespace {

// The chapters' cubePositions and pointLightPositions, as their code lists them.
const std::vector<glm::vec3> kCubePositions = {
    {0.0f, 0.0f, 0.0f},   {2.0f, 5.0f, -15.0f}, {-1.5f, -2.2f, -2.5f}, {-3.8f, -2.0f, -12.3f},
    {2.4f, -0.4f, -3.5f}, {-1.7f, 3.0f, -7.5f}, {1.3f, -2.0f, -2.5f},  {1.5f, 2.0f, -2.5f},
    {1.5f, 0.2f, -1.5f},  {-1.3f, 1.0f, -1.5f}};
const std::vector<glm::vec3> kPointLightPositions = {
    {0.7f, 0.2f, 2.0f}, {2.3f, -3.3f, -4.0f}, {-4.0f, 2.0f, -12.0f}, {0.0f, 0.0f, -3.0f}};

// One light as the chapter's setVec3/setFloat calls give it.
struct ChapterLight {
    LightKind kind;
    float ambient, diffuse, specular;
    glm::vec3 positionOrDirection;     // a directional light's direction, a point light's place
    bool attenuated;                   // 1, 0.09, 0.032
    float inner = 0.0f, outer = 0.0f;  // a spot's cut-offs, degrees
    AmbientFalloff ambientFalloff = AmbientFalloff::Attenuated;
};

struct ChapterScene {
    const char* demo;
    std::vector<ChapterLight> lights;
    std::size_t lightCubes;  // the lamps the chapter draws
};

const std::vector<ChapterScene>& chapterScenes() {
    static const std::vector<ChapterScene> scenes = [] {
        std::vector<ChapterScene> out = {
            {"light-casters-directional",
             {{LightKind::Directional, 0.2f, 0.5f, 1.0f, {-0.2f, -1.0f, -0.3f}, false}},
             0},
            {"light-casters-point",
             {{LightKind::Point, 0.2f, 0.5f, 1.0f, {1.2f, 1.0f, 2.0f}, true}},
             1},
            // 5.3 leaves the ambient out of the attenuation; its edge is the one cut-off.
            {"light-casters-spot",
             {{LightKind::Spot, 0.1f, 0.8f, 1.0f, {}, true, 12.5f, 12.5f, AmbientFalloff::None}},
             0},
            {"light-casters-spot-soft",
             {{LightKind::Spot, 0.1f, 0.8f, 1.0f, {}, true, 12.5f, 17.5f}},
             0},
        };
        ChapterScene six{
            "multiple-lights",
            {{LightKind::Directional, 0.05f, 0.4f, 0.5f, {-0.2f, -1.0f, -0.3f}, false}},
            4};
        for (const glm::vec3& p : kPointLightPositions) {
            six.lights.push_back({LightKind::Point, 0.05f, 0.8f, 1.0f, p, true});
        }
        six.lights.push_back({LightKind::Spot,
                              0.0f,
                              1.0f,
                              1.0f,
                              {},
                              true,
                              12.5f,
                              15.0f,
                              AmbientFalloff::AttenuatedAndCone});
        out.push_back(six);
        return out;
    }();
    return scenes;
}

class ChapterScenes : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ChapterScenes, AreTheChaptersCratesCameraAndMaterial) {
    const ChapterScene& c = chapterScenes()[GetParam()];
    const Scene s = demoScene(demoSceneFor(c.demo));
    EXPECT_EQ(s.width, 800);
    EXPECT_EQ(s.height, 600);
    EXPECT_EQ(s.camera.position, glm::vec3(0.0f, 0.0f, 3.0f));
    EXPECT_EQ(glm::normalize(s.camera.target - s.camera.position), glm::vec3(0.0f, 0.0f, -1.0f));
    EXPECT_EQ(s.camera.fovDegrees, 45.0f);
    EXPECT_EQ(s.camera.nearPlane, 0.1f);
    EXPECT_EQ(s.camera.farPlane, 100.0f);
    EXPECT_EQ(s.background, glm::vec3(0.1f));
    ASSERT_EQ(s.objects.size(), kCubePositions.size());
    for (std::size_t i = 0; i < kCubePositions.size(); ++i) {
        EXPECT_EQ(s.objects[i].translate, kCubePositions[i]) << "crate " << i;
        EXPECT_FLOAT_EQ(s.objects[i].rotate.degrees, 20.0f * static_cast<float>(i));
        EXPECT_EQ(s.objects[i].rotate.axis, glm::vec3(1.0f, 0.3f, 0.5f));
        EXPECT_EQ(s.objects[i].scale, glm::vec3(1.0f));
        EXPECT_EQ(s.objects[i].material, 0);
    }
    const MaterialSpec& m = s.materials.at(0);
    EXPECT_EQ(m.shininess, 32.0f);
    // The strengths are the light's: the chapter multiplies the texels by light.ambient and co.
    EXPECT_EQ(m.ambient, 1.0f);
    EXPECT_EQ(m.diffuse, 1.0f);
    EXPECT_EQ(m.specular, 1.0f);
    EXPECT_FALSE(m.map(MapSlot::Diffuse).empty());
    EXPECT_FALSE(m.map(MapSlot::Specular).empty());
}

TEST_P(ChapterScenes, AreTheChaptersLights) {
    const ChapterScene& c = chapterScenes()[GetParam()];
    const Scene s = demoScene(demoSceneFor(c.demo));
    ASSERT_EQ(s.lights.size(), c.lights.size()) << c.demo;
    for (std::size_t i = 0; i < c.lights.size(); ++i) {
        const ChapterLight& want = c.lights[i];
        const Light& l = s.lights[i];
        SCOPED_TRACE(std::string(c.demo) + ", light " + std::to_string(i));
        EXPECT_EQ(l.kind, want.kind);
        EXPECT_EQ(l.ambient.value_or(glm::vec3(-1.0f)), glm::vec3(want.ambient));
        EXPECT_EQ(l.diffuse.value_or(glm::vec3(-1.0f)), glm::vec3(want.diffuse));
        EXPECT_EQ(l.specular.value_or(glm::vec3(-1.0f)), glm::vec3(want.specular));
        if (want.kind == LightKind::Directional) {
            EXPECT_EQ(effectiveLightDirection(s, i), want.positionOrDirection);
        }
        if (want.kind == LightKind::Point) {
            EXPECT_EQ(effectiveLightPosition(s, i), want.positionOrDirection);
        }
        if (want.kind == LightKind::Spot) {
            // The flashlight: camera.Position and camera.Front.
            EXPECT_EQ(effectiveLightPosition(s, i), glm::vec3(0.0f, 0.0f, 3.0f));
            EXPECT_EQ(glm::normalize(effectiveLightDirection(s, i)), glm::vec3(0.0f, 0.0f, -1.0f));
            EXPECT_EQ(l.cutoffDegrees, glm::vec2(want.inner, want.outer));
        }
        if (want.kind != LightKind::Directional) {
            EXPECT_EQ(l.attenuation, want.attenuated ? glm::vec3(1.0f, 0.09f, 0.032f)
                                                     : glm::vec3(1.0f, 0.0f, 0.0f));
            EXPECT_EQ(l.ambientFalloff, want.ambientFalloff);
        }
    }
    // The lamps as the frame draws them: the point lights', none at the eye.
    EXPECT_EQ(lightingFrame(s).lightCubes.size(), c.lightCubes) << c.demo;
}

INSTANTIATE_TEST_SUITE_P(All, ChapterScenes, ::testing::Range<std::size_t>(0, 5),
                         [](const auto& p) {
                             std::string n(chapterScenes()[p.param].demo);
                             for (char& ch : n)
                                 if (ch == '-') ch = '_';
                             return n;
                         });

// The flashlight follows the camera wherever it goes (--camera, the lab's flying).
TEST(Flashlight, FollowsTheCamera) {
    Scene s = demoScene(demoSceneFor("light-casters-spot"));
    s.camera.position = {1.0f, 2.0f, 4.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    EXPECT_EQ(effectiveLightPosition(s, 0), s.camera.position);
    EXPECT_EQ(effectiveLightDirection(s, 0), s.camera.target - s.camera.position);
    s.lights[0].followCamera = false;
    EXPECT_EQ(effectiveLightPosition(s, 0), s.lights[0].position);
    EXPECT_EQ(effectiveLightDirection(s, 0), s.lights[0].direction);
}

// The learner's light structs: dirLight, pointLights[i] and spotLight are the scene's lights of
// their kind in order, light is light 0, and one the scene lacks is none.
TEST(LearnerLights, EachStructIsTheScenesLightOfItsKind) {
    const std::vector<LightKind> kinds = {LightKind::Directional, LightKind::Point, LightKind::Spot,
                                          LightKind::Point};
    EXPECT_EQ(learnerLightIndex(*learnerLightStruct("light"), 0, kinds), 0u);
    EXPECT_EQ(learnerLightIndex(*learnerLightStruct("dirLight"), 0, kinds), 0u);
    EXPECT_EQ(learnerLightIndex(*learnerLightStruct("pointLights"), 0, kinds), 1u);
    EXPECT_EQ(learnerLightIndex(*learnerLightStruct("pointLights"), 1, kinds), 3u);
    EXPECT_EQ(learnerLightIndex(*learnerLightStruct("pointLights"), 2, kinds), std::nullopt);
    EXPECT_EQ(learnerLightIndex(*learnerLightStruct("spotLight"), 0, kinds), 2u);
    EXPECT_EQ(learnerLightStruct("lights"), nullptr);
    EXPECT_EQ(learnerLightName(kinds, 0), "dirLight");
    EXPECT_EQ(learnerLightName(kinds, 3), "pointLights[1]");
    EXPECT_EQ(learnerLightName(kinds, 2), "spotLight");
    // One light is the earlier chapters' `light`; a second sun has no struct of its own.
    EXPECT_EQ(learnerLightName(std::vector<LightKind>{LightKind::Spot}, 0), "light");
    EXPECT_EQ(
        learnerLightName(std::vector<LightKind>{LightKind::Directional, LightKind::Directional}, 1),
        "light");
}

}  // namespace
}  // namespace phonglab
