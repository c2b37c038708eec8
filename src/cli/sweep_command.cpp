// `phonglab sweep`: one scene over the values of one or two parameters, rendered in one GL
// context into a labelled contact sheet (exercise 2's row of shininess values), optionally each
// cell checked against the CPU reference.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/output_file.h"
#include "cli/progress_bar.h"
#include "cli/scene_flags.h"
#include "gl/gl_error.h"
#include "image/contact_sheet.h"
#include "image/png_io.h"
#include "platform/headless_context.h"
#include "reference/reference_check.h"
#include "render/render_image.h"
#include "scene/param_axis.h"
#include "scene/usage_error.h"
#include "scene/value_parsing.h"
#include "util/json_text.h"

namespace phonglab {

namespace {
struct SweepArgs {
    std::string output;
    std::string json;  // --json, empty when not given
    std::vector<std::string> params;
    std::string cell;  // --cell; empty: --size if given, else 320x240
    int wrap = 0;      // --wrap: one axis in rows of this many cells; 0: one row
    bool check = false;
    RenderPath path = RenderPath::Instanced;
    std::string custom;  // --custom, empty when not given
    SceneArgs scene;
};

// What a cell's check found.
struct CellCheck {
    ReferenceComparison comparison;
    bool within = false;
};

nlohmann::ordered_json differenceJson(const ImageDifference& d) {
    return {{"pixels", d.pixels}, {"max", d.maxDiff}, {"mean", d.worstMean()}};
}

int runSweep(const SweepArgs& args) {
    OutputFile output("-o", args.output, ".png");
    std::unique_ptr<OutputFile> jsonFile;
    if (!args.json.empty()) jsonFile = std::make_unique<OutputFile>("--json", args.json, ".json");
    const bool sizeGiven = args.scene.given.count("--size") != 0;
    const std::string cellText = !args.cell.empty() ? args.cell
                                 : sizeGiven        ? args.scene.given.at("--size").back()
                                                    : "320x240";
    const auto cell = parseSize(cellText);
    if (!cell || cell->width < 1 || cell->height < 1 || cell->width > 4096 || cell->height > 4096) {
        throw UsageError(args.cell.empty() ? "--size" : "--cell", cellText,
                         "WxH with each side a whole number 1..4096");
    }
    if (args.params.empty() || args.params.size() > 2) {
        throw UsageError("--param: give one (the columns) or two (columns, then rows); " +
                         std::to_string(args.params.size()) + " given");
    }
    Scene base = buildScene(args.scene);
    useCustomModel(base, args.scene, args.custom);
    ShaderLibrary shaders = shaderLibraryWith(args.custom);
    base.width = cell->width;
    base.height = cell->height;
    std::vector<ParamAxis> axes;
    for (const std::string& p : args.params) {
        axes.push_back(parseParamAxis(p, base));
        // Every cell has one size, the sheet's grid.
        if (axes.back().flag == "--size") {
            throw UsageError(
                "--param size: the cells of a sheet have one size; set it with --cell "
                "WxH");
        }
    }
    if (axes.size() == 2 && axes[0].flag == axes[1].flag) {
        throw UsageError("--param: the two axes are both " + axes[0].name +
                         "; expected two different parameters");
    }

    // Every cell's scene first, so that a value refused in combination (a mesh file, a light
    // list) is a usage error before any GL work.
    if (args.wrap != 0 && axes.size() == 2) {
        throw UsageError(
            "--wrap: lays one --param's values in rows; two axes are already a grid "
            "(leave out --wrap, or the second --param)");
    }
    SheetLabels labels;
    // A wrapped sheet's labels sit over each cell: the value alone when it is a name.
    const bool named = args.wrap != 0 && axes[0].flag == "--material";
    for (const std::string& v : axes[0].values) {
        labels.columns.push_back(named ? v : axes[0].name + " = " + v);
    }
    if (axes.size() == 2) {
        for (const std::string& v : axes[1].values) labels.rows.push_back(axes[1].name + " = " + v);
    }
    labels.wrap = args.wrap;
    const ContactSheet sheet(cell->width, cell->height, labels);
    // The largest image phonglab writes, checked before any rendering.
    constexpr int kMaxSheetSide = 16384;
    if (sheet.width() > kMaxSheetSide || sheet.height() > kMaxSheetSide) {
        throw UsageError("--cell " + cellText + ": a sheet of " + std::to_string(sheet.columns()) +
                         "x" + std::to_string(sheet.rows()) + " such cells would be " +
                         std::to_string(sheet.width()) + "x" + std::to_string(sheet.height()) +
                         " pixels; expected at most " + std::to_string(kMaxSheetSide) +
                         " a side (smaller cells, or fewer values)");
    }
    std::vector<Scene> scenes;
    MeshLibrary meshes;
    // Cell i's values: the first axis's along the columns (along the whole sheet, wrapped), the
    // second's down the rows.
    auto firstValue = [&](std::size_t i) {
        return args.wrap != 0 ? i : i % static_cast<std::size_t>(sheet.columns());
    };
    auto secondValue = [&](std::size_t i) { return i / static_cast<std::size_t>(sheet.columns()); };
    for (std::size_t i = 0; i < static_cast<std::size_t>(sheet.cellCount()); ++i) {
        Scene s = withParam(base, axes[0].flag, axes[0].values[firstValue(i)]);
        if (axes.size() == 2) {
            s = withParam(s, axes[1].flag, axes[1].values[secondValue(i)]);
        }
        validateScene(s);
        // The CPU reference computes the chapter's model only: a cell drawn with a --custom
        // function cannot be checked against it.
        if (args.check && !args.custom.empty() && s.shading.model == LightingModel::Custom) {
            throw UsageError(
                "--check: the CPU reference computes the chapter's model only, "
                "so cells drawn with the --custom function cannot be checked; "
                "leave out --check, or sweep the chapter's shadings");
        }
        if (args.check && s.program) {
            throw UsageError(
                "--check: cells drawn with your own program (--vertex, --fragment) are "
                "graded by phonglab check EXERCISE, not by --check, which holds phonglab's "
                "programs to the CPU reference");
        }
        loadSceneInputs(meshes, s);
        scenes.push_back(std::move(s));
    }

    HeadlessContext context;
    RendererOptions options;
    options.path = args.path;
    SceneRenderer renderer(std::move(shaders), options, meshes.source());
    // No parameter changes the program: the cells share one build.
    const std::optional<LearnerProgram> learner = learnerProgramFor(base, renderer.shaders().es());
    const DrawDescription draw =
        learner ? DrawDescription{}.withProgram(*learner) : DrawDescription{};
    std::vector<Image> images;
    std::vector<CellCheck> checks;
    {
        ProgressBar progress(static_cast<int>(scenes.size()), "cells");
        for (const Scene& s : scenes) {
            images.push_back(renderImage(renderer, s, draw));
            if (args.check) {
                const auto c =
                    compareWithReference(images.back(), renderReference(s, meshes.source()));
                checks.push_back({c, withinSpine(c)});
            }
            progress.update(static_cast<int>(images.size()));
        }
    }
    // Your program reads only the chapter's uniforms: a swept strength, exponent or shading
    // does not reach it (its constants are in its shaders), and the sheet would say nothing.
    if (learner && images.size() > 1 &&
        std::all_of(images.begin(), images.end(), [&](const Image& i) { return i == images[0]; })) {
        std::cerr << "phonglab: warning: every cell is the same image: your program does not read "
                  << (axes.size() == 1 ? axes[0].name : axes[0].name + " or " + axes[1].name)
                  << " (it sees model, view, projection, lightPos, viewPos, lightColor, "
                     "objectColor and time; its strengths are constants in its shaders)\n";
    }
    const Image img = sheet.compose(images);
    output.write(encodePng(img));

    int failed = 0;
    nlohmann::ordered_json cells = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        const int r = static_cast<int>(i) / sheet.columns(),
                  c = static_cast<int>(i) % sheet.columns();
        nlohmann::ordered_json j;
        j["row"] = r;
        j["column"] = c;
        j["x"] = sheet.cellX(c);
        j["y"] = sheet.cellY(r);
        j["width"] = cell->width;
        j["height"] = cell->height;
        j["params"][axes[0].name] = axes[0].values[firstValue(i)];
        if (axes.size() == 2) j["params"][axes[1].name] = axes[1].values[secondValue(i)];
        auto command = renderCommandFor(scenes[i], "cell.png");
        if (command && !args.custom.empty() && scenes[i].shading.model == LightingModel::Custom) {
            *command += " --custom " + args.custom;  // the function the cell was drawn with
        }
        j["command"] = command ? nlohmann::ordered_json(*command) : nlohmann::ordered_json(nullptr);
        if (args.check) {
            const CellCheck& k = checks[i];
            j["check"] = {{"object", differenceJson(k.comparison.object)},
                          {"light_cube", differenceJson(k.comparison.lightCube)},
                          {"background", differenceJson(k.comparison.background)},
                          {"within", k.within}};
            if (!k.within) ++failed;
            std::cout << (k.within ? "ok    " : "OVER  ") << labels.columns[firstValue(i)]
                      << (axes.size() == 2 ? ", " + labels.rows[secondValue(i)] : "") << ": "
                      << describe(k.comparison) << '\n';
        }
        cells.push_back(std::move(j));
    }
    if (jsonFile) {
        nlohmann::ordered_json doc;
        doc["sheet"] = {{"width", img.width()}, {"height", img.height()}};
        doc["columns"] = {{"param", axes[0].name}, {"values", axes[0].values}};
        doc["rows"] = axes.size() == 2 ? nlohmann::ordered_json{{"param", axes[1].name},
                                                                {"values", axes[1].values}}
                                       : nlohmann::ordered_json(nullptr);
        doc["cells"] = std::move(cells);
        if (args.check) {
            doc["check"] = {{"cells", scenes.size()},
                            {"over", failed},
                            {"object_max", kObjectTolerance.maxDiff},
                            {"object_mean", kObjectTolerance.meanDiff},
                            {"flat_max", kFlatMaxDiff}};
        }
        const std::string text = jsonText(doc, 2) + "\n";
        jsonFile->write({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
    }
    // The JSON first: a failure there leaves neither file.
    if (jsonFile) jsonFile->commit();
    output.commit();
    std::cout << "phonglab: wrote "
              << std::filesystem::absolute(args.output).lexically_normal().string() << " ("
              << img.width() << "x" << img.height() << ", " << sheet.columns() << "x"
              << sheet.rows() << " cells of " << cell->width << "x" << cell->height << "; "
              << gl::rendererString() << ")\n";
    if (args.check) {
        std::cout << "check: " << scenes.size() - static_cast<std::size_t>(failed) << " of "
                  << scenes.size() << " cells within the reference thresholds (object max "
                  << kObjectTolerance.maxDiff << "/255, mean " << kObjectTolerance.meanDiff
                  << "/255)\n";
    }
    return failed == 0 ? 0 : kExitRuntime;
}
}  // namespace

CommandRunner addSweepCommand(CLI::App& app) {
    auto args = std::make_shared<SweepArgs>();
    CLI::App* cmd = app.add_subcommand(
        "sweep",
        "Render the scene for each value of one or two parameters into one labelled contact "
        "sheet (a column per value of the first --param, a row per value of the second)");
    cmd->add_option("-o,--output", args->output, "the PNG file to write")
        ->required()
        ->type_name("SHEET.png");
    cmd->add_option("--param", args->params,
                    "NAME=V1,V2,... or NAME=A:B:STEP: a scene flag without its dashes and its "
                    "values (shininess=2,4,8; shading=phong,gouraud; light-pos=1,0,2;0,1,2 with "
                    "';' between values that have commas; material=all: every name a flag "
                    "takes); once for columns, again for rows")
        ->type_name("NAME=VALUES")
        ->required()
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd->add_option("--cell", args->cell,
                    "each cell's size in pixels (default: --size when given, else 320x240)")
        ->type_name("WxH");
    cmd->add_option("--wrap", args->wrap,
                    "with one --param: its values in rows of at most N cells, each labelled (the "
                    "Materials chapter's table: --param material=all --wrap 6)")
        ->type_name("N")
        ->check(CLI::Range(1, 64));
    cmd->add_option("--json", args->json,
                    "also write each cell's place, values and render command (and, with --check, "
                    "its difference from the reference) to this file")
        ->type_name("CELLS.json");
    cmd->add_flag("--check", args->check,
                  "render every cell with the CPU reference too, print each cell's difference, "
                  "and exit 1 when any is over the thresholds the GL tests use");
    addRenderPathOption(*cmd, args->path);
    addCustomOption(*cmd, args->custom);
    addLearnerOptions(*cmd, args->scene);
    addSceneFlags(*cmd, args->scene);
    cmd->footer(
        "Exit status: 0 written (and, with --check, every cell within the thresholds), 1 a cell "
        "over them or a failure at run time, 2 bad usage.");
    return [args] { return runSweep(*args); };
}

}  // namespace phonglab
