// The line-by-line analysis's cost beside what a check already pays (Google Benchmark, a real
// headless GL context): a failing check without and with the analysis, the traced programs'
// build (once a save), and the lab's click (the table at one pixel of a 760x480 view).
// Figures are ratios within one run: `build/release/bench/phonglab_line_bench`.
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "exercise/battery_images.h"
#include "exercise/grade.h"
#include "exercise/line_analysis.h"
#include "platform/headless_context.h"
#include "render/learner_trace.h"
#include "util/regular_file.h"

namespace phonglab {
namespace {

struct Program {
    std::string vertex, fragment;
};
// The chapter's Phong solution with reflect-sign: a failing check whose line is 25.
Program failingProgram() {
    const std::string dir = std::string(PHONGLAB_SOURCE_DIR) + "/tests/data/exercises/";
    Program p{readRegularFile(dir + "phong.vert", 1 << 20, "a shader"),
              readRegularFile(dir + "phong.frag", 1 << 20, "a shader")};
    p.fragment.replace(p.fragment.find("reflect(-lightDir"), 17, "reflect(lightDir");
    return p;
}
const LearnerShaderFiles kFiles{"mine.vert", "mine.frag"};

HeadlessContext& context() {
    static HeadlessContext c;
    return c;
}

// arg 0: the battery drawn and graded (the check before the analysis); arg 1: and the first
// wrong line found (the traced programs built, the probes drawn and matched).
void BM_FailingCheck(benchmark::State& state) {
    context();
    const Program p = failingProgram();
    const Exercise e = exercise("specular");
    const std::vector<BatteryScene> battery = exerciseBattery(e);
    SceneRenderer renderer;
    int line = 0;
    for (auto _ : state) {
        const LearnerProgram program = LearnerProgram::fromSource(kFiles, p.vertex, p.fragment);
        const std::vector<Image> yours = drawBattery(renderer, program, battery);
        CheckReport r = gradeExercise(e, battery, yours, std::nullopt, {p.vertex, p.fragment});
        if (state.range(0) == 1) {
            const LearnerTrace trace = LearnerTrace::build(kFiles, p.vertex, p.fragment);
            const LineAnalysis a = analyzeLines(renderer, trace, checkRequest(r, battery, kFiles));
            line = a.first ? a.first->line : 0;
        }
    }
    if (state.range(0) == 1 && line != 25) state.SkipWithError("the line is not 25");
}
BENCHMARK(BM_FailingCheck)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("lines")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

// The traced programs' build: parse, print and compile two more programs, once a save.
void BM_TracedProgramsBuild(benchmark::State& state) {
    context();
    const Program p = failingProgram();
    for (auto _ : state) {
        const LearnerTrace trace = LearnerTrace::build(kFiles, p.vertex, p.fragment);
        if (!trace.ok()) state.SkipWithError(trace.error().c_str());
    }
}
BENCHMARK(BM_TracedProgramsBuild)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// The lab's click: the table at one pixel of the chapter's scene at 760x480, the traced
// programs built already (the lab builds them when the program changes).
void BM_InspectTable(benchmark::State& state) {
    context();
    const Program p = failingProgram();
    Scene scene;
    scene.width = 760;
    scene.height = 480;
    scene.program = kFiles;
    SceneRenderer renderer;
    const LearnerProgram program = LearnerProgram::fromSource(kFiles, p.vertex, p.fragment);
    const LearnerTrace trace = LearnerTrace::build(kFiles, p.vertex, p.fragment);
    std::size_t rows = 0;
    for (auto _ : state) {
        rows = analyzeLines(renderer, trace, sceneRequest(scene, program, 240, 320, false))
                   .variables.size();
    }
    if (rows < 15) state.SkipWithError("no table at the pixel");
}
BENCHMARK(BM_InspectTable)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace
}  // namespace phonglab

BENCHMARK_MAIN();
