// `phonglab tessellation`: exercise 4's question (how many vertices until Gouraud looks like
// Phong?) answered as a plot of their difference against the vertex count, and a CSV.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.h"
#include "cli/output_file.h"
#include "cli/scene_flags.h"
#include "image/line_plot.h"
#include "image/png_io.h"
#include "platform/headless_context.h"
#include "render/tessellation_sweep.h"
#include "scene/usage_error.h"

namespace phonglab {

namespace {
struct TessellationArgs {
    std::string shape = "sphere";
    int from = 2;
    int to = 256;
    std::string output;
    std::string csv;
    SceneArgs scene;
};

constexpr std::pair<const char*, MeshShape> kShapes[] = {{"sphere", MeshShape::Sphere},
                                                         {"cube", MeshShape::Cube},
                                                         {"torus", MeshShape::Torus},
                                                         {"plane", MeshShape::Plane}};

MeshShape shapeNamed(const std::string& name) {
    for (const auto& [n, s] : kShapes) {
        if (name == n) return s;
    }
    throw UsageError("--shape", name, "one of sphere, cube, torus or plane");
}

// A bar on stderr, redrawn in place: only for a person watching a terminal.
class Progress {
  public:
    explicit Progress(std::size_t total) : total_(total), on_(::isatty(STDERR_FILENO) == 1) {}
    void step(std::size_t done, const std::string& what) {
        if (!on_) return;
        constexpr int kWidth = 30;
        const int filled = static_cast<int>(kWidth * done / total_);
        std::fprintf(stderr, "\r[%s%s] %zu/%zu %-16s", std::string(filled, '#').c_str(),
                     std::string(kWidth - filled, '.').c_str(), done, total_, what.c_str());
        if (done == total_) std::fprintf(stderr, "\n");
        std::fflush(stderr);
    }

  private:
    std::size_t total_;
    bool on_;
};

std::string csvText(const std::vector<TessellationRow>& rows) {
    std::ostringstream s;
    s << "density,mesh,vertices,triangles,object_pixels,mean_difference,max_difference\n";
    for (const TessellationRow& r : rows) {
        char mean[32];
        std::snprintf(mean, sizeof mean, "%.4f", r.meanDifference);
        s << r.density << ",\"" << r.mesh << "\"," << r.vertices << ',' << r.triangles << ','
          << r.objectPixels << ',' << mean << ',' << r.maxDifference << '\n';
    }
    return s.str();
}

int runTessellation(const TessellationArgs& args) {
    const MeshShape shape = shapeNamed(args.shape);
    const int lo = minDensity(shape), hi = maxDensity(shape);
    const std::string range =
        "a whole number " + std::to_string(lo) + ".." + std::to_string(hi) + " for " + args.shape;
    if (args.from < lo || args.from > hi) {
        throw UsageError("--from", std::to_string(args.from), range);
    }
    if (args.to < lo || args.to > hi) throw UsageError("--to", std::to_string(args.to), range);
    if (args.to <= args.from) {
        throw UsageError("--to", std::to_string(args.to),
                         "more than --from (" + std::to_string(args.from) + ")");
    }
    OutputFile png("-o", args.output, ".png");
    std::unique_ptr<OutputFile> csv;
    if (!args.csv.empty()) csv = std::make_unique<OutputFile>("--csv", args.csv, ".csv");
    const Scene scene = buildScene(args.scene);
    refuseLearnerProgram(scene, "tessellation");
    MeshLibrary meshes;
    loadSceneInputs(meshes, scene);

    HeadlessContext context;
    SceneRenderer renderer(ShaderLibrary::fromEnvironment(), {}, meshes.source());
    const std::vector<int> densities = sweepDensities(args.from, args.to);
    Progress progress(densities.size());
    const std::vector<TessellationRow> rows =
        tessellationSweep(renderer, meshes.source(), scene, shape, densities, [&](std::size_t i) {
            progress.step(i + 1, meshText(shapeAtDensity(shape, densities[i])));
            meshes.dropUnused();  // one density's mesh at a time
        });

    LinePlot plot;
    plot.title = "Gouraud against Phong: " + args.shape + ", " + std::to_string(args.from) +
                 " to " + std::to_string(args.to);
    plot.xLabel = "vertices (log scale)";
    plot.yLabel = "difference (1/255)";
    PlotSeries mean{"mean difference", {40, 90, 200, 255}, {}, {}};
    PlotSeries max{"max difference", {210, 60, 40, 255}, {}, {}};
    for (const TessellationRow& r : rows) {
        mean.x.push_back(static_cast<double>(r.vertices));
        mean.y.push_back(r.meanDifference);
        max.x.push_back(static_cast<double>(r.vertices));
        max.y.push_back(r.maxDifference);
    }
    plot.series = {max, mean};
    png.write(encodePng(plotImage(plot)));
    if (csv) {
        const std::string text = csvText(rows);
        csv->write(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
    }
    // Both files land together, or neither does.
    if (csv) csv->commit();
    png.commit();
    std::cout << "density  vertices  mean  max\n";
    for (const TessellationRow& r : rows) {
        std::printf("%7d %9zu %5.2f %4d\n", r.density, r.vertices, r.meanDifference,
                    r.maxDifference);
    }
    std::cout << "phonglab: wrote " << args.output << (csv ? " and " + args.csv : "") << '\n';
    return 0;
}
}  // namespace

CommandRunner addTessellationCommand(CLI::App& app) {
    auto args = std::make_shared<TessellationArgs>();
    CLI::App* cmd = app.add_subcommand(
        "tessellation",
        "Exercise 4: render Phong and Gouraud at rising mesh densities and plot how far apart "
        "they are against the vertex count");
    cmd->add_option("--shape", args->shape, "sphere, cube, torus or plane (default sphere)")
        ->type_name("SHAPE");
    addWholeNumberOption(*cmd, "--from", args->from, 1, kMaxShapeSegments,
                         "the lowest density: segments (sphere, torus) or divisions (cube, plane); "
                         "sphere and torus start at 3 (default 2, raised to 3 for them)");
    addWholeNumberOption(*cmd, "--to", args->to, 1, kMaxShapeSegments,
                         "the highest density (default 256)");
    cmd->add_option("-o,--output", args->output, "the plot to write")
        ->required()
        ->type_name("FILE.png");
    cmd->add_option("--csv", args->csv, "also write the figures, one row a density")
        ->type_name("FILE.csv");
    addSceneFlags(*cmd, args->scene);
    cmd->footer("Exit status: 0 written, 1 failure at run time, 2 bad usage.");
    return [args] {
        TessellationArgs a = *args;
        // The default start suits every shape: sphere and torus begin at their smallest, 3.
        if (a.from == 2 && minDensity(shapeNamed(a.shape)) == 3) a.from = 3;
        return runTessellation(a);
    };
}

}  // namespace phonglab
