// `phonglab explain --pixel X,Y`: every figure of the lighting at one pixel, from the GL shader
// and from the CPU reference side by side, with the largest difference.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/output_file.h"
#include "cli/pixel_option.h"
#include "cli/scene_flags.h"
#include "cli/strengths_option.h"
#include "exercise/battery.h"
#include "exercise/battery_images.h"
#include "exercise/constant_fit.h"
#include "exercise/expected_scene.h"
#include "exercise/figure_text.h"
#include "exercise/line_analysis.h"
#include "exercise/line_json.h"
#include "image/lobe_plot.h"
#include "image/png_io.h"
#include "platform/headless_context.h"
#include "reference/reference_check.h"
#include "reference/reference_renderer.h"
#include "render/gpu_ledger.h"
#include "render/learner_trace.h"
#include "render/render_image.h"
#include "scene/lighting_frame.h"
#include "scene/usage_error.h"
#include "scene/value_parsing.h"
#include "util/json_text.h"

namespace phonglab {

namespace {
using Json = nlohmann::ordered_json;

struct ExplainArgs {
    std::string pixel;
    std::string lobe;  // --lobe FILE.png, empty when not given
    bool json = false;
    std::string custom;     // --custom, empty when not given
    std::string exercise;   // --exercise NAME: the program's constants found as check finds them
    std::string strengths;  // --strengths A,D,S,N: the program's constants, given
    SceneArgs scene;
};

Json vec(const glm::vec3& v) {
    return Json::array({v.x, v.y, v.z});
}

Rgba8 toRgb8(const glm::vec3& c) {
    auto u = [](float v) {
        return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    };
    return {u(c.x), u(c.y), u(c.z), 255};
}

// The ledger's figures under the keys; `rgb8` is given, not derived, for the GL side.
// With --gamma srgb, "encoded" is the clamped colour through the sRGB curve: what rgb8 rounds.
Json ledgerJson(const PixelLedger& l, const Rgba8& rgb8, Gamma gamma) {
    Json j;
    j["position"] = vec(l.position);
    j["normal_interpolated"] = vec(l.normalInterpolated);
    j["normal"] = vec(l.normal);
    Json lights = Json::array();
    for (const LightLedger& t : l.lights) {
        Json light = Json::object();
        for (const LightLedgerField& f : kLightLedgerFields) {
            light[std::string(f.key)] = f.vector != nullptr ? vec(t.*f.vector) : Json(t.*f.scalar);
        }
        lights.push_back(light);
    }
    j["lights"] = lights;
    if (l.maps) {
        const MapLedger& m = *l.maps;
        j["maps"] = {{"uv", Json::array({m.uv.x, m.uv.y})},
                     {"level_of_detail", m.levelOfDetail},
                     {"diffuse_texel", vec(m.texels.diffuse)},
                     {"specular_texel", vec(m.texels.specular)},
                     {"emission_texel", vec(m.texels.emission)}};
    }
    j["color_unclamped"] = vec(l.colorUnclamped);
    j["color"] = vec(glm::clamp(l.colorUnclamped, 0.0f, 1.0f));
    if (gamma != Gamma::Linear) j["encoded"] = vec(encodeOutput(gamma, l.colorUnclamped));
    j["rgb8"] = Json::array({rgb8.r, rgb8.g, rgb8.b});
    if (l.gouraud) {
        Json vertices = Json::array();
        for (int k = 0; k < 3; ++k) {
            vertices.push_back({{"position", vec(l.gouraud->corners[k])},
                                {"color", vec(l.gouraud->cornerColors[k])}});
        }
        j["vertices"] = vertices;
        j["barycentric"] = vec(l.gouraud->barycentric);
        j["fragment_color_unclamped"] = vec(l.fragmentColor);
        j["gouraud_error"] = vec(l.colorUnclamped - l.fragmentColor);
    }
    return j;
}

// The largest difference of any number in a and b (same shape), relative to max(1, |b|).
double maxDifference(const Json& a, const Json& b) {
    if (a.is_number() && b.is_number()) {
        const double x = a.get<double>();
        const double y = b.get<double>();
        return std::abs(x - y) / std::max(1.0, std::abs(y));
    }
    double worst = 0.0;
    if (a.is_array() && b.is_array() && a.size() == b.size()) {
        for (std::size_t i = 0; i < a.size(); ++i)
            worst = std::max(worst, maxDifference(a[i], b[i]));
    } else if (a.is_object() && b.is_object()) {
        for (const auto& [key, value] : a.items()) {
            if (b.contains(key)) worst = std::max(worst, maxDifference(value, b[key]));
        }
    }
    return worst;
}

// One scene's two ledgers at the pixel: {"cpu figures..., "gpu": {...}, "max_difference"}.
Json explainIn(SceneRenderer& renderer, const MeshSource& meshes, const Scene& scene, int x, int y,
               const Rgba8& glPixel) {
    const PixelLedger cpu = referenceLedger(scene, x, y, meshes);
    const Gamma gamma = scene.shading.gamma;
    Json j = ledgerJson(cpu, toRgb8(encodeOutput(gamma, cpu.colorUnclamped)), gamma);
    const PixelLedger gpu = gpuLedger(renderer, scene, x, y, cpu);
    j["gpu"] = ledgerJson(gpu, glPixel, gamma);
    // rgb8 is compared exactly below; here the floats.
    j["max_difference"] = maxDifference(j["gpu"], j);
    return j;
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}
std::string text(const Json& v) {
    if (v.is_number()) return num(v.get<double>());
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i].get<double>());
    return s + ")";
}

