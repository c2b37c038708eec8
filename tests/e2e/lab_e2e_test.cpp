// The lab in a real window under Xvfb, driven by real X input events.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "cli/scene_flags.h"
#include "e2e/x_session.h"
#include "exercise/battery.h"
#include "geometry/cube.h"
#include "image/heat_map.h"
#include "image/image_compare.h"
#include "image/png_io.h"
#include "lab/panel_sections.h"
#include "scene/demo_scene.h"
#include "support/lab_note_cases.h"
#include "support/reference_check.h"
#include "support/run_process.h"
#include "support/screen_angles.h"
#include "support/test_folder.h"
#include "support/view_gestures.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A scene with a large highlight, so that switching phong to gouraud changes a lot.
const std::vector<std::string> kSceneFlags = {"--camera",    "0.4,0.9,3",   "--target",    "0,0,0",
                                              "--light-pos", "0.2,0.5,1.3", "--shininess", "8"};

fs::path freshDir(const std::string& name) {
    return test::freshTestFolder("e2e-" + name);
}

std::vector<std::string> withSize(const std::string& size, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = kSceneFlags;
    args.push_back("--size");
    args.push_back(size);
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

// The scene `render` draws of these flags; a "--scene demo:NAME" among them is the demo's.
Scene sceneFor(const std::vector<std::string>& flags) {
    std::vector<std::string> rest;
    Scene base;
    for (std::size_t i = 0; i < flags.size(); ++i) {
        if (flags[i] == "--scene" && i + 1 < flags.size()) {
            const std::string name = flags[++i].substr(kDemoPrefix.size());
            base = demoScene(demoSceneFor(name));
        } else {
            rest.push_back(flags[i]);
        }
    }
    return sceneFromArgs(rest, base);
}

Image renderWithCli(const std::vector<std::string>& flags, const fs::path& dir) {
    std::vector<std::string> args = {"render", "-o", (dir / "render.png").string()};
    args.insert(args.end(), flags.begin(), flags.end());
    const auto r = test::runPhonglab(args);
    if (r.exitCode != 0) throw std::runtime_error("render failed: " + r.err);
    return readPng(dir / "render.png");
}

// Screenshot against `phonglab render` of the same flags, on interior pixels (the spine's
// tolerance): the same renderer must give the same image in the window.
void expectMatchesRender(const Image& shot, const std::vector<std::string>& flags,
                         const fs::path& dir, const std::string& label) {
    const Image rendered = renderWithCli(flags, dir);
    ASSERT_EQ(shot.width(), rendered.width());
    ASSERT_EQ(shot.height(), rendered.height());
    const ReferenceImage ref = renderReference(sceneFor(flags));
    ReferenceImage asExpected{rendered, ref.surfaces, ref.ties};
    const auto c = test::compareWithReference(shot, asExpected);
    EXPECT_GT(c.object.pixels, 2000u) << test::describe(c);
    if (!test::withinSpine(c)) {
        const std::string where = test::writeArtifacts("lab-" + label, shot, rendered);
        ADD_FAILURE() << label << ": " << test::describe(c) << " images in " << where;
    }
}

class LabE2E : public ::testing::Test {
  protected:
    // The window as the X server shows it, captured with ImageMagick's `import`.
    Image grabWindow(const std::string& name) {
        const auto grab = test::runProcess("/usr/bin/import",
                                           {"-window", window_, (dir_ / (name + ".png")).string()},
                                           {"DISPLAY=" + x_.display()});
        if (grab.exitCode != 0) throw std::runtime_error("import failed: " + grab.err);
        return readPng(dir_ / (name + ".png"));
    }
    // With the panel hidden, the window shows exactly what F12 saved: the window is not blank,
    // not stale, and draws through the same renderer.
    void expectWindowShows(const Image& shot, const std::string& name) {
        const Image window = grabWindow(name);
        ASSERT_EQ(window.width(), shot.width());
        ASSERT_EQ(window.height(), shot.height());
        const ImageDifference d = compareImages(window, shot);
        if (d.maxDiff > 1) test::writeArtifacts("lab-" + name, window, shot);
        EXPECT_LE(d.maxDiff, 1) << name << " at " << d.worstX << "," << d.worstY;
    }

    void start(const std::string& name, const std::vector<std::string>& args) {
        dir_ = freshDir(name);
        lab_ = std::make_unique<test::LabProcess>(x_.display(), args, dir_);
        window_ = lab_->waitForWindow(20s);
        ASSERT_FALSE(window_.empty()) << "the lab window never appeared: " << lab_->output();
        // No window manager: keyboard focus follows the pointer, so put it over the 3D view.
        pointAt(390, 290);
        waitFrames(3);
    }

    // The value of the lab's "@key" state line, empty until the lab has written it.
    std::string state(const std::string& key) {
        std::ifstream in(dir_ / "layout.txt");
        const std::string prefix = "@" + key + "\t";
        for (std::string line; std::getline(in, line);) {
            if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
        }
        return {};
    }
    // Waits until `holds` is true of the "@key" line; a failure says what was waited for.
    template <typename Holds>
    void waitForState(const std::string& key, Holds holds, const std::string& what) {
        const auto deadline = std::chrono::steady_clock::now() + 10s;
        std::string value;
        while (std::chrono::steady_clock::now() < deadline) {
            value = state(key);
            if (!value.empty() || key == "active" || key == "hovered") {
                if (holds(value)) return;
            }
            if (lab_->waitForExit(0s)) break;
            std::this_thread::sleep_for(10ms);
        }
        FAIL() << "waited for " << what << "; @" << key << " is '" << value << "'";
    }
    void waitForStateEquals(const std::string& key, const std::string& value) {
        waitForState(
            key, [&](const std::string& v) { return v == value; }, key + " " + value);
    }
    long frame() {
        const std::string f = state("frame");
        return f.empty() ? -1 : std::stol(f);
    }
    // Waits until n more frames have been drawn: input sent before now has been seen.
    void waitFrames(int n) {
        const long from = frame();
        waitForState(
            "frame", [&](const std::string& v) { return std::stol(v) >= from + n; },
            std::to_string(n) + " frames");
    }
    glm::vec3 cameraPosition() {
        std::istringstream r(state("camera"));
        glm::vec3 p(0.0f);
        r >> p.x >> p.y >> p.z;
        return p;
    }
    // Holds `key` until the camera has moved `distance` from where it was.
    void holdUntilCameraMoves(const std::string& key, float distance) {
        const glm::vec3 start = cameraPosition();
        ASSERT_TRUE(lab_->xdotool({"keydown", key}));
        waitForState(
            "camera",
            [&](const std::string&) { return glm::length(cameraPosition() - start) >= distance; },
            "the camera to move " + std::to_string(distance));
        ASSERT_TRUE(lab_->xdotool({"keyup", key}));
        // Until the lab has seen the key go up: the camera still for two frames running (under
        // load the release can come frames later, and a screenshot then and the window after it
        // would show two places).
        const auto deadline = std::chrono::steady_clock::now() + 10s;
        std::string was = state("camera");
        for (;;) {
            waitFrames(2);
            const std::string now = state("camera");
            if (now == was || std::chrono::steady_clock::now() > deadline) break;
            was = now;
        }
    }
    // Moves the pointer to window pixel (x, y) and waits until the lab has seen it there.
    void pointAt(int x, int y) {
        ASSERT_TRUE(lab_->xdotool(
            {"mousemove", "--window", window_, std::to_string(x), std::to_string(y)}));
        waitForStateEquals("mouse", std::to_string(x) + " " + std::to_string(y));
    }
    // A button held from (x0, y0) to (x1, y1) in steps, as a hand would move it, each step
    // seen by the lab before the next (a drag the lab saw as one jump would prove less).
    void drag(int button, int x0, int y0, int x1, int y1) {
        const std::string b = std::to_string(button);
        pointAt(x0, y0);
        ASSERT_TRUE(lab_->xdotool({"mousedown", b}));
        waitFrames(2);
        for (int i = 1; i <= 8; ++i) pointAt(x0 + (x1 - x0) * i / 8, y0 + (y1 - y0) * i / 8);
        ASSERT_TRUE(lab_->xdotool({"mouseup", b}));
        waitFrames(2);
    }
    // Right button held from (x0, y0) to (x1, y1) in steps, as a hand would move it.
    void rightDrag(int x0, int y0, int x1, int y1) {
        auto moveTo = [&](int x, int y) {
            ASSERT_TRUE(lab_->xdotool(
                {"mousemove", "--window", window_, std::to_string(x), std::to_string(y)}));
        };
        moveTo(x0, y0);
        ASSERT_TRUE(lab_->xdotool({"mousedown", "3"}));
        for (int i = 1; i <= 8; ++i) moveTo(x0 + (x1 - x0) * i / 8, y0 + (y1 - y0) * i / 8);
        ASSERT_TRUE(lab_->xdotool({"mouseup", "3"}));
    }
    // The centre (or a point `fx` of the way across) of the widget the lab's layout file names,
    // waiting until it is there.
    std::pair<int, int> findWidget(const std::string& name, float fx = 0.5f) {
        const auto deadline = std::chrono::steady_clock::now() + 10s;
        while (std::chrono::steady_clock::now() < deadline) {
            std::ifstream in(dir_ / "layout.txt");
            for (std::string line; std::getline(in, line);) {
                const std::size_t tab = line.find('\t');
                if (tab == std::string::npos || line.substr(0, tab) != name) continue;
                std::istringstream r(line.substr(tab + 1));
                float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
                r >> x0 >> y0 >> x1 >> y1;
                return {static_cast<int>(x0 + (x1 - x0) * fx), static_cast<int>((y0 + y1) / 2)};
            }
            std::this_thread::sleep_for(50ms);
        }
        ADD_FAILURE() << "no widget " << name << " in the lab's layout";
        return {-1, -1};
    }
    // The window's height, from the lab's "@view" line.
    int viewHeight() {
        std::istringstream r(state("view"));
        int w = 0, h = 0;
        r >> w >> h;
        return h;
    }
    // Puts the pointer on the named widget and waits until the panel says it is hovered. A
    // widget below the panel's fold is scrolled to with the wheel over the panel, as a hand
    // would.
    void moveToWidget(const std::string& name, float fx = 0.5f) {
        // The panel may still be moving (a section that grows a frame after a click, slower
        // under load): where the pointer lands is not the widget, so it is found (and scrolled
        // to) again.
        for (int tries = 0; tries < 20; ++tries) {
            auto [x, y] = findWidget(name, fx);
            for (int scrolls = 0; y + 12 > viewHeight() && scrolls < 40; ++scrolls) {
                pointAt(350, 10);  // the panel's edge, on no widget of its own
                ASSERT_TRUE(lab_->xdotool({"click", "5"}));
                waitFrames(2);
                std::tie(x, y) = findWidget(name, fx);
            }
            ASSERT_TRUE(lab_->xdotool(
                {"mousemove", "--window", window_, std::to_string(x), std::to_string(y)}));
            const auto deadline = std::chrono::steady_clock::now() + 1s;
            while (std::chrono::steady_clock::now() < deadline) {
                if (state("hovered") == name) return;
                std::this_thread::sleep_for(10ms);
            }
        }
        waitForStateEquals("hovered", name);
    }

    // Types `text` over what a text field (a mesh, a map's source) holds and presses Enter, as a
    // reader does: a click into it, Ctrl+A, the text, Return; keys held a few frames (Dear
    // ImGui reads key state once a frame).
    void typeIntoWidget(const std::string& widget, const std::string& text) {
        // The panel settles a few frames after a section opens (its scrollbar comes and goes):
        // only then are the recorded rectangles where the widgets are.
        waitFrames(10);
        moveToWidget(widget);
        ASSERT_TRUE(lab_->xdotool({"click", "1"}));
        waitForStateEquals("active", widget);
        ASSERT_TRUE(lab_->xdotool({"keydown", "ctrl"}));
        ASSERT_TRUE(lab_->xdotool({"keydown", "a"}));
        waitFrames(2);
        ASSERT_TRUE(lab_->xdotool({"keyup", "a"}));
        ASSERT_TRUE(lab_->xdotool({"keyup", "ctrl"}));
        ASSERT_TRUE(lab_->xdotool({"type", "--delay", "60", text}));
        ASSERT_TRUE(lab_->xdotool({"keydown", "Return"}));
        waitFrames(2);
        ASSERT_TRUE(lab_->xdotool({"keyup", "Return"}));
        waitFrames(3);
    }

    // K was pressed after `shot`'s scene was set: the command the lab printed and put on the
    // clipboard, run as it is, draws exactly `shot`.
    // The words after "phonglab render" of the command the lab printed when it copied one
    // (waiting for it); empty after the timeout.
    std::vector<std::string> copiedCommandWords() {
        const std::string marker = "phonglab: copied phonglab render ";
        const auto deadline = std::chrono::steady_clock::now() + 10s;
        while (lab_->output().find(marker) == std::string::npos &&
               std::chrono::steady_clock::now() < deadline) {
            std::this_thread::sleep_for(20ms);
        }
        const std::string output = lab_->output();
        const auto at = output.find(marker);
        if (at == std::string::npos) return {};
        std::istringstream line(
            output.substr(at + marker.size(), output.find('\n', at) - at - marker.size()));
        std::vector<std::string> words;
        for (std::string word; line >> word;) words.push_back(word);
        return words;
    }

    void expectCopiedCommandReproduces(const Image& shot) {
        // The lab prints what it put on the clipboard; run exactly that, to another file.
        const std::string output = lab_->output();
        std::vector<std::string> args = {"render"};
        for (const std::string& w : copiedCommandWords()) args.push_back(w);
        ASSERT_GT(args.size(), 1u) << output;
        // And the clipboard holds the same line (X's CLIPBOARD selection, owned by the lab window).
        const auto clip = test::runProcess("/usr/bin/xclip", {"-o", "-selection", "clipboard"},
                                           {"DISPLAY=" + x_.display()});
        ASSERT_EQ(clip.exitCode, 0) << clip.err;
        EXPECT_EQ(clip.out.rfind("phonglab render -o phonglab.png", 0), 0u) << clip.out;
        EXPECT_NE(output.find(clip.out), std::string::npos) << clip.out;
        ASSERT_GE(args.size(), 3u);
        ASSERT_EQ(args[1], "-o");
        args[2] = (dir_ / "copied.png").string();
        EXPECT_NE(std::find(args.begin(), args.end(), "--camera"), args.end())
            << "the camera moved";
        const auto r = test::runPhonglab(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const ImageDifference d = compareImages(shot, readPng(dir_ / "copied.png"));
        if (d.maxDiff > 0) test::writeArtifacts("lab-copied", shot, readPng(dir_ / "copied.png"));
        EXPECT_EQ(d.maxDiff, 0) << "at " << d.worstX << "," << d.worstY;
    }

    void quitWithEsc() {
        ASSERT_TRUE(lab_->xdotool({"key", "Escape"}));
        const auto status = lab_->waitForExit(10s);
        ASSERT_TRUE(status.has_value()) << "Esc did not close the lab";
        EXPECT_EQ(*status, 0) << lab_->output();
    }

    test::XvfbServer x_;
    fs::path dir_;
    std::unique_ptr<test::LabProcess> lab_;
    std::string window_;
};

TEST_F(LabE2E, F12ScreenshotMatchesRenderAndLeavesThePanelOut) {
    const auto flags = withSize("400x300");
    start("screenshot", flags);
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value()) << lab_->output();
    expectMatchesRender(*shot, flags, dir_, "screenshot");

    // The window, captured by the X server, is the panel's column on the left and beside it the
    // view, which shows exactly what the screenshot shows: nothing of it is under the panel.
    const auto grab =
        test::runProcess("/usr/bin/import", {"-window", window_, (dir_ / "window.png").string()},
                         {"DISPLAY=" + x_.display()});
    ASSERT_EQ(grab.exitCode, 0) << grab.err;
    const Image window = readPng(dir_ / "window.png");
    constexpr int kPanel = 360;  // the panel's width
    ASSERT_EQ(window.width(), 400 + kPanel);
    ASSERT_EQ(window.height(), 300);
    Image view(400, 300);
    int panelPixels = 0;
    for (int y = 0; y < 300; ++y) {
        for (int x = 0; x < 400; ++x) view.at(x, y) = window.at(x + kPanel, y);
        for (int x = 0; x < kPanel; ++x) {
            if (!(window.at(x, y) == shot->at(0, 0))) ++panelPixels;
        }
    }
    EXPECT_GT(panelPixels, 20000) << "the panel is not on screen";
    const ImageDifference onScreen = compareImages(view, *shot);
    if (onScreen.maxDiff > 1) test::writeArtifacts("lab-window", view, *shot);
    EXPECT_LE(onScreen.maxDiff, 1) << "at " << onScreen.worstX << "," << onScreen.worstY;
    quitWithEsc();
}

TEST_F(LabE2E, HoldingWMovesTheCamera) {
    start("fly", withSize("400x300", {"--hide-panel"}));
    const auto before = lab_->screenshot(10s);
    ASSERT_TRUE(before.has_value());
    holdUntilCameraMoves("w", 1.0f);
    // The screenshot of a camera at rest: under load the key's release can reach the lab later
    // still, and F12 and the window would then show two places.
    std::optional<Image> after;
    for (int tries = 0; tries < 5; ++tries) {
        const std::string camera = state("camera");
        after = lab_->screenshot(10s);
        ASSERT_TRUE(after.has_value());
        waitFrames(2);
        if (state("camera") == camera) break;
    }
    // Flying forward makes the cube bigger: more pixels differ from the background.
    auto covered = [](const Image& img) {
        int n = 0;
        for (int y = 0; y < img.height(); ++y) {
            for (int x = 0; x < img.width(); ++x) n += img.at(x, y) == img.at(0, 0) ? 0 : 1;
        }
        return n;
    };
    EXPECT_GT(covered(*after), covered(*before) * 11 / 10);
    expectWindowShows(*after, "window-after-w");
    quitWithEsc();
}

TEST_F(LabE2E, AKeyChangesAPanelValueAndTheImage) {
    const auto flags = withSize("400x300");
    start("key", flags);
    const auto phong = lab_->screenshot(10s);
    ASSERT_TRUE(phong.has_value());
    ASSERT_TRUE(lab_->xdotool({"key", "2"}));  // shading: gouraud
    const auto gouraud = lab_->screenshot(10s);
    ASSERT_TRUE(gouraud.has_value());
    EXPECT_GT(compareImages(*phong, *gouraud).maxDiff, 20);
    // And it is exactly what `render --shading gouraud` draws.
    expectMatchesRender(*gouraud, withSize("400x300", {"--shading", "gouraud"}), dir_, "gouraud");
    quitWithEsc();
}

TEST_F(LabE2E, AClickOnThePanelChangesTheShadingModel) {
    // The gouraud shorthand found by its name in the lab's layout, not by its pixels.
    const auto flags = withSize("640x480");
    start("click", flags);
    moveToWidget("shading/shorthand/gouraud");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForStateEquals("shading", "gouraud, world space");
    pointAt(600, 450);
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value());
    expectMatchesRender(*shot, withSize("640x480", {"--shading", "gouraud"}), dir_,
                        "click-gouraud");
    quitWithEsc();
}

