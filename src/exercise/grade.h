// Grading the learner's own chapter code: the images of the exercise's battery held to the CPU
// reference, the learner's constants found from them, and when one fails the classic mistake,
// the slip or the term that is wrong named. No GL here: the caller draws the images
// (exercise/check_program.h) and this holds them to the reference.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "exercise/battery.h"
#include "exercise/diagnosis.h"
#include "exercise/learner_constants.h"
#include "exercise/verdicts.h"
#include "image/image.h"

namespace phonglab {

struct CheckReport {
    Exercise exercise;
    bool passed = false;
    LearnerConstants found;
    bool fixedConstants = false;  // given with --strengths, not found
    std::vector<SceneVerdict> scenes;
    std::optional<Diagnosis> diagnosis;
    std::vector<std::string> hints;  // said as hints, not verdicts
    // Terms the exercise asks for that the images do not have (found at strength 0): an image
    // of the ambient term alone matches the reference at "diffuse 0", yet the exercise is the
    // diffuse term.
    std::vector<std::string> missingTerms;
    std::vector<Image> expected;  // each scene's reference image at the found constants
    // The program's warnings as it was built (an unset or misspelled uniform), the caller's.
    std::vector<std::string> warnings;
};

// What the learner's program source says, for the hints.
struct LearnerSource {
    std::string vertex;
    std::string fragment;
};

// Holds the learner's images (one per battery scene, in its order) to the reference. `fixed`:
// the constants a teacher grades with (--strengths); otherwise they are found from the images.
// `coarseWeights`: the images are a sampler's with coarser filter weights than llvmpipe's (a
// browser's SwiftShader), so a map's sharp texel edges are left out (compareWithReference's);
// only the maps exercises have them, and those are graded at the uniforms phonglab sets.
CheckReport gradeExercise(Exercise e, const std::vector<BatteryScene>& battery,
                          const std::vector<Image>& yours,
                          const std::optional<LearnerConstants>& fixed, const LearnerSource& source,
                          bool coarseWeights = false);

}  // namespace phonglab