// A row whose two sides differ by more than float evaluation does is marked.
constexpr double kRowDiffers = 1e-3;

// GL filters an 8-bit map in 8-bit steps (llvmpipe's texels come out whole 1/255ths), the
// reference in floats: a texel row differs when it is past the GL tests' 3/255.
constexpr double kTexelRowDiffers = 3.0 / 255.0;

void printRow(const std::string& name, const Json& cpu, const Json& gpu,
              double tolerance = kRowDiffers) {
    const bool differs = maxDifference(gpu, cpu) > tolerance;
    std::printf("  %-22s %-38s %s%s\n", name.c_str(), text(cpu).c_str(), text(gpu).c_str(),
                differs ? "   <- differs" : "");
}

void printLedger(const Json& j) {
    std::printf("  %-22s %-38s %s\n", "", "CPU reference", "GL shader");
    const Json& g = j["gpu"];
    for (const char* k : {"position", "normal_interpolated", "normal"}) printRow(k, j[k], g[k]);
    for (std::size_t i = 0; i < j["lights"].size(); ++i) {
        std::printf("  light %zu\n", i);
        for (const auto& [key, value] : j["lights"][i].items()) {
            printRow("  " + key, value, g["lights"][i][key]);
        }
    }
    if (j.contains("vertices")) {
        std::printf("  vertex evaluation (Gouraud)\n");
        for (std::size_t k = 0; k < 3; ++k) {
            printRow("  vertex " + std::to_string(k), j["vertices"][k]["position"],
                     g["vertices"][k]["position"]);
            printRow("    lit colour", j["vertices"][k]["color"], g["vertices"][k]["color"]);
        }
        printRow("  barycentric", j["barycentric"], g["barycentric"]);
        printRow("  per-fragment colour", j["fragment_color_unclamped"],
                 g["fragment_color_unclamped"]);
        printRow("  gouraud error", j["gouraud_error"], g["gouraud_error"]);
    }
    if (j.contains("maps")) {
        std::printf("  lighting maps\n");
        for (const auto& [key, value] : j["maps"].items()) {
            printRow("  " + key, value, g["maps"][key],
                     key.ends_with("_texel") ? kTexelRowDiffers : kRowDiffers);
        }
    }
    for (const char* k : {"color_unclamped", "color", "encoded", "rgb8"}) {
        if (j.contains(k)) printRow(k, j[k], g[k]);
    }
    std::printf("  %-22s %s\n", "max difference", num(j["max_difference"].get<double>()).c_str());
}

