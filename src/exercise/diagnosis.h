// Why a learner's images fail: a classic mistake or a slip that explains every failing scene,
// else each term judged where it is what the pixel shows, and the worst pixel with the
// reference's figures there.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "exercise/constant_fit.h"
#include "exercise/line_finding.h"
#include "exercise/verdicts.h"
#include "image/image.h"
#include "lighting/mistake.h"

namespace phonglab {

enum class TermVerdict { Ok, Wrong };
struct Diagnosis {
    std::optional<Mistake> mistake;  // the named mistake every failing scene matches
    std::string slip;                // or the chapter's slip they match (exercise/slips.h)
    TermVerdict ambient = TermVerdict::Ok, diffuse = TermVerdict::Ok, specular = TermVerdict::Ok;
    std::optional<TermVerdict> emission;  // for an exercise with an emission map
    std::string pixelScene;               // the worst pixel
    int x = -1, y = -1;
    Rgba8 yours, expected;
    std::string ledger;   // the expected pixel's figures, as a line
    std::string message;  // the diagnosis in words
    // The message is the terms' verdicts (no mistake, slip or hint of the catalogue named the
    // failure): the first wrong line says more, and takes its place.
    bool termsMessage = false;
    // The first line of the learner's code whose value is not what it stands for (the line
    // analysis's, exercise/line_analysis.h); none when it names none or did not run.
    std::optional<LineFinding> line;
};

// The battery's scenes that fail, and their images.
struct FailingScenes {
    std::vector<std::size_t> index;
    std::vector<BatteryScene> scenes;
    std::vector<Image> images;
};
FailingScenes failingScenes(const std::vector<SceneVerdict>& v,
                            const std::vector<BatteryScene>& battery,
                            const std::vector<Image>& yours);

// The classic mistakes whose reference every failing image is within the thresholds of, the
// constants found again under each (`fixed`: a teacher's, used as they are); the first one's
// constants. None when no mistake explains them.
struct MistakeMatch {
    std::vector<Mistake> mistakes;
    LearnerConstants constants;  // the first's
};
MistakeMatch matchMistakes(Exercise e, const FailingScenes& failing,
                           const std::optional<LearnerConstants>& fixed);
// "your images match the mistake NAME in n of n failing scenes: meaning; OTHER gives the same
// images (...)"
std::string mistakeMessage(const MistakeMatch& m, std::size_t failing);

// The first of the row's slips whose reference every failing image is within the thresholds
// of: its name and the words; both empty when none.
struct SlipMatch {
    std::string name;
    std::string message;
    LearnerConstants at;  // the constants it matched at
};
// `at`: the constants tried (the Basic Lighting exercises': the found ones, the declared ones);
// none, the uniforms as set.
SlipMatch matchSlips(Exercise e, const FailingScenes& failing, bool coarseWeights,
                     std::span<const LearnerConstants> at = {});

// The terms, each judged where it is what the pixel shows, and the worst pixel, against the
// reference at `at` (`scenes` and `expected`: the verdicts there and the reference's images):
// the message, unless `d` has one already. `samples`: every scene's, sampled here when empty.
void diagnoseTerms(Exercise e, const std::vector<BatteryScene>& battery,
                   const std::vector<Image>& yours, std::vector<SceneSamples>& samples,
                   const std::vector<std::size_t>& failing, const LearnerConstants& at,
                   const std::vector<SceneVerdict>& scenes, const std::vector<Image>& expected,
                   Diagnosis& d);

}  // namespace phonglab
