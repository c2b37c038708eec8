// The lab's keys change what the help says they change; reset brings back the chapter.
// GLFW must not include GL headers of its own: libepoxy provides GL.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "app/key_bindings.h"
#include "app/lab_panel.h"

namespace phonglab {
namespace {

TEST(KeyBindings, NumberKeysPickTheShadingModel) {
    LabState s;
    LabRequests r;
    EXPECT_TRUE(applyKeyPress(GLFW_KEY_2, s, r));
    EXPECT_EQ(shorthandOf(s.scene.shading), "gouraud");
    applyKeyPress(GLFW_KEY_3, s, r);
    EXPECT_EQ(shorthandOf(s.scene.shading), "blinn");
    applyKeyPress(GLFW_KEY_4, s, r);
    EXPECT_EQ(shorthandOf(s.scene.shading), "flat");
    applyKeyPress(GLFW_KEY_5, s, r);
    EXPECT_EQ(shorthandOf(s.scene.shading), "custom");
    EXPECT_EQ(s.scene.shading.normals, NormalSource::Interpolated) << "flat's face normals undone";
    applyKeyPress(GLFW_KEY_1, s, r);
    EXPECT_EQ(s.scene.shading.model, LightingModel::Chapter);
    EXPECT_EQ(shorthandOf(s.scene.shading), "phong");
}

TEST(KeyBindings, TogglesAndRequests) {
    LabState s;
    LabRequests r;
    applyKeyPress(GLFW_KEY_V, s, r);
    EXPECT_EQ(s.scene.shading.space, LightingSpace::View);
    applyKeyPress(GLFW_KEY_N, s, r);
    EXPECT_FALSE(s.scene.shading.normalMatrix);
    applyKeyPress(GLFW_KEY_G, s, r);
    EXPECT_FALSE(s.scene.shading.specularGuard);
    applyKeyPress(GLFW_KEY_L, s, r);
    EXPECT_FALSE(s.scene.lightCubes);
    applyKeyPress(GLFW_KEY_P, s, r);
    EXPECT_TRUE(s.animation.playing);
    EXPECT_TRUE(s.animation.onPath);
    applyKeyPress(GLFW_KEY_TAB, s, r);
    EXPECT_FALSE(s.view.showPanel);
    applyKeyPress(GLFW_KEY_F1, s, r);
    EXPECT_TRUE(s.view.showHelp);
    applyKeyPress(GLFW_KEY_C, s, r);
    EXPECT_EQ(s.cameraMode, CameraMode::Orbit);
    EXPECT_FALSE(r.screenshot || r.quit || r.copyCommand || r.reset);
    applyKeyPress(GLFW_KEY_F12, s, r);
    applyKeyPress(GLFW_KEY_ESCAPE, s, r);
    applyKeyPress(GLFW_KEY_K, s, r);
    applyKeyPress(GLFW_KEY_R, s, r);
    EXPECT_TRUE(r.screenshot && r.quit && r.copyCommand && r.reset);
    applyKeyPress(GLFW_KEY_M, s, r);
    EXPECT_EQ(s.scene.objects[0].mesh, meshSpecOf("sphere"));
    EXPECT_FALSE(r.saveScene);
    EXPECT_TRUE(applyKeyPress(GLFW_KEY_S, s, r, GLFW_MOD_CONTROL));
    EXPECT_TRUE(r.saveScene);
    EXPECT_FALSE(applyKeyPress(GLFW_KEY_Q, s, r));
}

TEST(KeyBindings, TAndXStepThroughTheViewsAndTheMistakesAndComeBack) {
    LabState s;
    LabRequests r;
    applyKeyPress(GLFW_KEY_T, s, r);
    EXPECT_EQ(s.scene.shading.view, TermView::Ambient);
    for (std::size_t i = 1; i < kTermViews.size(); ++i) applyKeyPress(GLFW_KEY_T, s, r);
    EXPECT_EQ(s.scene.shading.view, TermView::Lit);
    applyKeyPress(GLFW_KEY_X, s, r);
    EXPECT_EQ(s.scene.shading.mistake, Mistake::NoNormalMatrix);
    for (std::size_t i = 1; i < kMistakes.size(); ++i) applyKeyPress(GLFW_KEY_X, s, r);
    EXPECT_EQ(s.scene.shading.mistake, Mistake::None);
}

TEST(KeyBindings, ISwitchesTheInspectToolAndBTheSplitView) {
    LabState s;
    LabRequests r;
    applyKeyPress(GLFW_KEY_I, s, r);
    EXPECT_TRUE(s.inspectTool);
    applyKeyPress(GLFW_KEY_B, s, r);
    EXPECT_TRUE(s.split.on);
    EXPECT_EQ(shorthandOf(s.split.right), "gouraud");  // exercise 4 beside phong, to start
}

TEST(KeyBindings, CameraResetKeepsEverythingElseAndFramingThePathShowsIt) {
    LabState s;
    s.scene.camera.position = {9, 9, 9};
    s.scene.materials[0].shininess = 4.0f;
    s.lastCommand = "phonglab render ...";
    resetCamera(s);
    EXPECT_EQ(s.scene.camera, Camera{});
    EXPECT_EQ(s.scene.materials[0].shininess, 4.0f);
    EXPECT_TRUE(s.lastCommand.empty()) << "the copied command was of the old view";
    framePath(s);
    EXPECT_TRUE(s.scene.lightPath);
    EXPECT_EQ(s.cameraMode, CameraMode::Orbit);
    // The path (x from -1 to 3 at the light's height range) is in front of the camera.
    EXPECT_EQ(s.scene.camera.target.x, 1.0f);
    EXPECT_GT(s.scene.camera.position.z, s.scene.lights[0].position.z + 3.0f);
}

TEST(KeyBindings, TheHelpGuidesEachExerciseByItsKeys) {
    ASSERT_EQ(exerciseGuides().size(), 4u);
    const char* keys[] = {"P", "T", "V", "2"};
    for (std::size_t i = 0; i < 4; ++i) {
        const ExerciseGuide& g = exerciseGuides()[i];
        EXPECT_EQ(g.exercise.substr(0, 1), std::to_string(i + 1));
        EXPECT_NE(g.how.find(std::string(keys[i]) + " "), std::string_view::npos) << g.how;
    }
}

TEST(KeyBindings, ResetRestoresTheChapterButKeepsTheWindowSize) {
    LabState s;
    s.scene.width = 1234;
    s.scene.height = 567;
    s.scene.materials[0].shininess = 2.0f;
    applyShorthand(s.scene.shading, kShadingShorthands[3]);
    s.animation.playing = true;
    s.lastCommand = "phonglab render -o phonglab.png --shininess 2";
    s.inspect = InspectedPoint{0, {0.5f, 0.0f, 0.0f}};
    resetToChapterDefaults(s);
    EXPECT_EQ(s.scene.materials[0].shininess, 32.0f);
    EXPECT_TRUE(s.lastCommand.empty()) << "a status line of what was before the reset";
    EXPECT_FALSE(s.inspect.has_value());
    EXPECT_EQ(shorthandOf(s.scene.shading), "phong");
    EXPECT_FALSE(s.animation.playing);
    EXPECT_EQ(s.scene.width, 1234);
}

TEST(KeyBindings, TheHelpListsEveryOneShotKey) {
    std::string all;
    for (const KeyBinding& k : keyBindings()) all += std::string(k.keys) + "|";
    for (const char* key : {"1 2 3 4 5", "V", "T", "X",   "I",     "B",     "N",
                            "G",         "L", "P", "C",   "R",     "Tab",   "F1",
                            "F12",       "M", "K", "Esc", "W / S", "A / D", "Space / Left Ctrl"}) {
        EXPECT_NE(all.find(std::string(key) + "|"), std::string::npos) << key;
    }
}

TEST(NormalMatrixErrorFigure, ZeroOnTheCubesFacesNonZeroOnTheSphere) {
    Scene s;
    EXPECT_NEAR(normalMatrixError(s, builtInMesh(s.objects[0].mesh)).allDirectionsDegrees, 0.0f,
                1e-3f);
    s.objects[0].scale = {0.6f, 1.4f, 1.6f};
    const NormalMatrixError e = normalMatrixError(s, builtInMesh(s.objects[0].mesh));
    // Axis-aligned face normals survive a scale applied before the rotation (T * R * S) ...
    EXPECT_NEAR(e.drawnMeshDegrees, 0.0f, 1e-3f);
    // ... but a corner direction (1,1,1) is tilted: mat3 gives (0.6,1.4,1.6), the normal
    // matrix (1/0.6,1/1.4,1/1.6); their angle is about 45 degrees.
    EXPECT_GT(e.allDirectionsDegrees, 30.0f);
    EXPECT_LT(e.allDirectionsDegrees, 60.0f);
    // The sphere has such directions among its own normals.
    s.objects[0].mesh = meshSpecOf("sphere");
    EXPECT_GT(normalMatrixError(s, builtInMesh(s.objects[0].mesh)).drawnMeshDegrees, 30.0f);
    EXPECT_LE(normalMatrixError(s, builtInMesh(s.objects[0].mesh)).drawnMeshDegrees,
              normalMatrixError(s, builtInMesh(s.objects[0].mesh)).allDirectionsDegrees + 5.0f);
}

}  // namespace
}  // namespace phonglab