// Your own code's colour at the pixel beside the chapter's model: all that a program of one's
// own shows (its inner figures are its own), each value named.
void printYours(const Json& j) {
    const Json& y = j["yours"];
    const bool differs = y["rgb8"] != j["rgb8"];
    std::printf("  %-22s rgb8 %s; the model's (the CPU column's) %s%s\n",
                y["by"].get<std::string>().c_str(), text(y["rgb8"]).c_str(),
                text(j["rgb8"]).c_str(), differs ? "   <- differs" : "   (the same)");
}

int runExplain(const ExplainArgs& args) {
    Scene scene = buildScene(args.scene);
    useCustomModel(scene, args.scene, args.custom);
    if ((!args.exercise.empty() || !args.strengths.empty()) && !scene.program) {
        throw UsageError(std::string(args.exercise.empty() ? "--strengths" : "--exercise") +
                         " says your program's constants: give --vertex FILE --fragment FILE too");
    }
    if (!args.exercise.empty() && !args.strengths.empty()) {
        throw UsageError("--exercise and --strengths both say your program's constants: give one");
    }
    const std::optional<LearnerConstants> given = strengthsOption(args.strengths);
    std::optional<Exercise> exercise;
    if (!args.exercise.empty()) {
        exercise = exerciseNamed(args.exercise);
        if (!exercise) {
            throw UsageError("--exercise", args.exercise, exerciseRefusalText(args.exercise));
        }
    }
    const auto [x, y] = parsePixelOption("--pixel", args.pixel, scene);
    ShaderLibrary shaders = shaderLibraryWith(args.custom);
    std::unique_ptr<OutputFile> lobeFile;
    if (!args.lobe.empty()) lobeFile = std::make_unique<OutputFile>("--lobe", args.lobe, ".png");

    MeshLibrary library;
    loadSceneInputs(library, scene);
    const MeshSource meshes = library.source();
    HeadlessContext context;
    SceneRenderer renderer(std::move(shaders), {}, meshes);
    // Your own code: the learner's program, or the --custom function. The CPU reference
    // computes the chapter's model only; the GL figures are phonglab's shader's, and your
    // code's colour is set beside the model's.
    const std::optional<LearnerProgram> learner = learnerProgramFor(scene, renderer.shaders().es());
    // The model's column at the program's own constants, not the scene's: given, or found from
    // the exercise's battery as check finds them (the exercises whose uniforms phonglab sets
    // have none of their own: the scene's values are the program's).
    std::string constantsSaid;
    std::optional<LearnerConstants> constants = given;
    if (exercise && !(*exercise)->traits.setsUniforms()) {
        const std::vector<BatteryScene> battery = exerciseBattery(*exercise);
        const std::vector<Image> images = drawBattery(renderer, *learner, battery);
        constants = rounded((*exercise)->traits, findConstants(*exercise, battery, images));
        constantsSaid = "found as check " + args.exercise + " finds them: ";
    } else if (given) {
        constantsSaid = "given: ";
    }
    if (exercise) scene = shadedFor((*exercise)->traits, scene, scene.shading.mistake);
    if (constants) {
        const ExerciseTraits traits = exercise ? (*exercise)->traits : ExerciseTraits{};
        for (MaterialSpec& m : scene.materials) {
            m.ambient = constants->ambient;
            m.diffuse = constants->diffuse;
            m.specular = traits.specular ? constants->specular : 0.0f;
            m.shininess = constants->shininess;
        }
        scene.shading.specularGuard = constants->specularGuard;
        constantsSaid += "ambient " + figureText(constants->ambient) + ", diffuse " +
                         figureText(constants->diffuse) + ", specular " +
                         figureText(constants->specular) + ", shininess " +
                         figureText(constants->shininess) + ", " +
                         (constants->specularGuard ? "a guard" : "no guard");
    }
    const bool custom = scene.shading.model == LightingModel::Custom;
    const bool yours = learner.has_value() || custom;
    // What `render` writes at this pixel (the same draw, only that pixel shaded).
    DrawDescription pixelDraw = DrawDescription{}.inRegion({x, y, 1, 1});
    if (learner) pixelDraw = pixelDraw.withProgram(*learner);
    const Rgba8 drawn = renderImage(renderer, scene, pixelDraw).at(x, y);
    std::optional<Rgba8> phonglabs;  // the chapter's shader's pixel, when yours drew the image
    if (yours) {
        Scene chapter = scene;
        chapter.shading.model = LightingModel::Chapter;
        chapter.program.reset();
        phonglabs =
            renderImage(renderer, chapter, DrawDescription{}.inRegion({x, y, 1, 1})).at(x, y);
    }
    const Rgba8 glPixel = phonglabs.value_or(drawn);

    Json j;
    j["pixel"] = {x, y};
    const PixelLedger hit = referenceLedger(scene, x, y, meshes);
    static constexpr const char* kHits[] = {"background", "object", "light"};
    j["hit"] = kHits[static_cast<int>(hit.hit)];
    if (hit.hit == SurfaceKind::Object) {
        j["object"] = hit.object;
        if (frameObjectCount(scene) != scene.objects.size()) j["copy"] = hit.copy;
        // Positions and vectors in world space; view space as the shader sees them there.
        Scene world = scene;
        if (world.shading.space == LightingSpace::View) world.shading.space = LightingSpace::World;
        if (custom) world.shading.model = LightingModel::Chapter;  // the GL figures: phonglab's
        world.program.reset();
        const Json w = explainIn(renderer, meshes, world, x, y, glPixel);
        for (const auto& [key, value] : w.items()) j[key] = value;
        if (yours) {
            j["cpu_model"] = "chapter";
            if (!constantsSaid.empty()) j["constants"] = constantsSaid;
            j["yours"] = {
                {"by", learner ? "your program" : "your customLight"},
                {"rgb8", Json::array({drawn.r, drawn.g, drawn.b})},
                {"differs",
                 !(drawn == toRgb8(encodeOutput(scene.shading.gamma, hit.colorUnclamped)))}};
        }
        if (scene.shading.space == LightingSpace::View ||
            scene.shading.mistake == Mistake::MixedSpaces) {
            Scene view = scene;
            if (custom) view.shading.model = LightingModel::Chapter;
            view.program.reset();
            j["view_space"] = explainIn(renderer, meshes, view, x, y, glPixel);
            j["max_difference"] = std::max(j["max_difference"].get<double>(),
                                           j["view_space"]["max_difference"].get<double>());
        }
    } else {
        if (hit.hit == SurfaceKind::LightCube) j["light"] = hit.index;
        j["color"] = vec(glm::clamp(hit.colorUnclamped, 0.0f, 1.0f));
        j["rgb8"] = Json::array({drawn.r, drawn.g, drawn.b});
    }

    // The learner's program line by line: every variable at this pixel beside what it should
    // be, matched over more pixels of the scene.
    std::optional<LineAnalysis> lines;
    if (learner && hit.hit == SurfaceKind::Object) {
        const LearnerTrace trace =
            LearnerTrace::build(*scene.program, learner->vertexText(), learner->fragmentText());
        lines = sceneLineAnalysis(renderer, *learner, trace, scene, x, y, 0.0f, meshes);
        j.update(lineAnalysisJson(*lines));
    }

    if (lobeFile) {
        if (hit.hit != SurfaceKind::Object || hit.lights.empty()) {
            throw UsageError("--lobe: pixel " + args.pixel + " shows no object, so it has no lobe");
        }
        Scene world = scene;
        world.shading.space = LightingSpace::World;
        const PixelLedger l = referenceLedger(world, x, y, meshes);
        const Material& m = l.material;
        const Lobe lobe = lobeAt(l.normal, l.lights[0].toLight, l.lights[0].toViewer, m.shininess,
                                 scene.shading.specular == SpecularModel::Blinn);
        lobeFile->write(encodePng(lobePlot(lobe)));
        lobeFile->commit();
        j["lobe"] = {{"file", args.lobe}, {"specular_at_view", lobe.specularAtView}};
    }
    if (args.json) {
        std::cout << jsonText(j, 2) << '\n';
        return 0;
    }
    std::printf("pixel (%d, %d) of %dx%d, %s: ", x, y, scene.width, scene.height,
                describe(scene.shading).c_str());
    if (hit.hit != SurfaceKind::Object) {
        std::printf("%s%s, rgb8 %s\n", j["hit"].get<std::string>().c_str(),
                    hit.hit == SurfaceKind::LightCube
                        ? (" cube of light " + std::to_string(hit.index)).c_str()
                        : "",
                    text(j["rgb8"]).c_str());
        return 0;
    }
    std::printf("object %zu%s (%s); world space\n", hit.object,
                j.contains("copy") ? (", copy " + std::to_string(hit.copy)).c_str() : "",
                meshText(scene.objects[hit.object].mesh).c_str());
    if (yours) {
        std::printf(
            "  the CPU column is the chapter's model at %s, the GL column phonglab's "
            "shader; %s (below the table)\n",
            constantsSaid.empty() ? "the scene's values"
                                  : ("your constants (" + constantsSaid + ")").c_str(),
            learner ? "your program gives only its colour" : "your customLight's colour");
    }
    printLedger(j);
    if (yours) printYours(j);
    if (j.contains("view_space")) {
        std::printf("as the shader sees them in view space\n");
        printLedger(j["view_space"]);
    }
    if (lines) {
        if (!lines->unavailable.empty()) {
            std::printf("your program line by line: %s\n", lines->unavailable.c_str());
        } else {
            std::printf(
                "your program line by line at this pixel (matched over %d pixels; %s):\n%s",
                lines->points,
                lines->first
                    ? ("the first wrong line is " + std::to_string(lines->first->line) + " of " +
                       lines->first->file)
                          .c_str()
                    : (lines->imagesPass
                           ? "your image is the reference's: no line is wrong"
                           : "no line is wrong: where your image differs, your strengths or "
                             "shininess are not the scene's"),
                variablesTable(lines->variables).c_str());
            if (!lines->cornersMissing.empty())
                std::printf("(%s)\n", lines->cornersMissing.c_str());
            if (!lines->truncated.empty()) std::printf("(%s)\n", lines->truncated.c_str());
        }
    }
    return 0;
}
}  // namespace

