// The constants a Basic Lighting program declares in its source (the chapter's
// `float ambientStrength = 0.1;`, `float specularStrength = 0.5;` and pow's exponent): what the
// expected image is drawn at when the check fails, rather than what the images fit.
#pragma once

#include <optional>
#include <string>

#include "exercise/exercise.h"
#include "exercise/learner_constants.h"

namespace phonglab {

// The chapter's own: ambient 0.1, diffuse 1, specular 0.5, shininess 32, no guard.
inline constexpr LearnerConstants kChapterConstants{0.1f, 1.0f, 0.5f, 32.0f, false};

// The constants the program's two sources declare, each as its first literal assignment (the
// diffuse strength is 1: the chapter has none); none when the ambient strength (and, for an
// exercise with a specular term, the specular strength) is not a literal there.
std::optional<LearnerConstants> declaredConstants(const ExerciseTraits& t,
                                                  const std::string& vertex,
                                                  const std::string& fragment);

}  // namespace phonglab
