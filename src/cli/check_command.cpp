// `phonglab check EXERCISE --vertex FILE --fragment FILE`: the learner's own chapter code drawn on
// the exercise's battery of scenes and graded against the reference (exercise/grade.h).
#include <filesystem>
#include <iostream>
#include <memory>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/scene_flags.h"
#include "cli/strengths_option.h"
#include "exercise/battery_images.h"
#include "exercise/declared_constants.h"
#include "exercise/expected_scene.h"
#include "exercise/grade.h"
#include "exercise/line_analysis.h"
#include "exercise/report_json.h"
#include "exercise/report_text.h"
#include "image/atomic_file.h"
#include "image/heat_map.h"
#include "image/png_io.h"
#include "platform/headless_context.h"
#include "reference/reference_renderer.h"
#include "render/render_image.h"
#include "scene/usage_error.h"
#include "scene/value_parsing.h"
#include "util/json_text.h"
#include "util/shell_word.h"

namespace phonglab {

namespace {
struct CheckArgs {
    std::string exercise;
    LearnerShaderFiles learner;
    bool json = false;
    std::string folder;     // -o: the first failing scene's images
    std::string strengths;  // --strengths A,D,S,N
};

// The `phonglab render` line that draws scene b with the learner's files.
std::string renderCommand(const BatteryScene& b, const LearnerShaderFiles& f, std::size_t i) {
    std::string s = "phonglab render";
    for (const std::string& w : b.flags) s += " " + shellWord(w);
    return s + " --vertex " + shellWord(f.vertex) + " --fragment " + shellWord(f.fragment) +
           " -o scene-" + std::to_string(i + 1) + ".png";
}

int runCheck(const CheckArgs& args) {
    const std::optional<Exercise> exercise = exerciseNamed(args.exercise);
    if (!exercise) throw UsageError("EXERCISE", args.exercise, exerciseRefusalText(args.exercise));
    if (!learnerFilesGiven(args.learner)) {
        throw UsageError("check needs your program: --vertex FILE --fragment FILE");
    }
    if ((*exercise)->traits.setsUniforms() && !args.strengths.empty()) {
        throw UsageError("--strengths", args.strengths,
                         "no constants for the " + args.exercise +
                             " exercise: phonglab sets material and light, and your images "
                             "must be the chapter's at them (leave out --strengths)");
    }
    const std::optional<LearnerConstants> fixed = strengthsOption(args.strengths);
    if (!args.folder.empty()) {
        std::error_code ec;
        if (std::filesystem::exists(args.folder, ec) &&
            !std::filesystem::is_directory(args.folder, ec)) {
            throw UsageError("-o", args.folder, "a folder (made if missing) for the images");
        }
    }
    const std::vector<BatteryScene> battery = exerciseBattery(*exercise);

    HeadlessContext context;
    SceneRenderer renderer;
    const LearnerProgram program = buildLearnerProgram(args.learner, renderer.shaders().es());
    const std::vector<Image> yours = drawBattery(renderer, program, battery);
    CheckReport r = gradeExercise(*exercise, battery, yours, fixed,
                                  {program.vertexText(), program.fragmentText()});
    r.warnings = program.warnings();
    // A failing program's first wrong line, from its values at the pixels
    // (exercise/line_analysis.h).
    std::string lineUnavailable;
    if (!r.passed && r.diagnosis) {
        const LearnerTrace trace =
            LearnerTrace::build(args.learner, program.vertexText(), program.fragmentText());
        const LineAnalysis a =
            analyzeLines(renderer, trace, checkRequest(r, battery, args.learner));
        lineUnavailable = a.unavailable;
        addLineFinding(r, a);
    }

    // What expected.png is drawn at: the constants the program declares (or --strengths), else
    // the exercise's defaults; for the exercises whose uniforms phonglab sets, those uniforms.
    // Not the constants found from the images, which a wrong program throws off (a missing
    // normalize is "diffuse 2.12").
    const ExerciseTraits& traits = (*exercise)->traits;
    std::optional<LearnerConstants> drawnAt;
    std::string expectedAt;
    if (traits.setsUniforms()) {
        expectedAt = "the uniforms as phonglab sets them";
    } else if (fixed) {
        drawnAt = fixed;
        expectedAt = "your --strengths (" + constantsText(*exercise, *fixed) + ")";
    } else if (const auto declared =
                   declaredConstants(traits, program.vertexText(), program.fragmentText())) {
        drawnAt = declared;
        expectedAt =
            "the constants your shader declares (" + constantsText(*exercise, *declared) + ")";
    } else {
        drawnAt = kChapterConstants;
        expectedAt = "the exercise's defaults (" + constantsText(*exercise, kChapterConstants) +
                     "; your shader declares none phonglab reads)";
    }

    // The first failing scene's images, for a person to look at.
    std::vector<std::string> written;
    if (!args.folder.empty() && !r.passed) {
        std::filesystem::create_directories(args.folder);
        for (std::size_t i = 0; i < r.scenes.size(); ++i) {
            if (r.scenes[i].passed) continue;
            const std::filesystem::path dir(args.folder);
            const Image expected =
                drawnAt ? renderReference(expectedScene(*exercise, battery[i], *drawnAt)).color
                        : r.expected[i];
            const std::pair<std::string, Image> files[] = {
                {"yours.png", yours[i]},
                {"expected.png", expected},
                {"difference.png", heatMap(yours[i], expected, 2.0)}};
            for (const auto& [name, img] : files) {
                const std::vector<std::uint8_t> png = encodePng(img);
                writeFileAtomically(dir / name, png);
                written.push_back((dir / name).string());
            }
            break;
        }
    }

    const char* found = r.fixedConstants ? "given" : "found";
    if (args.json) {
        std::vector<std::optional<std::string>> commands;
        for (std::size_t i = 0; i < battery.size(); ++i) {
            commands.push_back(renderCommand(battery[i], args.learner, i));
        }
        nlohmann::ordered_json j = checkReportJson(r, commands);
        j["images"] = written;
        j["expected_at"] =
            written.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(expectedAt);
        std::cout << jsonText(j, 2) << '\n';
    } else {
        std::cout << "phonglab check " << r.exercise->name << ": " << r.exercise->meaning << "\n";
        std::cout << "your constants (" << found << "): " << constantsText(r.exercise, r.found)
                  << "\n";
        for (const SceneVerdict& v : r.scenes) {
            char line[200];
            std::snprintf(line, sizeof line, "  %-4s %-34s max %3d/255  mean %.2f/255",
                          v.passed ? "pass" : "FAIL", v.name.c_str(), v.max, v.mean);
            std::cout << line << (v.missing.empty() ? "" : "  (" + v.missing + " missing)") << "\n";
        }
        std::cout << verdictText(r) << "\n";
        if (r.diagnosis) {
            const Diagnosis& d = *r.diagnosis;
            if (d.line && d.message != lineFindingText(*d.line)) {
                std::cout << "first wrong line: " << lineFindingText(*d.line) << "\n";
            }
            std::cout << "diagnosis: " << d.message << "\n";
            if (d.x >= 0) std::cout << "  " << pixelText(d) << "\n";
        }
        for (const std::string& h : r.hints) std::cout << "hint: " << h << "\n";
        if (!lineUnavailable.empty()) std::cout << "no line named: " << lineUnavailable << "\n";
        for (const std::string& w : written) std::cout << "wrote " << w << "\n";
        if (!written.empty()) std::cout << "expected.png is drawn at " << expectedAt << "\n";
    }
    return r.passed ? 0 : 1;
}
}  // namespace

CommandRunner addCheckCommand(CLI::App& app) {
    auto args = std::make_shared<CheckArgs>();
    CLI::App* cmd = app.add_subcommand(
        "check",
        "Grade your own chapter shaders (--vertex, --fragment) on the exercise's scenes against "
        "the reference; when they fail, name the mistake or the term that is wrong");
    cmd->add_option("EXERCISE", args->exercise, exerciseListText())->required();
    addLearnerOptions(*cmd, args->learner);
    cmd->add_flag("--json", args->json, "print the verdict as one JSON object");
    cmd->add_option("-o,--output", args->folder,
                    "a folder for the first failing scene's images: yours.png, expected.png, "
                    "difference.png")
        ->type_name("FOLDER");
    cmd->add_option("--strengths", args->strengths,
                    "grade with these constants instead of finding them from your images: "
                    "ambient, diffuse, specular strength and shininess")
        ->type_name("A,D,S,N");
    cmd->footer("Exit status: 0 passed, 1 failed, 2 bad usage or a shader that does not compile.");
    return [args] { return runCheck(*args); };
}

}  // namespace phonglab