CommandRunner addExplainCommand(CLI::App& app) {
    auto args = std::make_shared<ExplainArgs>();
    CLI::App* cmd = app.add_subcommand(
        "explain",
        "Every figure of the lighting at one pixel, from the GL shader and the CPU reference");
    cmd->add_option("--pixel", args->pixel,
                    "the pixel: X right, Y down, from the image's top-left pixel (its centre is "
                    "used)")
        ->required()
        ->type_name("X,Y");
    cmd->add_flag("--json", args->json, "print the figures as one JSON object");
    cmd->add_option("--lobe", args->lobe,
                    "also write light 0's lobes at the point as a plot: in the plane of N and L, "
                    "the diffuse cosine (grey) and the specular power (orange), V a white dot")
        ->type_name("FILE.png");
    addCustomOption(*cmd, args->custom);
    addLearnerOptions(*cmd, args->scene);
    cmd->add_option("--exercise", args->exercise,
                    "with your program: the model's column at your constants as check finds them "
                    "for this exercise (its scenes drawn with your program), the scene shaded as "
                    "the exercise asks; one of " +
                        exerciseListText())
        ->type_name("NAME");
    cmd->add_option("--strengths", args->strengths,
                    "with your program: the model's column at these constants, the ambient, "
                    "diffuse and specular strength and the shininess your shaders have")
        ->type_name("A,D,S,N");
    addSceneFlags(*cmd, args->scene);
    cmd->footer(
        "Exit status: 0 explained, 1 failure at run time (no GL), 2 bad usage (a pixel "
        "outside the image).");
    return [args] { return runExplain(*args); };
}

}  // namespace phonglab