// The panel's presets, named where the learner compares: LearnOpenGL's code's values and
// camera, drawn as `render --preset learnopengl` draws them.
TEST_F(LabE2E, ThePanelsLearnOpenGlPresetIsWhatRenderDrawsOfIt) {
    start("preset", withSize("640x480"));
    moveToWidget("button/LearnOpenGL's code");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForState(
        "camera",
        [&](const std::string&) {
            return glm::length(cameraPosition() - glm::vec3(0.0f, 0.0f, 3.0f)) < 1e-4f;
        },
        "the camera at LearnOpenGL's (0, 0, 3)");
    pointAt(600, 450);
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value());
    // The preset's values over the start's (its light kept; its shininess and camera are the
    // preset's).
    expectMatchesRender(
        *shot, {"--size", "640x480", "--light-pos", "0.2,0.5,1.3", "--preset", "learnopengl"}, dir_,
        "preset-learnopengl");
    quitWithEsc();
}

// G and N in a view where they change nothing say so and offer the demo where they show; the
// offered demo opens from the note's button, is what `render --scene demo:guard` draws, and
// there G changes pixels and says how many.
TEST_F(LabE2E, ASwitchThatChangesNoPixelSaysSoAndOffersTheDemo) {
    start("switches", withSize("640x480"));
    ASSERT_TRUE(lab_->xdotool({"key", "n"}));
    waitForState(
        "note",
        [](const std::string& v) {
            return v.find("N (the normal matrix) changes nothing here") != std::string::npos &&
                   v.find("demo:normal-matrix") != std::string::npos;
        },
        "N's note offering its demo");
    pointAt(600, 450);
    ASSERT_TRUE(lab_->xdotool({"key", "g"}));
    waitForState(
        "note",
        [](const std::string& v) {
            return v.find("G (the specular guard) changes nothing here") != std::string::npos &&
                   v.find("demo:guard") != std::string::npos;
        },
        "G's note offering its demo");
    moveToWidget("button/open demo guard");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForState(
        "note", [](const std::string& v) { return v.rfind("demo:guard: ", 0) == 0; },
        "the demo's note");
    pointAt(600, 450);
    ASSERT_TRUE(lab_->xdotool({"key", "g"}));
    waitForState(
        "note",
        [](const std::string& v) {
            return v.rfind("G (the specular guard) changes ", 0) == 0 &&
                   v.find("nothing") == std::string::npos;
        },
        "G's count of changed pixels in the demo");
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value());
    // The demo replaced the start's scene, its size kept; G turned the guard off.
    expectMatchesRender(*shot,
                        {"--size", "640x480", "--scene", "demo:guard", "--specular-guard", "off"},
                        dir_, "demo-guard");
    quitWithEsc();
    start("switches-sphere",
          withSize("400x300", {"--hide-panel", "--mesh", "sphere", "--scale", "1.6,0.6,1"}));
    ASSERT_TRUE(lab_->xdotool({"key", "n"}));
    waitForState(
        "note",
        [](const std::string& v) {
            return v.rfind("N (the normal matrix) changes ", 0) == 0 &&
                   v.find("no pixel") == std::string::npos;
        },
        "N's count of changed pixels");
    quitWithEsc();
}

