// The learner's constants: what the check finds of the strengths and the exponent in the images.
#pragma once

namespace phonglab {

// The strengths, the exponent and whether highlights are kept off faces turned away from the
// light (the guard; the chapter has none). For the exercises whose uniforms phonglab sets, what
// the images have of them: each term's scale (1: material.ambient as set) and the exponent's
// (1: material.shininess as set), which must all be 1.
struct LearnerConstants {
    float ambient = 0.1f;
    float diffuse = 1.0f;
    float specular = 0.5f;
    float shininess = 32.0f;
    bool specularGuard = false;
    friend bool operator==(const LearnerConstants&, const LearnerConstants&) = default;
};
// The exercises whose uniforms phonglab sets (Materials, Lighting maps): each strength as it is
// set, 1 (the colours carry the strengths), the shininess as set, no guard.
inline constexpr LearnerConstants kConstantsAsSet{1.0f, 1.0f, 1.0f, 1.0f, false};

}  // namespace phonglab
