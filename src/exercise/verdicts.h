// Each learner's image held to the reference's: a verdict a scene, within the GL tests'
// thresholds on the lit object.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "exercise/battery.h"
#include "exercise/learner_constants.h"
#include "image/image.h"
#include "lighting/mistake.h"

namespace phonglab {

struct SceneVerdict {
    std::string name;
    // The scene passes the exercise: within the thresholds (`matched`), and no term the
    // exercise asks for missing from it (`missing` says which, as "the diffuse term").
    bool passed = false;
    bool matched = false;
    std::string missing;
    int max = 0;        // the lit object's largest difference, 1/255 steps
    double mean = 0.0;  // its mean, 1/255 steps per channel
    int worstX = -1, worstY = -1;
};

// A slip of a chapter's shader, as the scene it draws (exercise/slips.h): the reference drawn of
// it tells the learner's images apart.
using SceneSlip = void (*)(Scene&);

// Each image against the reference of its scene at `c` (with `mistake`, and `slip` applied);
// the references' images into `expected` when given. `coarseWeights`: the images are a
// sampler's with coarser filter weights than llvmpipe's (a browser's), so a map's sharp texel
// edges are left out (compareWithReference's).
std::vector<SceneVerdict> verdicts(Exercise e, const std::vector<BatteryScene>& battery,
                                   const std::vector<Image>& yours, const LearnerConstants& c,
                                   Mistake mistake, std::vector<Image>* expected,
                                   SceneSlip slip = nullptr, bool coarseWeights = false);
bool allPass(const std::vector<SceneVerdict>& v);
// The places of the scenes that fail, in the battery's order.
std::vector<std::size_t> failingIndices(const std::vector<SceneVerdict>& v);

// The found constants `c` at which every image is within the thresholds of the reference:
// rounded first, as the found constants are reported (a fit a few thousandths off moves a flat
// face's mean), then as fitted.
std::optional<LearnerConstants> passingAt(Exercise e, const std::vector<BatteryScene>& scenes,
                                          const std::vector<Image>& yours,
                                          const LearnerConstants& c, Mistake mistake);

}  // namespace phonglab