TEST_F(LabE2E, DraggingOnThePanelDoesNotTurnTheCamera) {
    const auto flags = withSize("640x480");
    start("drag", flags);
    // A right-button drag that starts on the panel belongs to the panel, not to the camera.
    rightDrag(150, 120, 320, 140);
    ASSERT_TRUE(lab_->xdotool({"mousemove", "--window", window_, "600", "450"}));
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value());
    expectMatchesRender(*shot, flags, dir_, "drag-on-panel");
    // The same drag over the 3D view does turn it.
    rightDrag(450, 300, 620, 320);
    const auto turned = lab_->screenshot(10s);
    ASSERT_TRUE(turned.has_value());
    EXPECT_GT(compareImages(*shot, *turned).maxDiff, 50);
    quitWithEsc();
}

TEST_F(LabE2E, KeysTypedIntoAPanelFieldDoNotReachTheCamera) {
    const auto flags = withSize("640x480");
    start("focus", flags);
    // Ctrl+click the ambient slider: it becomes a text field with the keyboard.
    moveToWidget("materials/0/ambient");
    // Keys are held for a few frames: Dear ImGui 1.86 samples key state once a frame, so a tap
    // shorter than a frame (xdotool's default) can go unseen by the panel.
    ASSERT_TRUE(lab_->xdotool({"keydown", "ctrl"}));
    waitFrames(2);
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitFrames(2);
    ASSERT_TRUE(lab_->xdotool({"keyup", "ctrl"}));
    waitForStateEquals("active", "materials/0/ambient");
    // With the pointer over the 3D view, W held would fly; the text field keeps the keyboard.
    const std::string camera = state("camera");
    pointAt(600, 450);
    ASSERT_TRUE(lab_->xdotool({"keydown", "w"}));
    waitFrames(20);
    ASSERT_TRUE(lab_->xdotool({"keyup", "w"}));
    waitFrames(2);
    EXPECT_EQ(state("camera"), camera) << "W typed into a field flew the camera";
    EXPECT_EQ(state("active"), "materials/0/ambient") << "the field lost the keyboard";
    // Esc leaves the field (Dear ImGui reverts it); it must not quit the lab while typing.
    ASSERT_TRUE(lab_->xdotool({"keydown", "Escape"}));
    waitFrames(2);
    ASSERT_TRUE(lab_->xdotool({"keyup", "Escape"}));
    waitForStateEquals("active", "");
    waitFrames(2);
    ASSERT_FALSE(lab_->waitForExit(0s).has_value()) << "Esc in a text field closed the lab";
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value());
    expectMatchesRender(*shot, flags, dir_, "typed-into-field");
    quitWithEsc();
}

// The Materials chapter's table in the panel: choosing gold gives material 0 the table's
// colours and shininess, drawn as `render --material gold` draws it; the ambient term's box then
// shows its own colour, and unticking it gives the term its strength back.
TEST_F(LabE2E, TheTablesGoldFromThePanelIsWhatRenderDrawsOfIt) {
    // Tall enough that the table's list opens on screen under its box.
    const std::vector<std::string> flags = {"--size",    "640x900",  "--camera",
                                            "0.4,0.9,3", "--target", "0,0,0"};
    start("table", flags);
    moveToWidget("materials/0/table");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    // A popup's first frame lays it out unseen: its items are where they stay from the next.
    waitFrames(3);
    moveToWidget("materials/0/table/gold");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForStateEquals("material0", "gold");
    pointAt(600, 450);
    auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value());
    std::vector<std::string> gold = flags;
    gold.insert(gold.end(), {"--material", "gold"});
    expectMatchesRender(*shot, gold, dir_, "table-gold");
    // The ambient term back to its strength (0.5 times the object colour): no longer the table's.
    moveToWidget("materials/0/ambient/own");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForStateEquals("material0", "none");
    pointAt(600, 450);
    shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value());
    gold.insert(gold.end(), {"--ambient", "0.5"});
    expectMatchesRender(*shot, gold, dir_, "table-gold-ambient-strength");
    quitWithEsc();
}

TEST_F(LabE2E, TheNormalMatrixSwitchShowsTheChaptersDistortionOnTheSphere) {
    const auto flags =
        withSize("400x300", {"--mesh", "sphere", "--scale", "0.6,1.4,1.6", "--rotate", "30,1,1,0"});
    auto labFlags = flags;
    labFlags.push_back("--hide-panel");
    start("normal-matrix", labFlags);
    const auto with = lab_->screenshot(10s);
    ASSERT_TRUE(with.has_value());
    ASSERT_TRUE(lab_->xdotool({"key", "n"}));
    const auto without = lab_->screenshot(10s);
    ASSERT_TRUE(without.has_value());
    EXPECT_GT(compareImages(*with, *without).maxDiff, 20);
    auto off = flags;
    off.push_back("--normal-matrix");
    off.push_back("off");
    expectMatchesRender(*without, off, dir_, "normal-matrix-off");
    expectWindowShows(*without, "window-normal-matrix-off");
    quitWithEsc();
}

TEST_F(LabE2E, TheCopiedCommandReproducesTheViewAfterFlying) {
    start("copy", withSize("400x300", {"--hide-panel"}));
    holdUntilCameraMoves("w", 0.5f);
    rightDrag(200, 150, 260, 120);
    ASSERT_TRUE(lab_->xdotool({"key", "3"}));  // blinn
    ASSERT_TRUE(lab_->xdotool({"key", "k"}));  // copy the command
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value());
    expectCopiedCommandReproduces(*shot);
    quitWithEsc();
}

TEST_F(LabE2E, ALightAddedInThePanelIsDrawnAsRenderDrawsIt) {
    // Tall enough that the lights section's buttons are on screen without scrolling.
    start("add-light", withSize("400x900"));
    moveToWidget("button/add light");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    // With two lights the panel offers to remove one.
    findWidget("button/remove last light");
    pointAt(600, 450);
    ASSERT_TRUE(lab_->xdotool({"key", "k"}));  // copy the command
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value());
    expectCopiedCommandReproduces(*shot);
    quitWithEsc();
}

TEST_F(LabE2E, AnInspectedPointsFiguresAreWhatExplainGivesForTheCopiedCommand) {
    start("inspect", withSize("400x300"));
    ASSERT_TRUE(lab_->xdotool({"key", "i"}));  // the inspect tool
    pointAt(360 + 150, 200);  // the cube (the light cube is in the middle of the view)
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForState(
        "inspect", [](const std::string& v) { return v != "none"; }, "a point inspected");
    std::istringstream figures(state("inspect"));
    int x = 0, y = 0;
    double nDotL = 0.0;
    double color[3] = {0, 0, 0};
    figures >> x >> y >> nDotL >> color[0] >> color[1] >> color[2];
    // The point picked is where the click was.
    EXPECT_NEAR(x, 150, 1);
    EXPECT_NEAR(y, 200, 1);
    // Each arrow has its letter at its tip, each letter somewhere of its own.
    std::set<std::pair<int, int>> places;
    for (const char* letter : {"N", "L", "V", "R", "H"}) {
        const auto [lx, ly] = findWidget(std::string("arrow/") + letter);
        EXPECT_GE(lx, 0) << letter;
        places.insert({lx, ly});
    }
    EXPECT_EQ(places.size(), 5u) << "labels on top of each other";

    ASSERT_TRUE(lab_->xdotool({"key", "k"}));  // copy the command
    // The copied render command, turned into `explain` of the pixel it inspects.
    const std::vector<std::string> words = copiedCommandWords();
    ASSERT_FALSE(words.empty()) << lab_->output();
    std::vector<std::string> args = {"explain", "--json"};
    std::string inspect;
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (words[i] == "-o" && i + 1 < words.size()) {
            ++i;  // the PNG's name
        } else if (words[i] == "--inspect" && i + 1 < words.size()) {
            inspect = words[++i];
        } else {
            args.push_back(words[i]);
        }
    }
    ASSERT_EQ(inspect, std::to_string(x) + "," + std::to_string(y)) << lab_->output();
    args.push_back("--pixel");
    args.push_back(inspect);
    const auto r = test::runPhonglab(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["lights"][0]["n_dot_l"].get<double>(), nDotL, 1e-6);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(j["color_unclamped"][k].get<double>(), color[k], 1e-6) << k;
    }
    // The point stays on its surface: fly the camera and it is seen at another pixel, still on
    // the cube.
    const std::string before = state("inspect");
    holdUntilCameraMoves("w", 0.4f);
    waitForState(
        "inspect", [&](const std::string& v) { return v != before && v != "none"; },
        "the inspected point to move on screen");
    quitWithEsc();
}

