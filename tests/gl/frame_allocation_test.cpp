// A steady frame allocates nothing in phonglab's own code: every C++ allocation made on the
// drawing thread while the frames are drawn is counted (util/allocation_counter: a replaced
// operator new).
#include <vector>

#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "render/offscreen_target.h"
#include "render/scene_renderer.h"
#include "scene/scene_flags.h"
#include "util/allocation_counter.h"

namespace phonglab {
namespace {

class FrameAllocations : public test::GlTest {
  protected:
    void SetUp() override {
        if (!allocationsCounted()) GTEST_SKIP() << "allocations are not counted under ASan";
    }
};

// Frames of a moving camera and a moving light, as in the lab.
std::size_t allocationsPerSteadyFrames(RenderPath path, int frames) {
    Scene scene = sceneFromArgs({"--size", "320x240", "--grid", "20,20,20", "--camera", "30,25,60",
                                 "--target", "0,0,0", "--time", "0"});
    Object sphere;  // a second mesh, so that there are two groups
    sphere.mesh.shape = MeshShape::Sphere;
    sphere.translate = {0, 25, 0};
    scene.objects.push_back(sphere);
    RendererOptions o;
    o.path = path;
    SceneRenderer renderer(ShaderLibrary::fromEnvironment(), o);
    OffscreenTarget target(scene.width, scene.height);
    target.bind();
    auto frame = [&](int i) {
        scene.camera.position.x = 30.0f + static_cast<float>(i);
        scene.time = 0.1 * i;
        renderer.draw(scene);
        glFinish();
    };
    // The frames once to warm up: our programs compiled, meshes uploaded, lists grown, and the
    // driver's own variants (llvmpipe compiles some, with LLVM in C++, when a state first
    // occurs). Then the same frames again, counted.
    for (int i = 0; i < frames; ++i) frame(i);
    resetAllocationCount();
    countAllocations(true);
    for (int i = 0; i < frames; ++i) frame(i);
    countAllocations(false);
    return allocationCount();
}

TEST_F(FrameAllocations, TheInstancedPathAllocatesNothingInASteadyFrame) {
    EXPECT_EQ(allocationsPerSteadyFrames(RenderPath::Instanced, 10), 0u);
}

TEST_F(FrameAllocations, TheNaivePathAllocatesNothingInASteadyFrameEither) {
    EXPECT_EQ(allocationsPerSteadyFrames(RenderPath::Naive, 4), 0u);
}

TEST_F(FrameAllocations, TheCounterCounts) {
    // The same window around something that does allocate: the test above can fail.
    resetAllocationCount();
    countAllocations(true);
    std::vector<int>* v = new std::vector<int>(100);
    countAllocations(false);
    delete v;
    EXPECT_EQ(allocationCount(), 2u);
}

}  // namespace
}  // namespace phonglab
