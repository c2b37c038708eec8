// The lab's keys change what the help says they change; reset brings back the chapter.
// GLFW must not include GL headers of its own: libepoxy provides GL.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "app/lab_panel.h"
#include "lab/key_bindings.h"
#include "lab/lab_controller.h"
#include "lighting/term_view.h"
#include "scene/demo_scene.h"

namespace phonglab {
namespace {

// F1's help names every term view T steps through (uv and the maps' views too), from the views'
// own table: a new view is listed without an edit here.
TEST(KeyBindings, TheHelpListsEveryTermView) {
    const auto t = std::find_if(keyBindings().begin(), keyBindings().end(),
                                [](const KeyBinding& k) { return k.keys == "T"; });
    ASSERT_NE(t, keyBindings().end());
    for (const std::string_view name : kTermViewNames) {
        EXPECT_NE(t->action.find(name), std::string_view::npos) << name << ": " << t->action;
    }
}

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

// Each demo's note names the keys that show it; in the Materials chapter's scene P runs the
// light's colour and leaves the light where the chapter has it (off exercise 1's path).
TEST(KeyBindings, EachDemoNamesItsKeysAndPlayRunsTheMaterialsLightsColourInPlace) {
    for (std::size_t d = 0; d < kDemoScenes.size(); ++d) {
        LabState s;
        openDemoScene(s, d);
        EXPECT_NE(s.lastNote.find(std::string("Press ") + std::string(kDemoScenes[d].keys)),
                  std::string::npos)
            << s.lastNote;
    }
    LabState s;
    LabRequests r;
    openDemoScene(s, *demoSceneNamed("materials"));
    ASSERT_TRUE(s.scene.lightColorAnimation);
    const glm::vec3 where = s.scene.lights[0].position;
    applyKeyPress(GLFW_KEY_P, s, r);
    EXPECT_TRUE(s.animation.playing);
    EXPECT_FALSE(s.animation.onPath) << "the chapter's light does not move";
    advanceLightClock(s, 0.5);
    EXPECT_GT(s.scene.colorTime, 0.0f);
    EXPECT_FALSE(s.scene.time.has_value());
    EXPECT_EQ(s.scene.lights[0].position, where);
    applyKeyPress(GLFW_KEY_P, s, r);
    EXPECT_FALSE(s.animation.playing);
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

TEST(KeyBindings, ResetRestoresTheChapterButKeepsTheWindowSizeAndYourProgram) {
    LabState s;
    s.scene.program = LearnerShaderFiles{"mine.vert", "mine.frag"};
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
    ASSERT_TRUE(s.scene.program.has_value()) << "a reset of the scene dropped the learner's work";
    EXPECT_EQ(s.scene.program->fragment, "mine.frag");
}

// A key press as GLFW reports it.
struct Press {
    int key;
    int mods;
    friend bool operator==(const Press&, const Press&) = default;
};

// Everything of the lab's state and requests that a key press could change, to compare.
auto everything(const LabState& s, const LabRequests& r) {
    return std::tuple(s.scene, s.animation.onPath, s.animation.playing, s.animation.speed,
                      s.animation.time, s.view.showPanel, s.view.showHelp, s.view.msaa,
                      s.view.vsync, s.wireframe, s.cameraMode, s.inspectTool, s.split.on,
                      s.split.divider, s.split.right, s.split.difference, s.split.amplify,
                      s.inspect.has_value(), s.lastScreenshot, s.lastCommand, s.lastSceneFile,
                      s.lastError, r.screenshot, r.saveScene, r.copyCommand, r.reset, r.resetCamera,
                      r.framePath, r.quit, r.sideView);
}

// Whether `press` changes anything in the default state after the presses `before`.
bool changes(const Press& press, const std::vector<Press>& before = {}) {
    LabState s;
    LabRequests r;
    for (const Press& p : before) applyKeyPress(p.key, s, r, p.mods);
    r = LabRequests{};
    const auto was = everything(s, r);
    applyKeyPress(press.key, s, r, press.mods);
    return everything(s, r) != was;
}

std::vector<std::string_view> splitOn(std::string_view text, std::string_view separator) {
    std::vector<std::string_view> out;
    for (std::size_t start = 0;;) {
        const std::size_t at = text.find(separator, start);
        if (at == std::string_view::npos) {
            out.push_back(text.substr(start));
            return out;
        }
        out.push_back(text.substr(start, at - start));
        start = at + separator.size();
    }
}

// The names in one entry of the help: "W / S" and "1 2 3 4 5" are several keys, "Left Ctrl" one.
std::vector<std::string_view> keyNames(std::string_view keys) {
    std::vector<std::string_view> out;
    for (const std::string_view piece : splitOn(keys, " / ")) {
        const std::vector<std::string_view> words = splitOn(piece, " ");
        if (std::all_of(words.begin(), words.end(),
                        [](std::string_view w) { return w.size() == 1; })) {
            out.insert(out.end(), words.begin(), words.end());
        } else {
            out.push_back(piece);
        }
    }
    return out;
}

// The GLFW key a name of the help stands for ("T", "5", "F12", "Tab", "Left Ctrl"); nullopt for
// a name this test cannot read, which fails the test rather than being skipped.
std::optional<int> glfwKeyNamed(std::string_view name) {
    if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
    if (name.size() > 1 && name[0] == 'F' &&
        name.find_first_not_of("0123456789", 1) == std::string_view::npos) {
        int n = 0;
        for (const char c : name.substr(1)) n = n * 10 + (c - '0');
        return GLFW_KEY_F1 + n - 1;
    }
    static constexpr std::pair<std::string_view, int> kNamed[] = {
        {"Tab", GLFW_KEY_TAB},
        {"Esc", GLFW_KEY_ESCAPE},
        {"Space", GLFW_KEY_SPACE},
        {"Left Ctrl", GLFW_KEY_LEFT_CONTROL},
        {"Shift (held)", GLFW_KEY_LEFT_SHIFT},
    };
    for (const auto& [text, key] : kNamed) {
        if (text == name) return key;
    }
    return std::nullopt;
}

// The keys the camera reads while they are held (lab_app.cpp's camera input): a press of one
// means nothing to applyKeyPress (key_bindings.h).
constexpr std::array<int, 7> kHeldKeys = {GLFW_KEY_W,         GLFW_KEY_A,     GLFW_KEY_S,
                                          GLFW_KEY_D,         GLFW_KEY_SPACE, GLFW_KEY_LEFT_CONTROL,
                                          GLFW_KEY_LEFT_SHIFT};

// The help's table against the handler itself: each key it lists as a press does something,
// each held key it lists and every key it does not list does nothing.
TEST(KeyBindings, EveryKeyOfTheHelpDoesSomethingAndNoOtherKeyDoesAnything) {
    std::vector<Press> oneShot;
    std::vector<int> heldListed;
    for (const KeyBinding& b : keyBindings()) {
        for (std::string_view name : keyNames(b.keys)) {
            // The mouse's entries: the camera's, not keys.
            if (name.find("mouse") != std::string_view::npos || name == "Scroll") continue;
            int mods = 0;
            if (name.substr(0, 5) == "Ctrl+") {
                mods = GLFW_MOD_CONTROL;
                name.remove_prefix(5);
            }
            const std::optional<int> key = glfwKeyNamed(name);
            if (!key) {
                ADD_FAILURE() << "\"" << name << "\" in \"" << b.keys << "\" is not a key";
                continue;
            }
            if (mods == 0 &&
                std::find(kHeldKeys.begin(), kHeldKeys.end(), *key) != kHeldKeys.end()) {
                heldListed.push_back(*key);
            } else {
                oneShot.push_back({*key, mods});
            }
        }
    }
    for (const int held : kHeldKeys) {
        EXPECT_TRUE(std::find(heldListed.begin(), heldListed.end(), held) != heldListed.end())
            << "held key " << held << " is not in the help";
    }
    ASSERT_FALSE(oneShot.empty());
    for (const Press& p : oneShot) {
        LabState s;
        LabRequests r;
        EXPECT_TRUE(applyKeyPress(p.key, s, r, p.mods)) << p.key << " mods " << p.mods;
        // In the default state, or after one other key: 1 picks phong, which is the default.
        bool does = changes(p);
        for (const Press& other : oneShot) does = does || (other != p && changes(p, {other}));
        EXPECT_TRUE(does) << "key " << p.key << " mods " << p.mods << " changes nothing";
    }
    for (int key = GLFW_KEY_SPACE; key <= GLFW_KEY_LAST; ++key) {
        for (const int mods : {0, GLFW_MOD_CONTROL}) {
            const Press p{key, mods};
            if (std::find(oneShot.begin(), oneShot.end(), p) != oneShot.end()) continue;
            LabState s;
            LabRequests r;
            EXPECT_FALSE(applyKeyPress(key, s, r, mods)) << key << " mods " << mods;
            EXPECT_FALSE(changes(p)) << "key " << key << " mods " << mods << " is not in the help";
        }
    }
}

}  // namespace
}  // namespace phonglab
