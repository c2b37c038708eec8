// The check's report in words, as the command line prints it and the lab and the page show it.
#pragma once

#include <string>

#include "exercise/grade.h"

namespace phonglab {

// "ambient 0.1, diffuse 1, specular 0.5, shininess 32, no guard" (only the exercise's terms; for
// the exercises whose uniforms phonglab sets, the scales of them).
std::string constantsText(Exercise e, const LearnerConstants& c);
// "passed: 16 of 16 scenes within the thresholds (max 3/255, mean 0.5/255)"
std::string verdictText(const CheckReport& r);
// "at (212, 97) of 'sphere': yours (255, 130, 80), expected ... = (...)": the worst pixel's
// line; empty when the diagnosis has no pixel.
std::string pixelText(const Diagnosis& d);

}  // namespace phonglab
