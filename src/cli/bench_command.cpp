// `phonglab bench`: frame times of the headless renderer, and of the clear-only floor.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/scene_flags.h"
#include "gl/gl_error.h"
#include "platform/headless_context.h"
#include "render/offscreen_target.h"
#include "render/scene_renderer.h"
#include "util/frame_stats.h"
#include "util/json_text.h"

namespace phonglab {

namespace {
struct BenchArgs {
    int frames = 200;
    bool floor = false;
    bool json = false;
    RenderPath path = RenderPath::Instanced;
    SceneArgs scene;
};

constexpr int kWarmupFrames = 10;  // shader compilation and first-touch allocations

template <typename Frame>
FrameStats timeFrames(int frames, Frame frame) {
    for (int i = 0; i < kWarmupFrames; ++i) frame();
    std::vector<double> ms;
    ms.reserve(static_cast<std::size_t>(frames));
    for (int i = 0; i < frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        frame();
        const auto end = std::chrono::steady_clock::now();
        ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    }
    return summarize(std::move(ms));
}

// The process's peak resident memory so far (getrusage: kilobytes on Linux).
double peakResidentMiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

void printLine(const char* label, const FrameStats& s) {
    std::printf("%-17s median %8.3f ms   p95 %8.3f ms   %9.1f fps\n", label, s.medianMs, s.p95Ms,
                s.fps());
}

int runBench(const BenchArgs& args) {
    const Scene scene = buildScene(args.scene);
    refuseLearnerProgram(scene, "bench");
    MeshLibrary meshes;
    loadSceneInputs(meshes, scene);
    HeadlessContext context;
    RendererOptions options;
    options.path = args.path;
    SceneRenderer renderer(ShaderLibrary::fromEnvironment(), options, meshes.source());
    renderer.compileAll(scene);
    OffscreenTarget target(scene.width, scene.height);
    target.bind();
    Image pixels(scene.width, scene.height);

    // glFinish makes each sample the whole frame's GPU work, not just the time to queue it.
    const FrameStats render = timeFrames(args.frames, [&] {
        renderer.draw(scene);
        glFinish();
    });
    const FrameStats readback = timeFrames(args.frames, [&] {
        renderer.draw(scene);
        target.readbackInto(pixels);
    });
    FrameStats floor;
    if (args.floor) {
        floor = timeFrames(args.frames, [&] {
            glClearColor(scene.background.x, scene.background.y, scene.background.z, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            target.readbackInto(pixels);
        });
    }
    gl::checkGlError("benchmarking");

    const std::string rendererName = gl::rendererString();
    if (args.json) {
        nlohmann::json j = {{"renderer", rendererName},
                            {"gl_version", gl::versionString()},
                            {"platform", context.platformName()},
                            {"width", scene.width},
                            {"height", scene.height},
                            {"frames", args.frames},
                            {"shading", describe(scene.shading)},
                            {"lights", scene.lights.size()},
                            {"objects", renderer.lastDrawStats().objects},
                            {"render_path", kRenderPathNames[static_cast<std::size_t>(args.path)]},
                            {"culled", renderer.lastDrawStats().culled},
                            {"occluded", renderer.lastDrawStats().occluded},
                            {"draw_calls", renderer.lastDrawStats().drawCalls},
                            {"render_ms_median", render.medianMs},
                            {"render_ms_p95", render.p95Ms},
                            {"render_fps", render.fps()},
                            {"readback_ms_median", readback.medianMs},
                            {"readback_ms_p95", readback.p95Ms},
                            {"readback_fps", readback.fps()},
                            {"peak_rss_mib", peakResidentMiB()}};
        if (args.floor) {
            j["floor_ms_median"] = floor.medianMs;
            j["floor_ms_p95"] = floor.p95Ms;
            j["floor_fps"] = floor.fps();
        }
        std::cout << jsonText(j, 2) << '\n';
        return 0;
    }
    std::printf("renderer: %s (%s, OpenGL %s)\n", rendererName.c_str(),
                context.platformName().c_str(), gl::versionString().c_str());
    const DrawStats& drawn = renderer.lastDrawStats();
    std::printf("scene: %dx%d, %s, %zu light(s), %zu object(s); %d frames after %d warm-up\n",
                scene.width, scene.height, describe(scene.shading).c_str(), scene.lights.size(),
                drawn.objects, args.frames, kWarmupFrames);
    std::printf("path: %s; %zu outside the view, %zu hidden (not drawn); %zu draw call(s)\n",
                std::string(kRenderPathNames[static_cast<std::size_t>(args.path)]).c_str(),
                drawn.culled, drawn.occluded, drawn.drawCalls);
    printLine("render", render);
    printLine("render+readback", readback);
    std::printf("peak resident memory %.0f MiB\n", peakResidentMiB());
    if (args.floor) {
        printLine("clear+readback", floor);
        std::printf("render+readback is %.2fx the clear-only floor\n",
                    floor.medianMs > 0 ? readback.medianMs / floor.medianMs : 0.0);
    }
    return 0;
}
}  // namespace

CommandRunner addBenchCommand(CLI::App& app) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand("bench", "Time headless frames of the scene");
    addWholeNumberOption(*cmd, "--frames", args->frames, 1, 100000, "frames to time (default 200)");
    cmd->add_flag("--floor", args->floor, "also time a frame that only clears and reads back");
    cmd->add_flag("--json", args->json, "print the figures as one JSON object");
    addRenderPathOption(*cmd, args->path);
    addSceneFlags(*cmd, args->scene);
    return [args] { return runBench(*args); };
}

}  // namespace phonglab
