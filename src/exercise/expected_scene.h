// What an exercise's images should be: a battery scene as the reference draws it for the
// exercise, at the learner's constants (or a mistake's, or a slip's).
#pragma once

#include "exercise/battery.h"
#include "exercise/learner_constants.h"
#include "lighting/mistake.h"

namespace phonglab {

// The scene shaded as the exercise's traits say (per vertex, Blinn, view space), with `mistake`.
Scene shadedFor(const ExerciseTraits& t, Scene s, Mistake mistake);

// The battery scene as the reference draws it for the exercise at those constants: the
// Constants exercises' strengths, the others' scales of the uniforms phonglab sets, and what the
// reference reads in place of a map the exercise changes.
Scene expectedScene(Exercise e, const BatteryScene& b, const LearnerConstants& c,
                    Mistake mistake = Mistake::None);

}  // namespace phonglab
