// A steady frame allocates nothing in phonglab's own code: every C++ allocation made on the
// drawing thread while the frames are drawn is counted, through a replaced operator new.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "render/offscreen_target.h"
#include "render/scene_renderer.h"
#include "scene/scene_flags.h"
#include "util/sanitizers.h"

// Under AddressSanitizer the allocator is ASan's, whose own operator new variants would pair with
// these operator deletes (a mismatch it reports): the counting is left to the other builds.
#if defined(PHONGLAB_ASAN)
#define PHONGLAB_COUNTS_ALLOCATIONS 0
#else
#define PHONGLAB_COUNTS_ALLOCATIONS 1
#endif

namespace {
// Only this thread's allocations, and only while counting: the driver's own threads are C and
// use malloc, and the shader compiler (C++) runs before counting starts.
thread_local bool counting = false;
std::atomic<std::size_t> allocations{0};
}  // namespace

#if PHONGLAB_COUNTS_ALLOCATIONS
namespace {
void* allocate(std::size_t n) {
    if (counting) ++allocations;
    if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
    throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) {
    return allocate(n);
}
void* operator new[](std::size_t n) {
    return allocate(n);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
#endif

namespace phonglab {
namespace {

class FrameAllocations : public test::GlTest {
  protected:
    void SetUp() override {
        if (!PHONGLAB_COUNTS_ALLOCATIONS) GTEST_SKIP() << "allocations are not counted under ASan";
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
    allocations = 0;
    counting = true;
    for (int i = 0; i < frames; ++i) frame(i);
    counting = false;
    return allocations;
}

TEST_F(FrameAllocations, TheInstancedPathAllocatesNothingInASteadyFrame) {
    EXPECT_EQ(allocationsPerSteadyFrames(RenderPath::Instanced, 10), 0u);
}

TEST_F(FrameAllocations, TheNaivePathAllocatesNothingInASteadyFrameEither) {
    EXPECT_EQ(allocationsPerSteadyFrames(RenderPath::Naive, 4), 0u);
}

TEST_F(FrameAllocations, TheCounterCounts) {
    // The same window around something that does allocate: the test above can fail.
    allocations = 0;
    counting = true;
    std::vector<int>* v = new std::vector<int>(100);
    counting = false;
    delete v;
    EXPECT_EQ(allocations, 2u);
}

}  // namespace
}  // namespace phonglab
