// CPU costs of the lighting terms and of the reference renderer.
#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>

#include "geometry/cube.h"
#include "lighting/phong_terms.h"
#include "lighting/reference_renderer.h"

namespace phonglab {
namespace {

void BM_LightContribution(benchmark::State& state) {
    const PhongParams p;
    ShadingVectors v{{0, 0, 1},
                     glm::normalize(glm::vec3(0.3f, 0.2f, 1.0f)),
                     glm::normalize(glm::vec3(-0.2f, 0.1f, 1.0f))};
    const bool blinn = state.range(0) != 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(v);
        benchmark::DoNotOptimize(lightContribution(p, v, glm::vec3(1.0f), blinn));
    }
}
BENCHMARK(BM_LightContribution)->Arg(0)->Arg(1)->ArgName("blinn");

void BM_ReferenceRender(benchmark::State& state) {
    Scene s;
    s.width = static_cast<int>(state.range(0));
    s.height = s.width * 3 / 4;
    for (auto _ : state) benchmark::DoNotOptimize(renderReference(s, cubeVertices()));
    state.SetItemsProcessed(state.iterations() * s.width * s.height);
}
BENCHMARK(BM_ReferenceRender)->Arg(320)->Arg(800)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace phonglab

BENCHMARK_MAIN();