TEST_F(LabE2E, TheSplitViewsHalvesAreWhatRenderDrawsOfTheirSettings) {
    start("split", withSize("400x300", {"--hide-panel"}));
    ASSERT_TRUE(lab_->xdotool({"key", "b"}));  // split: gouraud right of the middle
    waitFrames(3);
    const Image window = grabWindow("split-window");
    ASSERT_EQ(window.width(), 400);
    const Image left = renderWithCli(withSize("400x300"), dir_);
    const Image right = renderWithCli(withSize("400x300", {"--shading", "gouraud"}), dir_);
    // Everything but the divider's line (two pixels at its column, through the cube's middle)
    // is one render or the other.
    const int divider = std::stoi(state("divider"));
    EXPECT_NEAR(divider, 200, 20);
    int worstLeft = 0, worstRight = 0;
    for (int y = 0; y < 300; ++y) {
        for (int x = 0; x < 400; ++x) {
            if (x >= divider - 2 && x <= divider + 2) continue;
            const Rgba8 p = window.at(x, y);
            const Rgba8 q = x < divider ? left.at(x, y) : right.at(x, y);
            const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            int& worst = x < divider ? worstLeft : worstRight;
            worst = std::max(worst, d);
        }
    }
    EXPECT_LE(worstLeft, 1);
    EXPECT_LE(worstRight, 1);
    // And right of the divider gouraud really differs from phong, so a split view that drew
    // nothing would be caught.
    std::vector<bool> rightHalf(400 * 300, false);
    for (int y = 0; y < 300; ++y) {
        for (int x = divider + 3; x < 400; ++x)
            rightHalf[static_cast<std::size_t>(y) * 400 + x] = true;
    }
    EXPECT_GT(compareImages(left, right, rightHalf).maxDiff, 20);
    quitWithEsc();
}

// The left button in the orbit camera: a drag that takes the split's divider moves it and never
// the camera, a drag elsewhere orbits; with the inspect tool a click picks and does not orbit,
// a drag orbits and does not pick. Run five times over: the divider's drag had turned the camera
// in some runs, when its press reached the camera a frame before the panel's input.
TEST_F(LabE2E, ADividerDragNeverTurnsTheCameraAndAClickPicksWhileADragOrbits) {
    start("gestures", withSize("400x300", {"--hide-panel"}));
    ASSERT_TRUE(lab_->xdotool({"key", "c"}));  // orbit: the left button turns the camera
    ASSERT_TRUE(lab_->xdotool({"key", "i"}));  // the inspect tool
    // A click on the lit cube picks, the camera stays.
    const std::string still = state("camera");
    pointAt(150, 200);
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForState(
        "inspect", [](const std::string& v) { return v != "none"; }, "a point inspected");
    EXPECT_EQ(state("camera"), still) << "a click orbited";
    // A drag orbits and picks nothing: the inspected point stays the clicked one (its pixel
    // moves with the camera; neither end of the drag is picked).
    drag(1, 250, 100, 290, 120);
    EXPECT_NE(state("camera"), still) << "a left drag with the inspect tool did not orbit";
    std::istringstream r(state("inspect"));
    int px = 0, py = 0;
    r >> px >> py;
    EXPECT_FALSE(std::abs(px - 290) <= 1 && std::abs(py - 120) <= 1) << "the drag's end was picked";
    EXPECT_FALSE(std::abs(px - 250) <= 1 && std::abs(py - 100) <= 1)
        << "the drag's start was picked";
    ASSERT_TRUE(lab_->xdotool({"key", "i"}));  // the inspect tool off
    ASSERT_TRUE(lab_->xdotool({"key", "b"}));  // the split view
    waitForState(
        "divider", [](const std::string& v) { return v != "off"; }, "the split's divider");
    for (int round = 0; round < 5; ++round) {
        const int from = std::stoi(state("divider"));
        const std::string camera = state("camera");
        const int to = std::clamp(from + (round % 2 == 0 ? 60 : -60), 40, 360);
        if (round < 3) {
            drag(1, from, 150, to, 160);
        } else {
            // As fast as xdotool sends it: the press and the first moves in one frame.
            pointAt(from, 150);
            ASSERT_TRUE(lab_->xdotool({"mousedown", "1"}));
            for (int i = 1; i <= 8; ++i) {
                ASSERT_TRUE(lab_->xdotool({"mousemove", "--window", window_,
                                           std::to_string(from + (to - from) * i / 8), "155"}));
            }
            ASSERT_TRUE(lab_->xdotool({"mouseup", "1"}));
            waitFrames(3);
        }
        EXPECT_NEAR(std::stoi(state("divider")), to, 2) << "round " << round;
        EXPECT_EQ(state("camera"), camera) << "round " << round << ": the divider's drag orbited";
    }
    // Away from the divider the same drag orbits, and the divider stays.
    const int divider = std::stoi(state("divider"));
    const int x0 = divider > 200 ? 60 : 300;
    const std::string before = state("camera");
    drag(1, x0, 150, x0 + 30, 170);
    EXPECT_NE(state("camera"), before) << "a left drag on the view did not orbit";
    EXPECT_EQ(std::stoi(state("divider")), divider);
    quitWithEsc();
}

// The panel's sections in the lab model's order (lab/panel_sections.h), as the page's headings
// are (tests/web): each header below the one before it.
TEST_F(LabE2E, ThePanelsSectionsAreInTheLabModelsOrder) {
    start("sections", withSize("400x300"));
    int above = -1;
    for (const PanelSectionRow& row : kPanelSections) {
        SCOPED_TRACE(std::string(row.name));
        const std::string name = row.section == PanelSection::Split
                                     ? std::string("split/header")
                                     : "section/" + std::string(row.name);
        const int y = findWidget(name).second;
        EXPECT_GT(y, above);
        above = y;
    }
    quitWithEsc();
}

// The keys and the notes they give, as the page's test runs them (tests/support/
// lab_note_cases.h), with real X key presses.
TEST_F(LabE2E, TheKeysAndNotesSayWhatThePagesSay) {
    std::string scene = "(none)";
    for (const test::KeyNoteCase& c : test::keyNoteCases()) {
        SCOPED_TRACE(c.name);
        if (scene != c.scene) {
            if (lab_) quitWithEsc();
            // The scene the page starts with: no flags of this file's (kSceneFlags).
            std::vector<std::string> args = {"--size", "400x300", "--hide-panel"};
            if (*c.scene != '\0') args.insert(args.end(), {"--scene", c.scene});
            start("key-notes", args);
            scene = c.scene;
        } else {
            ASSERT_TRUE(lab_->xdotool({"key", "r"}));  // the chapter's defaults, no note
            waitForStateEquals("note", "none");
        }
        for (const char* k : c.keys) ASSERT_TRUE(lab_->xdotool({"key", k}));
        waitForStateEquals("shading", c.shading);
        waitFrames(3);
        // What the view shows is named in its corner: the term view, the mistake.
        const std::string shading = c.shading, label = state("view_label");
        const std::size_t view = std::regex_search(shading, std::regex(", view (?!space)"))
                                     ? shading.find(", view ", shading.find("space"))
                                     : std::string::npos;
        if (view != std::string::npos) {
            EXPECT_NE(label.find("term view: "), std::string::npos) << label;
        }
        const std::size_t mistake = shading.find("mistake ");
        if (mistake != std::string::npos) {
            EXPECT_NE(label.find("mistake: " + shading.substr(mistake + 8)), std::string::npos)
                << label;
        }
        if (view == std::string::npos && mistake == std::string::npos) {
            EXPECT_EQ(label, "none");
        }
        const std::string note = state("note");
        if (c.noteHas.empty()) {
            EXPECT_EQ(note, "none");
        }
        for (const char* has : c.noteHas) EXPECT_NE(note.find(has), std::string::npos) << note;
        if (*c.noteHasNot != '\0') {
            EXPECT_EQ(note.find(c.noteHasNot), std::string::npos) << note;
        }
    }
    quitWithEsc();
    // A map the window cannot read, typed into the panel: its slot keeps what it had.
    start("key-notes-map", {"--size", "400x300"});
    typeIntoWidget("materials/0/specular-map", test::kUnreadableMap);
    waitForState(
        "map_error",
        [](const std::string& v) {
            for (const std::string& has : test::unreadableMapErrorHas()) {
                if (v.find(has) == std::string::npos) return false;
            }
            return true;
        },
        "the unreadable map named");
    waitForStateEquals("maps0", "none|none|none");
    quitWithEsc();
}

