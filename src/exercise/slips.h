// The slips of the chapters whose uniforms phonglab sets, each as the scene its images are of:
// the Materials chapter's, and the Lighting maps chapter's plumbing (where a learner most often
// trips). An exercise's row names the slips it tries.
#pragma once

#include <span>
#include <string_view>

#include "exercise/verdicts.h"

namespace phonglab {

struct Slip {
    std::string_view name;
    std::string_view meaning;  // what the learner wrote, and what to write
    SceneSlip apply;
};
std::span<const Slip> slips();
const Slip* slipNamed(std::string_view name);  // null: none of that name

}  // namespace phonglab
