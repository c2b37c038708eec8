// The instanced frame's plan, with no GL context: what is culled, what is hidden behind nearer
// objects, the drawing order within a run and the runs themselves.
#include "render/frame_plan.h"

#include <algorithm>
#include <set>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "geometry/occlusion_buffer.h"
#include "geometry/shapes.h"
#include "scene/lighting_frame.h"
#include "scene/scene_flags.h"

namespace phonglab {
namespace {

// The extents of the frame's meshes, as the renderer gives them from its uploaded meshes.
struct Extents {
    std::vector<std::vector<glm::vec3>> occluders;
    std::vector<MeshExtent> extents;
};

Extents extentsOf(const LightingFrame& f) {
    Extents e;
    for (const MeshSpec& spec : f.meshes) {
        const auto mesh = builtInMesh(spec);
        e.occluders.push_back(convexOccluderPoints(*mesh, 64));
    }
    for (std::size_t i = 0; i < f.meshes.size(); ++i) {
        const auto mesh = builtInMesh(f.meshes[i]);
        const Bounds b = boundsOf(mesh->vertices);
        MeshExtent x{b, (b.min + b.max) * 0.5f, 0.0f, e.occluders[i]};
        for (const Vertex& v : mesh->vertices)
            x.radius = std::max(x.radius, glm::length(v.position - x.centre));
        e.extents.push_back(x);
    }
    return e;
}

struct Planned {
    LightingFrame frame;
    FramePlan plan;
};

Planned planOf(const std::vector<std::string>& flags, bool occlusion = true) {
    const Scene scene = sceneFromArgs(flags);
    Planned p{lightingFrame(scene), {}};
    const Extents e = extentsOf(p.frame);
    FramePlanner planner;
    p.plan = planner.plan(p.frame, e.extents,
                          {scene.width, scene.height, scene.camera.farPlane, occlusion});
    return p;
}

// Every object is drawn once, culled or occluded: none lost, none twice.
void expectEveryObjectAccountedFor(const Planned& p) {
    const std::set<std::uint32_t> drawn(p.plan.objects.begin(), p.plan.objects.end());
    EXPECT_EQ(drawn.size(), p.plan.objects.size()) << "an object is drawn twice";
    EXPECT_EQ(p.plan.objects.size() + p.plan.culled + p.plan.occluded, p.frame.objects.size());
    std::size_t inRuns = 0;
    for (const PlannedRun& r : p.plan.runs) {
        EXPECT_EQ(r.first, inRuns);
        inRuns += r.count;
        for (std::size_t i = r.first; i < r.first + r.count; ++i) {
            const ObjectFrame& o = p.frame.objects[p.plan.objects[i]];
            EXPECT_EQ(o.mesh, r.mesh);
            EXPECT_EQ(o.mirrored, r.mirrored);
        }
    }
    EXPECT_EQ(inRuns, p.plan.objects.size());
}

TEST(FramePlan, AnObjectBehindTheCameraIsCulledAndOneInViewDrawn) {
    const Planned behind =
        planOf({"--camera", "0,0,3", "--target", "0,0,0", "--translate", "0,0,10"});
    EXPECT_EQ(behind.plan.culled, 1u);
    EXPECT_TRUE(behind.plan.objects.empty());
    const Planned inView = planOf({"--camera", "0,0,3", "--target", "0,0,0"});
    EXPECT_EQ(inView.plan.culled, 0u);
    ASSERT_EQ(inView.plan.runs.size(), 1u);
    EXPECT_EQ(inView.plan.objects, std::vector<std::uint32_t>{0});
}

// A grid seen along a row: the cubes behind the first are hidden, and are left out; without
// occlusion culling they are all drawn, nearest first.
TEST(FramePlan, CubesBehindANearerOneAreOccludedAndTheRestDrawnNearestFirst) {
    const std::vector<std::string> row = {"--camera", "0,0,14", "--target",  "0,0,0",
                                          "--grid",   "1,1,8",  "--spacing", "2.5"};
    const Planned culled = planOf(row);
    expectEveryObjectAccountedFor(culled);
    EXPECT_EQ(culled.plan.culled, 0u);
    EXPECT_GE(culled.plan.occluded, 6u) << "the cubes behind the first two are hidden";
    const Planned all = planOf(row, false);
    expectEveryObjectAccountedFor(all);
    EXPECT_EQ(all.plan.occluded, 0u);
    ASSERT_EQ(all.plan.runs.size(), 1u);
    // Nearest first: each object's centre no nearer the camera than the one before.
    float last = -1.0f;
    for (const std::uint32_t i : all.plan.objects) {
        const glm::vec3 c(all.frame.objects[i].model[3]);
        const float depth = -(all.frame.view * glm::vec4(c, 1.0f)).z;
        EXPECT_GE(depth + 1e-3f, last);
        last = depth;
    }
}

// Objects of two meshes and of both windings, interleaved: one run a (mesh, winding), whole.
TEST(FramePlan, RunsAreOneMeshAndOneWindingEach) {
    Scene scene = sceneFromArgs({"--camera", "0,2,9", "--target", "0,0,0"});
    scene.objects.clear();
    for (int i = 0; i < 8; ++i) {
        Object o;
        o.mesh = meshSpecOf(i % 2 == 0 ? "cube" : "sphere");
        o.translate = glm::vec3(static_cast<float>(i) * 1.5f - 5.0f, 0.0f, 0.0f);
        if (i % 4 >= 2) o.scale = glm::vec3(-1.0f, 1.0f, 1.0f);  // mirrored
        scene.objects.push_back(o);
    }
    Planned p{lightingFrame(scene), {}};
    const Extents e = extentsOf(p.frame);
    FramePlanner planner;
    p.plan = planner.plan(p.frame, e.extents, {scene.width, scene.height, 100.0f, false});
    expectEveryObjectAccountedFor(p);
    EXPECT_EQ(p.plan.objects.size(), 8u);
    std::set<std::pair<std::uint32_t, bool>> groups;
    for (const PlannedRun& r : p.plan.runs) {
        EXPECT_TRUE(groups.insert({r.mesh, r.mirrored}).second) << "a group split in two runs";
    }
    EXPECT_EQ(groups.size(), 4u) << "two meshes, each both ways round";
}

}  // namespace
}  // namespace phonglab
