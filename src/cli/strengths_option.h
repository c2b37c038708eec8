// --strengths A,D,S,N, as `check` and `explain` take it: the Basic Lighting constants a learner's
// program has (a teacher's, or the learner's own), read or refused by name.
#pragma once

#include <optional>
#include <string>

#include "exercise/learner_constants.h"
#include "scene/usage_error.h"
#include "scene/value_parsing.h"

namespace phonglab {

// None for an empty text; else the four values, or a UsageError naming --strengths.
inline std::optional<LearnerConstants> strengthsOption(const std::string& text) {
    if (text.empty()) return std::nullopt;
    const auto v = parseFiniteList(text, 4);
    if (!v || (*v)[0] < 0 || (*v)[1] < 0 || (*v)[2] < 0 || (*v)[3] <= 0 || (*v)[3] > 4096) {
        throw UsageError("--strengths", text,
                         "A,D,S,N: the ambient, diffuse and specular strengths (each >= 0) and "
                         "the shininess (in (0, 4096]), as your shaders have them");
    }
    LearnerConstants c;
    c.ambient = static_cast<float>((*v)[0]);
    c.diffuse = static_cast<float>((*v)[1]);
    c.specular = static_cast<float>((*v)[2]);
    c.shininess = static_cast<float>((*v)[3]);
    return c;
}

}  // namespace phonglab
