// CPU costs of the lighting terms, the reference renderer, its ray queries and the check.
#include <benchmark/benchmark.h>

#include <cmath>
#include <thread>

#include <glm/geometric.hpp>

#include "exercise/expected_scene.h"
#include "exercise/grade.h"
#include "lighting/light_terms.h"
#include "reference/ray_scene.h"
#include "reference/reference_renderer.h"

namespace phonglab {
namespace {

void BM_LightTerms(benchmark::State& state) {
    const Material m;
    LightSource light;
    light.kind = static_cast<LightKind>(state.range(0));
    light.position = {1.2f, 1.0f, 2.0f};
    light.direction = {-1.2f, -1.0f, -2.0f};
    light.cosInner = 0.97f;
    light.cosOuter = 0.95f;
    glm::vec3 fragPos{0.1f, 0.2f, 0.5f};
    const ShadingRules rules;
    for (auto _ : state) {
        benchmark::DoNotOptimize(fragPos);
        benchmark::DoNotOptimize(
            lightTerms(light, m, fragPos, {0, 0, 1}, {-1.2f, -0.8f, 3.4f}, rules));
    }
}
BENCHMARK(BM_LightTerms)->Arg(0)->Arg(1)->Arg(2)->ArgName("kind");

void BM_ReferenceRender(benchmark::State& state) {
    Scene s;
    s.width = static_cast<int>(state.range(0));
    s.height = s.width * 3 / 4;
    for (auto _ : state) benchmark::DoNotOptimize(renderReference(s));
    state.SetItemsProcessed(state.iterations() * s.width * s.height);
}
BENCHMARK(BM_ReferenceRender)->Arg(320)->Arg(800)->Unit(benchmark::kMillisecond);

// Primary rays only (intersection, back faces culled, no shading) over the 800x600 default
// scene: the ray throughput, per second of wall time on all cores (divide by the cores for
// the per-core figure; the counter "cores" says how many).
void BM_ReferenceRays(benchmark::State& state) {
    Scene s;
    const ReferenceRenderer ref(s);
    std::size_t hits = 0;
    for (auto _ : state) hits += ref.castPrimaryRays();
    benchmark::DoNotOptimize(hits);
    state.SetItemsProcessed(state.iterations() * s.width * s.height);
    state.counters["cores"] = std::thread::hardware_concurrency();
}
BENCHMARK(BM_ReferenceRays)->Unit(benchmark::kMillisecond)->UseRealTime();

// A mesh of about a million triangles (sphere:1000, 998,000) at 800x600: building the BVH
// and every pixel traced and shaded, as a GL test against the reference pays for it. The mesh
// itself is made once, outside the timing (the OBJ reader's cost is its own).
void BM_ReferenceMillionTriangles(benchmark::State& state) {
    Scene s;
    s.objects[0].mesh = meshSpecOf("sphere:1000");
    s.objects[0].mesh.normals = static_cast<MeshNormals>(state.range(0));
    s.camera.position = {1.1f, 0.7f, 1.2f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    const std::shared_ptr<const Mesh> mesh = builtInMesh(s.objects[0].mesh);
    const MeshSource source = [&](const MeshSpec&) { return mesh; };
    for (auto _ : state) benchmark::DoNotOptimize(renderReference(s, source));
    state.counters["triangles"] = static_cast<double>(mesh->triangleCount());
}
BENCHMARK(BM_ReferenceMillionTriangles)
    ->Arg(static_cast<int>(MeshNormals::Auto))
    ->ArgName("normals")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Making that mesh: tessellation, welding, and (normals=3) smoothing a million triangles.
void BM_MillionTriangleMesh(benchmark::State& state) {
    MeshSpec spec = meshSpecOf("sphere:1000");
    spec.normals = static_cast<MeshNormals>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(builtInMesh(spec));
}
BENCHMARK(BM_MillionTriangleMesh)
    ->Arg(static_cast<int>(MeshNormals::Auto))
    ->Arg(static_cast<int>(MeshNormals::Smooth))
    ->ArgName("normals")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// `phonglab check`'s grading (no GL): the specular exercise's battery, the learner's images the
// reference's own at the chapter's constants (arg 0: it passes) or with reflect-sign (arg 1: it
// fails, and every mistake is tried). The command adds its GL start and 16 draws (~0.3 s).
void BM_GradeExercise(benchmark::State& state) {
    const std::vector<BatteryScene> battery = exerciseBattery(exercise("specular"));
    const Mistake made = state.range(0) == 0 ? Mistake::None : Mistake::ReflectSign;
    std::vector<Image> yours;
    for (const BatteryScene& b : battery) {
        yours.push_back(
            renderReference(expectedScene(exercise("specular"), b, LearnerConstants{}, made))
                .color);
    }
    bool passed = false;
    for (auto _ : state) {
        passed = gradeExercise(exercise("specular"), battery, yours, std::nullopt, {}).passed;
    }
    if (passed != (made == Mistake::None)) state.SkipWithError("the grading is wrong");
}
BENCHMARK(BM_GradeExercise)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("mistake")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Rays against a sphere (1,984 triangles) and a torus from 2,000 origins around them: the web
// page's ray queries (no Embree: the tree of boxes; arg 1 every triangle) beside Embree's (arg 2).
void BM_RaySceneQueries(benchmark::State& state) {
    std::unique_ptr<RayScene> scene = state.range(0) == 0   ? makeScanRayScene(true)
                                      : state.range(0) == 1 ? makeScanRayScene(false)
                                                            : makeEmbreeRayScene();
    scene->add(builtInMesh(meshSpecOf("sphere")), glm::mat4(1.0f));
    glm::mat4 beside(1.0f);
    beside[3] = glm::vec4(1.5f, 0.0f, 0.0f, 1.0f);
    scene->add(builtInMesh(meshSpecOf("torus")), beside);
    scene->commit();
    std::size_t hits = 0;
    for (auto _ : state) {
        for (int i = 0; i < 2000; ++i) {
            const float a = static_cast<float>(i) * 0.01f;
            const glm::vec3 from{4.0f * std::cos(a), 0.002f * static_cast<float>(i) - 2.0f,
                                 4.0f * std::sin(a)};
            hits += scene->nearest(from, (glm::vec3(0.75f, 0.0f, 0.0f) - from) * 2.0f) ? 1 : 0;
        }
    }
    benchmark::DoNotOptimize(hits);
    state.SetItemsProcessed(state.iterations() * 2000);
}
BENCHMARK(BM_RaySceneQueries)->Arg(0)->Arg(1)->Arg(2)->ArgName("tree_all_embree");

}  // namespace
}  // namespace phonglab

BENCHMARK_MAIN();
