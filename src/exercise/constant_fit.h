// The learner's constants found from the images: each sampled pixel's reference terms before
// the strengths, least squares for the strengths at each shininess and guard, the shininess by a
// search, and round numbers when they fit as well.
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "exercise/battery.h"
#include "exercise/learner_constants.h"
#include "image/image.h"
#include "lighting/mistake.h"
#include "reference/reference_renderer.h"
#include "scene/scene.h"

namespace phonglab {

// What the reference gives a pixel, without the strengths: the light's colour times the
// object's (and the attenuation), and each term's factor at unit strength.
struct Basis {
    // Each term's colour: the light's (the term's own, or its one colour) times the material's
    // (the term's own, or the object colour), and the attenuation.
    glm::vec3 ambientTint{0.0f}, diffuseTint{0.0f}, specularTint{0.0f};
    float ambient = 0.0f, diffuse = 0.0f, specular = 0.0f;
    glm::vec3 emission{0.0f};  // the emission map's texel, added whatever the constants
};

// What one light gives a shaded point whatever the constants: the point's weight in the pixel (a
// corner's barycentric under Gouraud, 1 per fragment), the unit diffuse factor, the specular
// base (R.V or N.H), N.L for the guard and the spot factor, and the light's diffuse and specular
// tints there (its term colour times the material's and the attenuation). The fit raises only
// the base to each shininess.
struct ShadedPoint {
    float weight = 0.0f, diffuse = 0.0f, base = 0.0f, NdotL = 0.0f, spot = 1.0f;
    glm::vec3 diffuseTint{0.0f}, specularTint{0.0f};
};
// A pixel's shaded points, each light's: three corners of one light under Gouraud, or one
// fragment of up to kMaxLights lights.
inline constexpr int kMaxShadedPoints = static_cast<int>(kMaxLights);
static_assert(kMaxShadedPoints >= 3, "three corners under Gouraud");

// A sampled pixel of a scene: the learner's colour there, and what the reference's terms are
// there before the strengths.
struct Sample {
    glm::vec3 yours{0.0f};
    glm::vec3 ambientTint{0.0f};  // every light's, its factor in
    glm::vec3 emission{0.0f};
    float materialShininess = 1.0f;  // the exponent the materials exercise's scale multiplies
    float ambient = 0.0f;            // the weights' sum
    std::array<ShadedPoint, kMaxShadedPoints> points{};
    int pointCount = 0;
};

struct SceneSamples {
    std::vector<Sample> samples;
};

// The pixel `hit` of the reference's scene as a sample, with the learner's colour there.
Sample sampleAt(const ExerciseTraits& t, const ReferenceRenderer& r, const ReferenceHit& hit,
                const glm::vec3& yours);
// Every other pixel of each scene both ways, where the reference has the object.
std::vector<SceneSamples> sample(Exercise e, const std::vector<BatteryScene>& battery,
                                 const std::vector<Image>& yours, Mistake mistake);

// The sample's terms at a shininess and guard, as lightTerms computes them.
Basis basisAt(const ExerciseTraits& t, const Sample& s, float shininess, bool guard);
glm::vec3 unclampedColourOf(const Basis& b, const LearnerConstants& c);
glm::vec3 colourOf(const Basis& b, const LearnerConstants& c);

// Whether the samples could pass at `c`: a screen before the whole images are drawn.
bool closeOnSamples(const ExerciseTraits& t, const std::vector<SceneSamples>& scenes,
                    const LearnerConstants& c);

// The constants whose colours fit the samples best, as fitted.
LearnerConstants fitConstants(const ExerciseTraits& t, const std::vector<SceneSamples>& scenes);
// Round numbers, tried before the fitted ones: "0.1", not "0.1003".
LearnerConstants rounded(const ExerciseTraits& t, LearnerConstants c);

// The found constants alone, with `mistake` in the reference.
LearnerConstants findConstants(Exercise e, const std::vector<BatteryScene>& battery,
                               const std::vector<Image>& yours, Mistake mistake = Mistake::None);

}  // namespace phonglab
