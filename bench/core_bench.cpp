// CPU costs of the lighting terms and of the reference renderer.
#include <benchmark/benchmark.h>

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

}  // namespace
}  // namespace phonglab

BENCHMARK_MAIN();
