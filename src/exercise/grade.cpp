// The grading: the verdicts at the found (or given) constants, the terms a passing image must
// still have, the hints, and the diagnosis of a failing one.
#include "exercise/grade.h"

#include <algorithm>

#include "exercise/constant_fit.h"
#include "exercise/declared_constants.h"

namespace phonglab {

namespace {

// The exercises whose uniforms phonglab sets (Materials, Lighting maps): the images are held to
// the reference at the uniforms as set; what the images have of them is found all the same, for
// the diagnosis, and the chapter's slips are tried.
CheckReport gradeSetUniforms(Exercise e, const std::vector<BatteryScene>& battery,
                             const std::vector<Image>& yours, bool coarseWeights) {
    CheckReport report;
    report.exercise = e;
    std::vector<SceneSamples> samples = sample(e, battery, yours, Mistake::None);
    report.found = rounded(e->traits, fitConstants(e->traits, samples));
    report.scenes = verdicts(e, battery, yours, kConstantsAsSet, Mistake::None, &report.expected,
                             nullptr, coarseWeights);
    report.passed = allPass(report.scenes);
    if (report.passed) return report;

    const FailingScenes failing = failingScenes(report.scenes, battery, yours);
    Diagnosis d;
    // A slip of the chapter's: every failing scene within the thresholds of its reference (said
    // first: a reversed light's images fit terms at 0, but they have them).
    const SlipMatch slip = matchSlips(e, failing, coarseWeights);
    d.slip = slip.name;
    d.message = slip.message;
    // A term the images lack, found at 0 (the starter's TODOs).
    constexpr float kPresent = 0.02f;
    std::vector<std::string> missing;
    if (report.found.diffuse < kPresent) missing.push_back("diffuse");
    if (report.found.specular < kPresent) missing.push_back("specular");
    if (!missing.empty() && d.message.empty()) {
        report.missingTerms = missing;
        const bool both = missing.size() == 2;
        d.message = "your images have no " +
                    (both ? std::string("diffuse or specular term") : missing[0] + " term") +
                    " (found at 0 times material." + (both ? "diffuse and .specular" : missing[0]) +
                    "): write " + (both ? "them" : "it") + " where the TODO is";
    }
    diagnoseTerms(e, battery, yours, samples, failing.index, kConstantsAsSet, report.scenes,
                  report.expected, d);
    report.diagnosis = d;
    return report;
}

}  // namespace

CheckReport gradeExercise(Exercise e, const std::vector<BatteryScene>& battery,
                          const std::vector<Image>& yours,
                          const std::optional<LearnerConstants>& fixed, const LearnerSource& source,
                          bool coarseWeights) {
    // Nothing of the learner's to find there but slips: phonglab sets every value.
    if (e->traits.setsUniforms()) return gradeSetUniforms(e, battery, yours, coarseWeights);
    CheckReport report;
    report.exercise = e;
    report.fixedConstants = fixed.has_value();
    // The samples of every scene, traced once: the fit and the terms' diagnosis read them
    // (given constants need them only for a diagnosis).
    std::vector<SceneSamples> samples;
    if (!fixed) samples = sample(e, battery, yours, Mistake::None);
    const LearnerConstants fitted = fixed ? *fixed : fitConstants(e->traits, samples);
    report.found = fitted;
    if (!fixed) {
        // Round numbers when they pass as well: "ambient 0.1", not "0.102" (the fit of 8-bit
        // images is a few thousandths off).
        report.found = rounded(e->traits, fitted);
        report.scenes = verdicts(e, battery, yours, report.found, Mistake::None, &report.expected);
    }
    if (fixed || !allPass(report.scenes)) {
        report.found = fitted;
        report.expected.clear();
        report.scenes = verdicts(e, battery, yours, fitted, Mistake::None, &report.expected);
    }
    report.passed = allPass(report.scenes);
    // A term the exercise asks for must be there: the least squares find a missing one at 0,
    // which then "matches". (Given constants say what is there: the teacher's.)
    constexpr float kPresent = 0.02f;
    if (report.found.diffuse < kPresent) report.missingTerms.push_back("diffuse");
    if (e->traits.specular && report.found.specular < kPresent) {
        report.missingTerms.push_back("specular");
    }
    if (report.passed && !report.missingTerms.empty()) {
        report.passed = false;
        // Each scene matches only without the term: none passes the exercise.
        std::string missing;
        for (const std::string& t : report.missingTerms) {
            missing += (missing.empty() ? "the " : " and ") + t;
        }
        missing += report.missingTerms.size() > 1 ? " terms" : " term";
        for (SceneVerdict& v : report.scenes) {
            v.passed = false;
            v.missing = missing;
        }
        Diagnosis d;
        const bool both = report.missingTerms.size() == 2;
        if (report.found.diffuse < kPresent) d.diffuse = TermVerdict::Wrong;
        if (e->traits.specular && report.found.specular < kPresent) {
            d.specular = TermVerdict::Wrong;
        }
        d.message =
            "your images have no " +
            (both ? std::string("diffuse or specular term") : report.missingTerms[0] + " term") +
            " (found at strength 0; every image matches the reference without " +
            (both ? "them" : "it") + "): write " + (both ? "them" : "it") + " where the TODO is";
        report.diagnosis = d;
        return report;
    }
    if (report.passed) {
        // View space shows in the source as the view matrix on the position or the normal
        // (not gl_Position's projection * view, which every program has).
        bool mentionsView = false;
        for (const char* s : {"view * model", "view*model", "mat3(view", "inverse(view",
                              "view * vec4(lightPos", "view*vec4(lightPos"}) {
            mentionsView = mentionsView || source.vertex.find(s) != std::string::npos;
        }
        if (e->traits.space == LightingSpace::View && !mentionsView) {
            report.hints.push_back(
                "same image, but your vertex shader never multiplies by view: computed in world "
                "space? (the image is the same either way; exercise 3 asks for view space)");
        }
        return report;
    }

    std::vector<std::size_t> failing = failingIndices(report.scenes);
    Diagnosis d;
    // 0. Gouraud given a per-fragment program.
    if (e->traits.evaluate == Evaluate::Vertex) {
        ExerciseTraits perFragment = e->traits;
        perFragment.evaluate = Evaluate::Fragment;
        const std::optional<Exercise> twin = exerciseWith(perFragment);
        if (twin &&
            passingAt(*twin, battery, yours, findConstants(*twin, battery, yours), Mistake::None)) {
            d.message = "your lighting is per fragment: it matches the " + twin->name() +
                        " exercise, not Gouraud (compute the lighting in the vertex shader and "
                        "pass the colour on)";
        }
    }
    // The constants as a mistake or a slip explains the images (a fit without it is thrown
    // off): the verdicts and what the images should be drawn again at them. Given constants
    // stay the teacher's.
    auto regradeAt = [&](const LearnerConstants& c) {
        if (fixed || c == report.found) return;
        report.found = c;
        report.expected.clear();
        report.scenes = verdicts(e, battery, yours, report.found, Mistake::None, &report.expected);
        failing = failingIndices(report.scenes);
        if (failing.empty()) failing.push_back(0);  // cannot be: the mistake or slip differs
    };
    // 1. A named mistake: the failing scenes each within the thresholds of that mistake's
    // reference, its strengths found again under it (the rest as found).
    if (d.message.empty()) {
        const MistakeMatch match =
            matchMistakes(e, failingScenes(report.scenes, battery, yours), fixed);
        if (!match.mistakes.empty()) {
            d.mistake = match.mistakes[0];
            regradeAt(match.constants);
            d.message = mistakeMessage(match, failing.size());
        }
    }
    // 2. A slip of the chapter's (exercise 3's light left in world space), at the constants
    // found or those the program declares (a fit without the slip is thrown off).
    if (d.message.empty() && !e->slips[0].empty()) {
        // The declared ones first: the fit without the slip is thrown off, yet may match too.
        std::vector<LearnerConstants> tried;
        if (const auto declared = declaredConstants(e->traits, source.vertex, source.fragment)) {
            tried.push_back(*declared);
        }
        tried.push_back(kChapterConstants);
        tried.push_back(report.found);
        const SlipMatch slip =
            matchSlips(e, failingScenes(report.scenes, battery, yours), coarseWeights, tried);
        d.slip = slip.name;
        d.message = slip.message;
        if (!slip.name.empty()) regradeAt(slip.at);
    }
    // 3. The terms, each judged where it is what the pixel shows; 4. the worst pixel.
    diagnoseTerms(e, battery, yours, samples, failing, report.found, report.scenes, report.expected,
                  d);
    report.diagnosis = d;
    return report;
}

}  // namespace phonglab
