// The lab's shared controller: the light's clock (exercise 1) and the split view's divider, as
// the desktop lab and the web page both use them.
#include "lab/lab_controller.h"

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "exercise/battery.h"
#include "lighting/light_animation.h"
#include "reference/reference_renderer.h"
#include "scene/demo_scene.h"

namespace phonglab {
namespace {

TEST(LabController, TheClockRunsOnlyWhenPlayingAndWrapsAtThePathsPeriod) {
    LabState s;
    s.animation.onPath = true;
    advanceLightClock(s, 1.0);
    EXPECT_EQ(s.animation.time, 0.0) << "paused";
    ASSERT_TRUE(s.scene.time.has_value());
    EXPECT_EQ(*s.scene.time, 0.0);
    s.animation.playing = true;
    s.animation.speed = 2.0f;
    advanceLightClock(s, 1.5);
    EXPECT_DOUBLE_EQ(s.animation.time, 3.0);
    EXPECT_DOUBLE_EQ(*s.scene.time, 3.0);
    advanceLightClock(s, 5.0);  // 13 s: past one period of 4 pi
    EXPECT_NEAR(s.animation.time, 13.0 - kLightPathPeriod, 1e-12);
    // Off the path the scene has no time: light 0 stays where it was put.
    s.animation.onPath = false;
    advanceLightClock(s, 0.1);
    EXPECT_FALSE(s.scene.time.has_value());
}

// The Materials chapter's colour animation runs on the lab's clock while it plays, and only when
// it is on; the light stays put (no path).
TEST(LabController, TheColourAnimationRunsOnTheClockWhilePlaying) {
    LabState s;
    s.animation.playing = true;
    advanceLightClock(s, 1.5);
    EXPECT_EQ(s.scene.colorTime, 0.0f) << "the animation is off";
    s.scene.lightColorAnimation = true;
    advanceLightClock(s, 1.0);
    EXPECT_FLOAT_EQ(s.scene.colorTime, 1.0f);  // its own clock, from where it was
    advanceLightClock(s, 1.5);
    EXPECT_FLOAT_EQ(s.scene.colorTime, 2.5f);
    // It wraps at its own period, where the colour is what it was at 0 (no jump), not at the
    // path's 4 pi.
    s.scene.colorTime = static_cast<float>(kLightColorPeriod) - 0.5f;
    advanceLightClock(s, 1.0);
    EXPECT_NEAR(s.scene.colorTime, 0.5f, 1e-4);
    for (const double t : {0.3, 1.7, 5.0}) {
        const glm::vec3 a = animatedLightColor(t), b = animatedLightColor(t + kLightColorPeriod);
        EXPECT_NEAR(a.x, b.x, 1e-5);
        EXPECT_NEAR(a.y, b.y, 1e-5);
        EXPECT_NEAR(a.z, b.z, 1e-5);
    }
    s.scene.colorTime = 2.5f;
    EXPECT_FALSE(s.scene.time.has_value()) << "the light left its place";
    s.animation.playing = false;
    advanceLightClock(s, 1.0);
    EXPECT_FLOAT_EQ(s.scene.colorTime, 2.5f);
}

// Whether column x of the scene's image shows the object anywhere (the CPU reference's trace).
bool columnShowsObject(const Scene& scene, int x) {
    const ReferenceRenderer r(scene);
    for (int y = 0; y < scene.height; ++y) {
        const auto hit = r.trace(x, y);
        if (hit && hit->surface.kind() == SurfaceKind::Object) return true;
    }
    return false;
}

// The split view starts with its divider through the object on screen: in the default view
// the cube sits left of the middle, where a divider at 0.5 had nothing to compare.
TEST(LabController, TheSplitStartsWithItsDividerThroughTheObject) {
    for (const glm::vec3 at : {glm::vec3(0.0f), glm::vec3(1.2f, 0.3f, 0.0f)}) {
        LabState s;
        s.scene.width = 320;
        s.scene.height = 240;
        s.scene.objects[0].translate = at;
        toggleSplit(s);
        ASSERT_TRUE(s.split.on);
        EXPECT_TRUE(columnShowsObject(s.scene, dividerColumn(s))) << s.split.divider;
        toggleSplit(s);
        EXPECT_FALSE(s.split.on);
    }
    LabState s;
    s.scene.width = 320;
    s.scene.height = 240;
    EXPECT_FALSE(columnShowsObject(s.scene, 160)) << "the default view changed: the test's premise";
}

// The columns each object covers, from the CPU reference's trace: object id -> [first, last].
std::map<std::uint32_t, std::pair<int, int>> objectColumns(const Scene& scene) {
    const ReferenceRenderer r(scene);
    std::map<std::uint32_t, std::pair<int, int>> out;
    for (int y = 0; y < scene.height; y += 2) {
        for (int x = 0; x < scene.width; ++x) {
            const auto hit = r.trace(x, y);
            if (!hit || hit->surface.kind() != SurfaceKind::Object) continue;
            const std::uint32_t id = hit->surface.index();
            auto [it, fresh] = out.try_emplace(id, x, x);
            it->second.first = std::min(it->second.first, x);
            it->second.second = std::max(it->second.second, x);
        }
    }
    return out;
}

// The divider goes through the middle of one object, so that each half shows that object: in the
// Gouraud demo (a cube and a small sphere, whose centres' mean fell between them) and in every
// scene of the check's battery, each as "show the first failing scene" shows it.
TEST(LabController, TheDividerHalvesOneObject) {
    std::vector<Scene> scenes = {demoScene(*demoSceneNamed("gouraud"))};
    for (const BatteryScene& b : exerciseBattery(exercise("specular"))) scenes.push_back(b.scene);
    for (Scene& scene : scenes) {
        scene.width = 320;
        scene.height = 240;
        const int d = static_cast<int>(std::lround(dividerThroughObjects(scene) * 320.0f));
        bool halved = false;
        for (const auto& [id, cols] : objectColumns(scene)) {
            const double middle = 0.5 * (cols.first + cols.second);
            const double width = cols.second - cols.first;
            halved = halved || (std::abs(d - middle) <= 0.2 * width && width > 10);
        }
        EXPECT_TRUE(halved) << "divider at column " << d;
    }
}

TEST(LabController, TheDividerKeepsAColumnEachSideAndTheRegionIsItsRight) {
    LabState s;
    s.scene.width = 800;
    s.scene.height = 600;
    s.split.divider = 0.25f;
    EXPECT_EQ(dividerColumn(s), 200);
    const PixelRect r = splitRegion(s);
    EXPECT_EQ(r.x, 200);
    EXPECT_EQ(r.width, 600);
    EXPECT_EQ(r.height, 600);
    s.split.divider = 0.0f;
    EXPECT_EQ(dividerColumn(s), 1);
    s.split.divider = 1.0f;
    EXPECT_EQ(dividerColumn(s), 799);
}

}  // namespace
}  // namespace phonglab