// The view's gestures as the page's test runs them (tests/support/view_gestures.h), with real X
// input: the same table, the same results on the window and the page.
TEST_F(LabE2E, TheViewsGesturesDoWhatThePagesDo) {
    start("gesture-table", withSize("400x300", {"--hide-panel"}));
    ASSERT_TRUE(lab_->xdotool({"key", "c"}));  // orbit: the left button turns the camera
    bool inspectTool = false, split = false;
    for (const test::ViewGestureCase& c : test::viewGestureCases()) {
        SCOPED_TRACE(c.name);
        ASSERT_TRUE(lab_->xdotool({"key", "r"}));  // the chapter's camera, nothing inspected
        if (c.inspectTool != inspectTool) {
            ASSERT_TRUE(lab_->xdotool({"key", "i"}));
        }
        if (c.split != split) {
            ASSERT_TRUE(lab_->xdotool({"key", "b"}));
        }
        inspectTool = c.inspectTool;
        split = c.split;
        waitFrames(3);
        ASSERT_EQ(state("inspect"), "none");
        ASSERT_EQ(state("divider") != "off", c.split);
        const std::string camera = state("camera");
        const int divider = c.split ? std::stoi(state("divider")) : 0;
        auto x = [&](const test::GesturePoint& p) { return p.x + (p.fromDivider ? divider : 0); };
        pointAt(x(c.path[0]), c.path[0].y);
        ASSERT_TRUE(lab_->xdotool({"mousedown", "1"}));
        waitFrames(2);
        for (std::size_t i = 1; i < c.path.size(); ++i) pointAt(x(c.path[i]), c.path[i].y);
        ASSERT_TRUE(lab_->xdotool({"mouseup", "1"}));
        waitFrames(3);
        const std::string inspected = state("inspect");
        EXPECT_EQ(inspected != "none", c.picks) << inspected;
        if (c.picks && inspected != "none") {
            std::istringstream r(inspected);
            int px = -1, py = -1;
            r >> px >> py;
            EXPECT_NEAR(px, c.path[0].x, 1);
            EXPECT_NEAR(py, c.path[0].y, 1);
        }
        EXPECT_EQ(state("camera") != camera, c.orbits) << camera << " then " << state("camera");
        if (c.movesDivider) {
            EXPECT_NEAR(std::stoi(state("divider")), x(c.path.back()), 1);
        } else if (c.split) {
            EXPECT_EQ(std::stoi(state("divider")), divider);
        }
    }
    quitWithEsc();
}

// Every widget and line the lab records lies inside the window at the default size (an 800x600
// view beside the 360-pixel panel): the panel's inside its column (it scrolls down, never
// sideways; the GL vs CPU line had run past it), the arrows' labels inside the view, and each
// tab of F1's help inside the window (its key list had been cut off at the bottom). With every
// section open and a point inspected in view space under Gouraud: the longest ledger.
TEST_F(LabE2E, NothingLiesOutsideTheWindowAtTheDefaultSize) {
    constexpr int kPanel = 360;  // app/lab_panel.h's kPanelWidth
    start("fits", kSceneFlags);
    ASSERT_TRUE(lab_->xdotool({"key", "2"}));  // gouraud: its error row
    ASSERT_TRUE(lab_->xdotool({"key", "v"}));  // view space: its rows
    ASSERT_TRUE(lab_->xdotool({"key", "i"}));
    pointAt(kPanel + 300, 400);  // the cube
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForState(
        "inspect", [](const std::string& v) { return v != "none"; }, "a point inspected");
    std::istringstream size(state("view"));
    int viewW = 0, viewH = 0;
    size >> viewW >> viewH;
    ASSERT_EQ(viewW, 800);
    ASSERT_EQ(viewH, 600);
    const int windowW = kPanel + viewW;
    // Open each closed section, found by its header (scrolled to when below the fold).
    for (const std::string name : {"exercise", "split", "objects", "view", "stats"}) {
        const std::string header = name == "split" ? "split/header" : "section/" + name;
        if (findWidget(header).first < 0) continue;
        moveToWidget(header);
        ASSERT_TRUE(lab_->xdotool({"click", "1"}));
        waitFrames(3);
    }
    struct Rect {
        std::string name;
        int x0, y0, x1, y1;
    };
    auto rects = [&] {
        std::vector<Rect> out;
        std::ifstream in(dir_ / "layout.txt");
        for (std::string line; std::getline(in, line);) {
            const std::size_t tab = line.find('\t');
            if (line.empty() || line[0] == '@' || tab == std::string::npos) continue;
            Rect r{line.substr(0, tab), 0, 0, 0, 0};
            std::istringstream(line.substr(tab + 1)) >> r.x0 >> r.y0 >> r.x1 >> r.y1;
            out.push_back(r);
        }
        return out;
    };
    std::size_t panelItems = 0, labels = 0;
    for (const std::string name : {"exercise", "split", "objects", "view", "stats"}) {
        EXPECT_GE(findWidget("open/" + name).first, 0) << name << " did not open";
    }
    for (const Rect& r : rects()) {
        if (r.name.rfind("arrow/", 0) == 0) {
            ++labels;
            EXPECT_TRUE(r.x0 >= kPanel && r.x1 <= windowW && r.y0 >= 0 && r.y1 <= viewH)
                << r.name << " at " << r.x0 << "," << r.y0 << " " << r.x1 << "," << r.y1;
        } else {
            ++panelItems;
            EXPECT_TRUE(r.x0 >= 0 && r.x1 <= kPanel)
                << r.name << " runs out of the panel's column: " << r.x0 << " to " << r.x1;
        }
    }
    EXPECT_EQ(labels, 5u);
    EXPECT_GT(panelItems, 100u);  // the inspect rows, every section's widgets
    // F1: each tab inside the window.
    pointAt(kPanel + 400, 300);
    ASSERT_TRUE(lab_->xdotool({"key", "F1"}));
    for (const std::string tab : {"keys", "exercises"}) {
        moveToWidget("help/tab/" + tab);
        ASSERT_TRUE(lab_->xdotool({"click", "1"}));
        waitFrames(3);
        std::size_t rows = 0;
        for (const Rect& r : rects()) {
            if (r.name.rfind("help/", 0) != 0) continue;
            rows += r.name.rfind(tab == "keys" ? "help/key/" : "help/exercise/", 0) == 0;
            EXPECT_TRUE(r.x0 >= 0 && r.x1 <= windowW && r.y0 >= 0 && r.y1 <= viewH)
                << tab << ": " << r.name << " at " << r.x0 << "," << r.y0 << " " << r.x1 << ","
                << r.y1;
        }
        EXPECT_EQ(rows, tab == "keys" ? 27u : 4u) << tab;
    }
    quitWithEsc();
}

// The panel shown from its picture is the panel drawn: the window's panel column equals, pixel
// for pixel, that of a lab drawing the panel's triangles every frame (--no-panel-cache), but for
// the frame-time figures, which differ between any two runs. And the picture is what is shown:
// while nothing changes, the panel is not drawn again (its figures change twice a second), and
// on llvmpipe the window shows the view alone, keeping the column it shows. F1's help, drawn
// over the column, is gone from the window once F1 closes it.
TEST_F(LabE2E, ThePanelFromItsPictureIsThePanelDrawn) {
    constexpr int kPanel = 360;  // app/lab_panel.h's kPanelWidth
    auto column = [&](const std::vector<std::string>& extra, const std::string& name) {
        start(name, withSize("400x300", extra));
        pointAt(kPanel + 380, 280);  // over the view, on no widget: nothing hovered
        waitFrames(5);
        EXPECT_TRUE(lab_->xdotool({"key", "F1"}));
        waitFrames(10);
        const Image tip = grabWindow(name + "-help");
        EXPECT_TRUE(lab_->xdotool({"key", "F1"}));
        waitFrames(20);
        const long before = std::stol(state("panel_redraws"));
        const long aloneBefore = std::stol(state("view_alone_frames"));
        waitFrames(20);
        const long after = std::stol(state("panel_redraws"));
        const long alone = std::stol(state("view_alone_frames")) - aloneBefore;
        const Image window = grabWindow(name);
        const auto [fx, fy] = findWidget("stats/fps");
        quitWithEsc();
        return std::tuple{window, after - before, fy, tip, alone};
    };
    const auto [cached, cachedRedraws, fpsY, tip, alone] = column({}, "panel-cached");
    const auto [drawn, drawnRedraws, fpsY2, tip2, alone2] =
        column({"--no-panel-cache"}, "panel-drawn");
    EXPECT_LE(cachedRedraws, 2) << "the panel was drawn again while nothing changed";
    EXPECT_EQ(drawnRedraws, 0);  // without the cache the picture is never made
    // Xvfb's GLX is Mesa's software one: the view alone is shown in most of the 20 frames (not
    // in those that drew the panel again, nor the one after).
    EXPECT_GE(alone, 14) << "the whole window was swapped while the panel stood";
    EXPECT_EQ(alone2, 0);
    // The help was there to be left behind: the column with it differs from the one after.
    int tipPixels = 0;
    for (int y = 0; y < cached.height(); ++y) {
        if (std::abs(y - fpsY) <= 9) continue;
        for (int x = 0; x < kPanel; ++x) tipPixels += tip.at(x, y) == cached.at(x, y) ? 0 : 1;
    }
    EXPECT_GT(tipPixels, 500) << "no help over the panel's column";
    ASSERT_EQ(cached.height(), drawn.height());
    ASSERT_EQ(fpsY, fpsY2);
    int differing = 0, firstX = -1, firstY = -1;
    for (int y = 0; y < cached.height(); ++y) {
        if (std::abs(y - fpsY) <= 9) continue;  // the frame-time line's own row
        for (int x = 0; x < kPanel; ++x) {
            if (cached.at(x, y) == drawn.at(x, y)) continue;
            if (differing++ == 0) std::tie(firstX, firstY) = std::pair{x, y};
        }
    }
    if (differing > 0) test::writeArtifacts("panel-cache", cached, drawn);
    EXPECT_EQ(differing, 0) << "first at " << firstX << "," << firstY;
    // Not a blank column: the panel's text is there (every pixel: a sparse grid of them counts
    // on where the lines of text happen to fall).
    std::set<std::uint32_t> colours;
    for (int y = 0; y < cached.height(); ++y) {
        for (int x = 0; x < kPanel; ++x) {
            const Rgba8 p = cached.at(x, y);
            colours.insert(static_cast<std::uint32_t>(p.r) << 16 | p.g << 8 | p.b);
        }
    }
    EXPECT_GT(colours.size(), 20u);
}

