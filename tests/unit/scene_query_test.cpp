// The web page's URL as a scene: the command line's flags without dashes, through the schema.
#include <gtest/gtest.h>

#include "scene/scene_flags.h"
#include "scene/scene_query.h"

namespace phonglab {
namespace {

TEST(SceneQuery, ParametersAreTheFlagsWithoutDashes) {
    const QueryScene q =
        sceneFromQuery("?camera=0,0,3&target=0,0,0&shading=gouraud&view=diffuse&size=200x100");
    EXPECT_TRUE(q.errors.empty()) << q.errors.front().message;
    EXPECT_EQ(q.scene.camera.position, glm::vec3(0, 0, 3));
    EXPECT_EQ(q.scene.camera.target, glm::vec3(0, 0, 0));
    EXPECT_EQ(q.scene.shading.evaluate, Evaluate::Vertex);
    EXPECT_EQ(q.scene.shading.view, TermView::Diffuse);
    EXPECT_EQ(q.scene.width, 200);
    EXPECT_EQ(q.scene.height, 100);
    // The same scene as the command line's.
    const Scene cli = sceneFromArgs({"--camera", "0,0,3", "--target", "0,0,0", "--shading",
                                     "gouraud", "--view", "diffuse", "--size", "200x100"});
    EXPECT_EQ(flagsFor(q.scene), flagsFor(cli));
}

TEST(SceneQuery, ABadParameterIsNamedAndTheRestStillApply) {
    const QueryScene q = sceneFromQuery("shininess=-3&ambient=0.3&shinyness=4&light-cubes=maybe");
    ASSERT_EQ(q.errors.size(), 3u);
    EXPECT_EQ(q.errors[0].parameter, "shininess");
    EXPECT_NE(q.errors[0].message.find("--shininess \"-3\": expected"), std::string::npos)
        << q.errors[0].message;
    EXPECT_EQ(q.errors[1].parameter, "shinyness");
    EXPECT_NE(q.errors[1].message.find("did you mean shininess?"), std::string::npos)
        << q.errors[1].message;
    EXPECT_EQ(q.errors[2].parameter, "light-cubes");
    EXPECT_FLOAT_EQ(q.scene.materials[0].ambient, 0.3f);
    EXPECT_EQ(q.scene.materials[0].shininess, Scene{}.materials[0].shininess);
}

TEST(SceneQuery, ParametersThatBreakTheSceneTogetherLeaveOutTheLater) {
    // Each is fine alone; together the camera sits on its target.
    const QueryScene q = sceneFromQuery("camera=1,1,1&target=1,1,1&ambient=0.2");
    ASSERT_EQ(q.errors.size(), 1u);
    EXPECT_EQ(q.errors[0].parameter, "target");
    EXPECT_NE(q.errors[0].message.find("must differ"), std::string::npos) << q.errors[0].message;
    EXPECT_EQ(q.scene.camera.position, glm::vec3(1, 1, 1));
    EXPECT_FLOAT_EQ(q.scene.materials[0].ambient, 0.2f);
    // A camera on the default target, moved by the target after it: fine together.
    EXPECT_TRUE(sceneFromQuery("camera=0.5,0.4,0.9&target=0,0,0").errors.empty());
}

TEST(SceneQuery, ValuesAreDecodedAndSwitchesTakeNoValue) {
    const QueryScene q = sceneFromQuery(
        "light=spot%3Aposition%3D0%2C2%2C0&light=point&no-light-cube&object-color=0.1,0.2,0.3");
    EXPECT_TRUE(q.errors.empty()) << q.errors.front().message;
    ASSERT_EQ(q.scene.lights.size(), 2u);
    EXPECT_EQ(q.scene.lights[0].kind, LightKind::Spot);
    EXPECT_EQ(q.scene.lights[0].position, glm::vec3(0, 2, 0));
    EXPECT_FALSE(q.scene.lightCubes);
    const QueryScene bad = sceneFromQuery("no-light-cube=1&camera");
    ASSERT_EQ(bad.errors.size(), 2u);
    EXPECT_NE(bad.errors[0].message.find("takes no value"), std::string::npos);
    EXPECT_NE(bad.errors[1].message.find("needs a value: camera=X,Y,Z"), std::string::npos)
        << bad.errors[1].message;
}

TEST(SceneQuery, ThePagesOwnParametersAreSetAside) {
    constexpr std::string_view page[] = {"hide-panel"};
    const QueryScene q = sceneFromQuery("hide-panel=1&size=64x32", page);
    EXPECT_TRUE(q.errors.empty());
    ASSERT_EQ(q.page.size(), 1u);
    EXPECT_EQ(q.page[0], (std::pair<std::string, std::string>{"hide-panel", "1"}));
    EXPECT_EQ(q.scene.width, 64);
}

TEST(SceneQuery, QueryForGivesTheSceneBack) {
    const Scene s = sceneFromArgs({"--light", "spot:position=0,2,0:direction=0,-1,0", "--light",
                                   "directional", "--shading", "blinn", "--view", "specular",
                                   "--background", "0.1,0.2,0.3", "--shininess", "7"});
    const std::string q = queryFor(s);
    EXPECT_EQ(q.find(' '), std::string::npos) << q;
    const QueryScene back = sceneFromQuery(q);
    EXPECT_TRUE(back.errors.empty()) << back.errors.front().message;
    EXPECT_EQ(flagsFor(back.scene), flagsFor(s));
}

TEST(SceneQuery, PercentCoding) {
    EXPECT_EQ(percentDecode("a%20b+c%3d%zz%4"), "a b c=%zz%4");
    EXPECT_EQ(percentEncode("spot:position=0,2,0 x"), "spot:position%3D0,2,0%20x");
}

}  // namespace
}  // namespace phonglab
