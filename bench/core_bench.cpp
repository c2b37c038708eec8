// CPU costs of the lighting terms and of the reference renderer.
#include <benchmark/benchmark.h>

#include <thread>

#include <glm/geometric.hpp>

#include "lighting/light_terms.h"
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

}  // namespace
}  // namespace phonglab

BENCHMARK_MAIN();