// O (the side view) turns the camera so that the inspected point's N, L, V and R arrows point
// apart on the screen (more than 20 degrees between any two), while the lighting still sees the
// point from the camera that was: the point's figures stay; O again brings that camera back.
TEST_F(LabE2E, TheSideViewSpreadsTheArrowsAndKeepsTheLighting) {
    constexpr int kPanel = 360;  // app/lab_panel.h's kPanelWidth
    start("side-view", withSize("640x480"));
    const std::string camera = state("camera");
    ASSERT_TRUE(lab_->xdotool({"key", "i"}));
    pointAt(kPanel + 240, 330);  // the cube's front face
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForState(
        "inspect", [](const std::string& v) { return v != "none"; }, "a point inspected");
    auto figures = [&] {
        std::istringstream r(state("inspect"));
        int x = 0, y = 0;
        double nDotL = 0, red = 0, green = 0, blue = 0;
        r >> x >> y >> nDotL >> red >> green >> blue;
        return std::tuple{x, y, nDotL, glm::dvec3(red, green, blue)};
    };
    const auto [x0, y0, nDotL0, colour0] = figures();
    moveToWidget("button/side view of the arrows (O)");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForState(
        "note", [](const std::string& v) { return v.rfind("side view", 0) == 0; },
        "the side view's note");
    waitFrames(5);
    EXPECT_NE(state("camera"), camera);
    const auto [x1, y1, nDotL1, colour1] = figures();
    // The same point lit the same way: the viewer is the camera that was.
    EXPECT_NEAR(nDotL1, nDotL0, 1e-4);
    EXPECT_NEAR(glm::length(colour1 - colour0), 0.0, 1e-3);
    std::map<std::string, double> angle;
    for (const char* letter : {"N", "L", "V", "R"}) {
        const auto [lx, ly] = findWidget(std::string("arrow/") + letter);
        angle[letter] = test::screenDegrees(kPanel + x1, y1, lx, ly);
    }
    test::expectPointApart(angle, 20.0);
    pointAt(kPanel + 400, 300);
    ASSERT_TRUE(lab_->xdotool({"key", "o"}));
    waitForStateEquals("note", "back to your view");
    waitFrames(2);
    EXPECT_EQ(state("camera"), camera);
    quitWithEsc();
}

TEST_F(LabE2E, TheSplitViewsDifferenceIsTheHeatMapOfTheTwoRenders) {
    start("split-difference", withSize("400x600"));
    moveToWidget("split/header");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    moveToWidget("split/on");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    moveToWidget("split/difference");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    pointAt(360 + 100, 500);
    waitFrames(3);
    const Image window = grabWindow("split-difference-window");
    const Image phong = renderWithCli(withSize("400x600"), dir_);
    const Image gouraud = renderWithCli(withSize("400x600", {"--shading", "gouraud"}), dir_);
    const Image heat = heatMap(phong, gouraud, 4.0);
    const int divider = std::stoi(state("divider"));  // the view's column
    int worst = 0, hot = 0;
    for (int y = 0; y < 600; ++y) {
        for (int x = divider + 3; x < 400; ++x) {
            const Rgba8 p = window.at(360 + x, y);
            const Rgba8 q = heat.at(x, y);
            worst =
                std::max({worst, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            hot += q == Rgba8{0, 0, 0, 255} ? 0 : 1;
        }
    }
    EXPECT_EQ(worst, 0);
    EXPECT_GT(hot, 500) << "phong and gouraud differ right of the divider";
    quitWithEsc();
}

// The mesh is typed into the objects section and applied on Enter; a file that cannot be read
// leaves the object as it was (and the panel says why) instead of ending the lab.
TEST_F(LabE2E, AMeshTypedIntoThePanelIsDrawnAndABadFileKeepsTheLastGoodOne) {
    start("mesh-field", withSize("400x700"));
    // Close the sections above, so that the objects' widgets are on the screen.
    // Close the sections above, so that the objects' widgets are high on the panel (a panel
    // taller than the window scrolls, and the recorded rectangles would not be where they are).
    for (const char* name : {"section/inspect", "section/materials", "section/shading",
                             "section/lights", "section/objects"}) {
        moveToWidget(name);
        ASSERT_TRUE(lab_->xdotool({"click", "1"}));
        waitFrames(2);
    }
    typeIntoWidget("objects/0/mesh", "torus:32,16");
    pointAt(600, 450);
    ASSERT_TRUE(lab_->xdotool({"key", "k"}));
    auto words = copiedCommandWords();
    const auto mesh = std::find(words.begin(), words.end(), "--mesh");
    ASSERT_NE(mesh, words.end()) << lab_->output();
    EXPECT_EQ(*std::next(mesh), "torus:32,16");

    typeIntoWidget("objects/0/mesh", (dir_ / "none.obj").string());
    EXPECT_FALSE(lab_->waitForExit(0s).has_value()) << "a bad mesh file ended the lab";
    pointAt(600, 450);
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value());
    // Still the torus: what `render --mesh torus:32,16` draws.
    expectMatchesRender(*shot, withSize("400x700", {"--mesh", "torus:32,16"}), dir_, "mesh-kept");
    quitWithEsc();
}

// A material's maps in the panel: each map's box turns it off and on again (its source kept),
// a source typed is applied on Enter, a file that cannot be read is refused by name and the map
// stays; each image is what render draws of the same flags.
TEST_F(LabE2E, TheMapsBoxesAndFieldsAreWhatRenderDraws) {
    const std::vector<std::string> flags = {"--size",        "640x900",      "--camera",
                                            "1.2,1,2.8",     "--target",     "0,0,0",
                                            "--diffuse-map", "builtin:crate"};
    start("maps", flags);
    waitForStateEquals("maps0", "builtin:crate|none|none");
    auto shoot = [&](const std::vector<std::string>& renderFlags, const std::string& name) {
        pointAt(600, 450);
        const auto shot = lab_->screenshot(10s);
        ASSERT_TRUE(shot.has_value());
        expectMatchesRender(*shot, renderFlags, dir_, name);
    };
    shoot(flags, "maps-crate");
    // Off: the material's colour again.
    moveToWidget("materials/0/diffuse-map/on");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForStateEquals("maps0", "none|none|none");
    shoot({"--size", "640x900", "--camera", "1.2,1,2.8", "--target", "0,0,0"}, "maps-off");
    // On again: the same map.
    moveToWidget("materials/0/diffuse-map/on");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForStateEquals("maps0", "builtin:crate|none|none");
    // The specular map typed.
    typeIntoWidget("materials/0/specular-map", "builtin:crate-specular");
    waitForStateEquals("maps0", "builtin:crate|builtin:crate-specular|none");
    std::vector<std::string> both = flags;
    both.insert(both.end(), {"--specular-map", "builtin:crate-specular"});
    shoot(both, "maps-both");
    // A file that is not there: named, and the specular map stays.
    typeIntoWidget("materials/0/specular-map", (dir_ / "none.png").string());
    EXPECT_FALSE(lab_->waitForExit(0s).has_value()) << "a bad map file ended the lab";
    waitForStateEquals("maps0", "builtin:crate|builtin:crate-specular|none");
    // Named under the materials, as a map's problem, not a mesh's.
    waitForState(
        "map_error",
        [](const std::string& v) {
            return v.find("material 0's specular map") != std::string::npos &&
                   v.find("none.png") != std::string::npos;
        },
        "the bad map named");
    (void)findWidget("materials/map error");
    EXPECT_EQ(state("mesh_error"), "none");
    shoot(both, "maps-kept");
    quitWithEsc();
}

// Gouraud with lighting maps, which render refuses, reached by a key or by the split: the
// panel says render refuses it and how the lab draws it; back to phong, nothing to say.
TEST_F(LabE2E, GouraudWithMapsReachedByAKeyOrTheSplitIsNamed) {
    start("gouraud-maps", withSize("400x300", {"--diffuse-map", "builtin:crate"}));
    waitForStateEquals("refused", "none");
    pointAt(300, 150);
    ASSERT_TRUE(lab_->xdotool({"key", "2"}));  // shading: gouraud
    auto says = [](const std::vector<std::string>& words) {
        return [words](const std::string& v) {
            return std::all_of(words.begin(), words.end(), [&](const std::string& w) {
                return v.find(w) != std::string::npos;
            });
        };
    };
    waitForState("refused",
                 says({"render refuses this scene", "--evaluate: vertex (Gouraud)",
                       "material 0's lighting maps", "drawn here per vertex, without the maps"}),
                 "gouraud with maps named");
    (void)findWidget("scene/refused");
    ASSERT_TRUE(lab_->xdotool({"key", "1"}));  // phong
    waitForStateEquals("refused", "none");
    ASSERT_TRUE(lab_->xdotool({"key", "b"}));  // the split: gouraud right of the divider
    waitForState("refused",
                 says({"the split's right half: --evaluate: vertex (Gouraud)", "without the maps"}),
                 "the split's gouraud with maps named");
    EXPECT_EQ(state("refused").find("render refuses this scene: the split's"), 0u)
        << state("refused");
    quitWithEsc();
}

// A map file edited while the lab runs: the save is drawn; a file that cannot be read now (a
// save half done, moved away) keeps its last good read on screen and the panel says why, and
// the lab goes on; mended, it is drawn again.
TEST_F(LabE2E, AMapFileThatBreaksKeepsItsLastGoodReadAndIsNamed) {
    dir_ = freshDir("map-file-edits");
    auto stripes = [](std::uint8_t r, std::uint8_t g) {
        Image img(16, 16, {r, g, 40, 255});
        for (int y = 0; y < 16; y += 4) {
            for (int x = 0; x < 16; ++x) img.at(x, y) = {240, 230, 200, 255};
        }
        return img;
    };
    const fs::path map = dir_ / "wood.png", first = dir_ / "first.png",
                   second = dir_ / "second.png";
    writePng(first, stripes(150, 90));
    writePng(second, stripes(60, 120));
    fs::copy_file(first, map);
    auto flags = [&](const fs::path& file) {
        return std::vector<std::string>{"--size",   "640x600", "--camera",      "1.2,1,2.8",
                                        "--target", "0,0,0",   "--diffuse-map", file.string()};
    };
    start("map-edits", flags(map));
    waitForStateEquals("maps0_read", "read|none|none");
    auto shoot = [&](const fs::path& drawn, const std::string& name) {
        pointAt(600, 300);
        const auto shot = lab_->screenshot(10s);
        ASSERT_TRUE(shot.has_value());
        expectMatchesRender(*shot, flags(drawn), dir_, name);
    };
    shoot(first, "map-first");
    std::ofstream(map, std::ios::binary | std::ios::trunc) << "\x89PNG half a save";
    waitForStateEquals("maps0_read", "last-good|none|none");
    (void)findWidget("materials/0/diffuse-map/problem");
    EXPECT_FALSE(lab_->waitForExit(0s).has_value()) << "a broken map file ended the lab";
    shoot(first, "map-broken");
    fs::remove(map);
    waitFrames(3);
    EXPECT_EQ(state("maps0_read"), "last-good|none|none");
    fs::copy_file(second, map);
    waitForStateEquals("maps0_read", "read|none|none");
    shoot(second, "map-second");
    quitWithEsc();
}

TEST_F(LabE2E, AGridIsDrawnAsRenderDrawsItAndIsInTheCopiedCommand) {
    const auto flags =
        withSize("400x300", {"--grid", "6,6,6", "--camera", "8,6,16", "--target", "0,0,0"});
    start("grid", flags);
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value()) << lab_->output();
    expectMatchesRender(*shot, flags, dir_, "grid");
    pointAt(600, 150);
    ASSERT_TRUE(lab_->xdotool({"key", "k"}));
    const auto words = copiedCommandWords();
    const auto grid = std::find(words.begin(), words.end(), "--grid");
    ASSERT_NE(grid, words.end()) << lab_->output();
    EXPECT_EQ(*std::next(grid), "6,6,6");
    quitWithEsc();
}

TEST_F(LabE2E, ResizingKeepsTheAspectRight) {
    start("resize", withSize("400x300", {"--hide-panel"}));
    ASSERT_TRUE(lab_->xdotool({"windowsize", window_, "500", "250"}));
    waitForStateEquals("view", "500 250");
    pointAt(250, 125);
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value());
    ASSERT_EQ(shot->width(), 500);
    ASSERT_EQ(shot->height(), 250);
    expectMatchesRender(*shot, withSize("500x250"), dir_, "resized");
    expectWindowShows(*shot, "window-resized");
    quitWithEsc();
}

TEST_F(LabE2E, FramesRunsAndPrintsTimings) {
    dir_ = freshDir("frames");
    test::LabProcess lab(x_.display(), {"--frames", "20", "--size", "320x240"}, dir_);
    const auto status = lab.waitForExit(30s);
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ(*status, 0) << lab.output();
    EXPECT_NE(lab.output().find("frames 20 median "), std::string::npos) << lab.output();
    EXPECT_NE(lab.output().find(" ms p95 "), std::string::npos) << lab.output();
}

// Live shaders: a save the lab picks up by itself (no key pressed). A broken one keeps the image
// and shows the compiler's message over the view; the fix is drawn as `render` draws the files;
// the custom function's file is watched the same way.
TEST_F(LabE2E, ASavedShaderIsRebuiltABrokenOneKeepsTheImageAndShowsTheError) {
    const fs::path shaders = freshDir("live-shaders") / "shaders";
    ASSERT_EQ(test::runPhonglab({"shaders", "--export", shaders.string()}).exitCode, 0);
    const fs::path custom = shaders.parent_path().parent_path() / "e2e-live-custom.glsl";
    const std::string chapterCustom =
        "vec3 customLight(LightSource light, Material m, vec3 fragPos, vec3 normal, vec3 viewPos,\n"
        "                 ShadingRules rules) {\n"
        "    return lightContribution(lightTerms(light, m, fragPos, normal, viewPos, rules),\n"
        "                             light.color);\n"
        "}\n";
    std::ofstream(custom) << chapterCustom;
    const auto flags = withSize("400x300");
    std::vector<std::string> args = flags;
    for (const std::string& a : {std::string("--hide-panel"), std::string("--shader-dir"),
                                 shaders.string(), std::string("--custom"), custom.string()}) {
        args.push_back(a);
    }
    start("live", args);
    waitForStateEquals("shader_reloads", "0");
    const auto good = lab_->screenshot(10s);
    ASSERT_TRUE(good.has_value()) << lab_->output();
    expectMatchesRender(*good, flags, dir_, "live-start");  // custom = the chapter's, here

    std::ifstream in(shaders / "lighting.glsl");
    std::stringstream text;
    text << in.rdbuf();
    const std::string original = text.str();
    const std::string line =
        "return (t.ambientFactor + t.diffuseFactor + t.specularFactor) * (t.attenuation * "
        "lightColor);";
    ASSERT_NE(original.find(line), std::string::npos);
    auto save = [&](const std::string& with) {
        // As editors save: a new file renamed over the old one.
        std::string edited = original;
        edited.replace(edited.find(line), line.size(), with);
        std::ofstream(shaders / ".lighting.glsl.new") << edited;
        fs::rename(shaders / ".lighting.glsl.new", shaders / "lighting.glsl");
    };
    save("return vec3(0.0) oops;");
    waitForStateEquals("shader_reloads", "1");
    waitForState(
        "shader_error",
        [](const std::string& v) {
            return v.find("lighting.glsl:") != std::string::npos &&
                   v.find("oops") != std::string::npos;
        },
        "the compiler's message with the file and the line");
    EXPECT_FALSE(lab_->waitForExit(0s).has_value()) << "a broken shader ended the lab";
    const auto kept = lab_->screenshot(10s);
    ASSERT_TRUE(kept.has_value());
    EXPECT_EQ(*kept, *good) << "the last good shaders are drawn";
    // The message is on screen, over the view's top-left corner (the background there otherwise).
    waitFrames(3);
    const Image window = grabWindow("live-error");
    int covered = 0;
    for (int y = 10; y < 60; ++y) {
        for (int x = 10; x < 200; ++x) covered += window.at(x, y) == good->at(x, y) ? 0 : 1;
    }
    EXPECT_GT(covered, 2000) << "no error window over the view";

    // Half the specular term: what `render` draws from the same files.
    save(
        "return (t.ambientFactor + t.diffuseFactor + 0.5 * t.specularFactor) * (t.attenuation * "
        "lightColor);");
    waitForStateEquals("shader_reloads", "2");
    waitForStateEquals("shader_error", "none");
    const auto fixed = lab_->screenshot(10s);
    ASSERT_TRUE(fixed.has_value());
    EXPECT_NE(*fixed, *good);
    std::vector<std::string> renderArgs = {"render", "-o", (dir_ / "fixed.png").string()};
    renderArgs.insert(renderArgs.end(), flags.begin(), flags.end());
    renderArgs.insert(renderArgs.end(), {"--custom", custom.string()});
    const auto r = test::runPhonglab(renderArgs, {"PHONGLAB_SHADER_DIR=" + shaders.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_LE(compareImages(*fixed, readPng(dir_ / "fixed.png")).maxDiff, 1);

    // The custom function's file: a saved edit changes the custom shading on screen.
    std::ofstream(custom) << "vec3 customLight(LightSource light, Material m, vec3 fragPos,\n"
                             "                 vec3 normal, vec3 viewPos, ShadingRules rules) {\n"
                             "    return vec3(1.0);\n"
                             "}\n";
    waitForStateEquals("shader_reloads", "3");
    waitForStateEquals("shader_error", "none");
    const auto unlit = lab_->screenshot(10s);
    ASSERT_TRUE(unlit.has_value());
    // Every light adds white: the cube is its material's colour (1, 0.5, 0.31), unlit.
    int material = 0;
    for (int y = 0; y < unlit->height(); ++y) {
        for (int x = 0; x < unlit->width(); ++x) {
            material += unlit->at(x, y) == Rgba8{255, 128, 79, 255} ? 1 : 0;
        }
    }
    EXPECT_GT(material, 5000) << "the cube is not drawn by the saved custom function";
    quitWithEsc();
}

// "show the first failing scene" puts the split's divider through the middle of the object, so
// that both halves (your program and the reference) show it; before, it kept the last divider,
// where the whole cube could be on your side.
TEST_F(LabE2E, TheFirstFailingSceneIsSplitThroughItsObject) {
    const fs::path solutions = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/exercises";
    const fs::path mine = freshDir("failing-split-files");
    fs::copy_file(solutions / "phong.vert", mine / "phong.vert");
    std::string text = test::fileText(solutions / "phong.frag");
    text.replace(text.find("reflect(-lightDir, norm)"), 24, "reflect(lightDir, norm)");
    std::ofstream(mine / "phong.frag") << text;
    std::vector<std::string> args = withSize(
        "760x480",
        {"--vertex", (mine / "phong.vert").string(), "--fragment", (mine / "phong.frag").string()});
    args.insert(args.end(), {"--exercise", "specular"});
    start("failing-split", args);
    waitForState(
        "exercise_verdict", [](const std::string& v) { return v == "failed"; }, "a failed check");
    // The chapter's program has its own strengths: the material's sliders say they do not
    // reach it (a program with the later chapters' uniforms gets them: no such line).
    EXPECT_GE(findWidget("materials/own strengths").first, 0);

    // "show the first failing scene": the split's divider through the middle of the object, so
    // that both halves (yours and the reference) show it.
    {
        moveToWidget("button/show the first failing scene");
        ASSERT_TRUE(lab_->xdotool({"click", "1"}));
        waitForState(
            "divider", [](const std::string& v) { return v != "off"; }, "the split on");
        waitFrames(3);
        const auto failing = lab_->screenshot(10s);
        ASSERT_TRUE(failing.has_value()) << lab_->output();
        int first = failing->width(), last = -1;
        const Rgba8 background = failing->at(0, 0);
        for (int y = 0; y < failing->height(); ++y) {
            for (int x = 0; x < failing->width(); ++x) {
                const Rgba8 p = failing->at(x, y);
                if (std::abs(p.r - background.r) + std::abs(p.g - background.g) +
                        std::abs(p.b - background.b) <
                    30)
                    continue;
                // The light cube is white: not the object.
                if (p.r > 245 && p.g > 245 && p.b > 245) continue;
                first = std::min(first, x);
                last = std::max(last, x);
            }
        }
        ASSERT_GT(last, first);
        const int divider = std::stoi(state("divider"));
        EXPECT_NEAR(divider, 0.5 * (first + last), 0.2 * (last - first))
            << "the object spans columns " << first << " to " << last;
    }
    quitWithEsc();
}

// No label or number of the panel is cut: every item the layout records ends inside the clip
// rectangle it was drawn in (the panel's, a table cell's), at the default size and at 1024x640,
// with the program's and the exercise's rows there too.
TEST_F(LabE2E, NoPanelItemIsCut) {
    const fs::path solutions = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/exercises";
    for (const char* size : {"", "1024x640"}) {
        SCOPED_TRACE(*size ? size : "the default size");
        std::vector<std::string> args = {"--vertex",   (solutions / "phong.vert").string(),
                                         "--fragment", (solutions / "phong.frag").string(),
                                         "--exercise", "specular"};
        if (*size) args.insert(args.end(), {"--size", size});
        start(std::string("panel-cut-") + (*size ? size : "default"), args);
        waitForStateEquals("exercise_verdict", "passed");
        waitFrames(3);
        std::istringstream layout(test::fileText(dir_ / "layout.txt"));
        int items = 0;
        for (std::string line; std::getline(layout, line);) {
            const std::size_t tab = line.find('\t');
            if (line.empty() || line[0] == '@' || tab == std::string::npos) continue;
            std::istringstream r(line.substr(tab + 1));
            float x0 = 0, y0 = 0, x1 = 0, y1 = 0, clip = -1;
            r >> x0 >> y0 >> x1 >> y1;
            if (!(r >> clip) || clip < 0) continue;  // a rect recorded by hand
            ++items;
            EXPECT_LE(x1, clip + 1.0f)
                << line.substr(0, tab) << " ends at " << x1 << ", its clip at " << clip;
        }
        EXPECT_GT(items, 40);
        EXPECT_NE(test::fileText(dir_ / "layout.txt").find("exercise/scenes/15/figures\t"),
                  std::string::npos)
            << "the scene table's figures are in the layout";
        quitWithEsc();
    }
}

// `lab --exercise NAME` starts in the exercise's own scene: a correct emission program draws the
// crate with its three maps bound and the chapter's light, as `render` draws the check's first
// scene, and the check passes (before, the cube was black: no maps were bound).
TEST_F(LabE2E, AnExerciseStartsInItsOwnSceneWithItsMapsBound) {
    const fs::path solutions = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/exercises";
    const std::vector<std::string> program = {
        "--vertex", (fs::path(PHONGLAB_SOURCE_DIR) / "exercises/maps.vert").string(), "--fragment",
        (solutions / "emission.frag").string()};
    std::vector<std::string> args = withSize("760x480", program);
    args.insert(args.end(), {"--exercise", "emission"});
    start("exercise-scene", args);
    waitForStateEquals("exercise_verdict", "passed");
    waitFrames(3);
    EXPECT_EQ(test::fileText(dir_ / "layout.txt").find("materials/own strengths\t"),
              std::string::npos);
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value()) << lab_->output();
    std::vector<std::string> renderArgs = {"render", "-o", (dir_ / "own.png").string()};
    // The exercise's scene with the flags given on top (withSize's camera, light and shininess).
    for (const std::string& a : exerciseSceneFlags(exercise("emission"))) renderArgs.push_back(a);
    for (const std::string& a :
         withSize(std::to_string(shot->width()) + "x" + std::to_string(shot->height())))
        renderArgs.push_back(a);
    const auto rendered = test::runPhonglab(renderArgs);
    ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
    // phonglab's own program of the same scene: the learner's draws it to a step.
    const Image own = readPng(dir_ / "own.png");
    writePng(dir_ / "lab.png", *shot);
    EXPECT_LE(compareImages(*shot, own).maxDiff, 3);
    // Not black: the crate's wood and its emission's green are there.
    const Rgba8 centre = shot->at(shot->width() / 2, shot->height() / 2);
    EXPECT_GT(centre.r + centre.g + centre.b, 120);
    quitWithEsc();
}

// Your own chapter code in the lab: the Exercise section checks the two files given at the
// start against the exercise and names the mistake; the view draws what `render --vertex
// --fragment` draws; a saved fix is picked up by itself and the verdict turns to passed; the
// section's "check now" button, clicked, checks again.
TEST_F(LabE2E, TheExerciseSectionTurnsFromFailToPassWhenAFixIsSaved) {
    const fs::path solutions = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/exercises";
    const fs::path mine = freshDir("exercise-files");
    fs::copy_file(solutions / "phong.vert", mine / "phong.vert");
    std::ifstream in(solutions / "phong.frag");
    std::stringstream text;
    text << in.rdbuf();
    const std::string right = text.str();
    std::string wrong = right;
    const std::string term = "reflect(-lightDir, norm)";
    ASSERT_NE(wrong.find(term), std::string::npos);
    wrong.replace(wrong.find(term), term.size(), "reflect(lightDir, norm)");
    std::ofstream(mine / "phong.frag") << wrong;
    const std::vector<std::string> program = {"--vertex", (mine / "phong.vert").string(),
                                              "--fragment", (mine / "phong.frag").string()};
    std::vector<std::string> args = withSize("760x480", program);
    args.insert(args.end(), {"--exercise", "specular"});
    start("exercise", args);
    waitForState(
        "exercise_verdict", [](const std::string& v) { return v == "failed"; }, "a failed check");
    EXPECT_NE(state("exercise_diagnosis").find("reflect-sign"), std::string::npos)
        << state("exercise_diagnosis");
    // The check names the line too: reflect's, where the command line names it.
    EXPECT_NE(state("exercise_line").find("line 25 of " + (mine / "phong.frag").string()),
              std::string::npos)
        << state("exercise_line");
    EXPECT_GE(findWidget("exercise/line").first, 0);
    EXPECT_EQ(state("exercise_checks"), "1");

    // The view is the learner's program, as render draws the same files.
    const auto shot = lab_->screenshot(10s);
    ASSERT_TRUE(shot.has_value()) << lab_->output();
    std::vector<std::string> renderArgs = {"render", "-o", (dir_ / "yours.png").string()};
    const std::string size = std::to_string(shot->width()) + "x" + std::to_string(shot->height());
    for (const std::string& a : withSize(size, program)) renderArgs.push_back(a);
    const auto rendered = test::runPhonglab(renderArgs);
    ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
    EXPECT_LE(compareImages(*shot, readPng(dir_ / "yours.png")).maxDiff, 1);

    // Saved as editors save (a new file renamed over the old one). First a broken file: the
    // compiler's message names the file and line, the last good program stays drawn and
    // nothing is checked.
    auto save = [&](const std::string& contents) {
        std::ofstream(mine / ".phong.frag.new") << contents;
        fs::rename(mine / ".phong.frag.new", mine / "phong.frag");
    };
    std::string broken = wrong;
    broken.replace(broken.find("float ambientStrength = 0.1;"), 28, "float ambientStrength = 0.1");
    save(broken);
    waitForStateEquals("shader_reloads", "1");
    waitForState(
        "shader_error",
        [&](const std::string& v) {
            return v.find((mine / "phong.frag").string() + ":16:") != std::string::npos;
        },
        "the compiler's message with your file and line");
    const auto kept = lab_->screenshot(10s);
    ASSERT_TRUE(kept.has_value());
    EXPECT_EQ(*kept, *shot) << "the last good program is drawn";
    EXPECT_EQ(state("exercise_checks"), "1");

    // The fix.
    save(right);
    waitForStateEquals("shader_reloads", "2");
    waitForStateEquals("exercise_checks", "2");
    waitForStateEquals("exercise_verdict", "passed");
    EXPECT_EQ(state("exercise_diagnosis"), "none");
    EXPECT_EQ(state("shader_error"), "none");

    moveToWidget("button/check now");
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForStateEquals("exercise_checks", "3");
    waitForStateEquals("exercise_verdict", "passed");

    // Inspect on your program: your pixel's colour beside the expected figures, and it is the
    // colour on screen there.
    pointAt(360 + 320, 320);  // the cube, below the light cube
    ASSERT_TRUE(lab_->xdotool({"key", "i"}));
    ASSERT_TRUE(lab_->xdotool({"click", "1"}));
    waitForState(
        "inspect_yours", [](const std::string& v) { return v != "none"; },
        "your program's colour at the inspected pixel");
    std::istringstream at(state("inspect")), yours(state("inspect_yours"));
    int x = 0, y = 0, r = 0, g = 0, b = 0;
    at >> x >> y;
    yours >> r >> g >> b;
    const auto now = lab_->screenshot(10s);
    ASSERT_TRUE(now.has_value());
    const Rgba8 p = now->at(x, y);
    EXPECT_LE(std::abs(p.r - r) + std::abs(p.g - g) + std::abs(p.b - b), 3)
        << "screen (" << int(p.r) << ", " << int(p.g) << ", " << int(p.b) << ") at " << x << ","
        << y << ", inspect_yours " << state("inspect_yours");
    EXPECT_GT(r + g + b, 30) << "the inspected point is on the lit cube";
    // Your program line by line at the point: every variable, none wrong (the check passed);
    // each row in the panel beside its code.
    waitForState(
        "inspect_lines", [](const std::string& v) { return v != "none"; }, "the line table");
    std::istringstream lines(state("inspect_lines"));
    int rows = 0, first = -1;
    lines >> rows >> first;
    EXPECT_GE(rows, 15) << state("inspect_lines");
    EXPECT_EQ(first, 0) << state("inspect_lines");
    EXPECT_GE(findWidget("inspect/line/fragment/19/lightDir").first, 0);
    // The vertex stage's values at the triangle's corners, under its rows.
    EXPECT_GE(findWidget("inspect/line/vertex/15/FragPos/corners").first, 0);
    quitWithEsc();
}

TEST(LabWithoutDisplay, ExitsOneAndPointsToRender) {
    const auto r = test::runProcess(
        "/usr/bin/env", {"-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", PHONGLAB_BINARY, "lab"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("phonglab render"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace phonglab
