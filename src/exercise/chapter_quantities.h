// What each variable of the learner's program should be: the chapter's quantities at a pixel
// (FragPos, the normal, L, V, R, H, the dot products, the specular power, the three terms, the
// colour) from the CPU reference, and the known wrong forms of each (negated, unnormalized,
// in model or clip space, through mat3(model), unclamped, ...). One row a form, its math with it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "exercise/battery.h"
#include "exercise/learner_constants.h"
#include "reference/pixel_ledger.h"

namespace phonglab {

// One pixel of one battery scene, with what the reference has there, in world space (the
// chapter's uniforms' space) and the matrices that take it to the others.
struct ProbePoint {
    std::string scene;
    int x = 0, y = 0;
    bool onObject = false;
    glm::mat4 model{1.0f}, view{1.0f}, projection{1.0f};
    glm::vec3 position{0.0f};            // FragPos, world space
    glm::vec3 normalInterpolated{0.0f};  // Normal as the fragment receives it, world space
    glm::vec3 lightPos{0.0f}, viewPos{0.0f}, lightColor{1.0f}, objectColor{1.0f};
    // Which of the scene's lights the light's quantities are of (Multiple lights' helpers each
    // light one): its index in the scene and in the ledger's lights.
    std::size_t light = 0;
    // Multiple lights' sum in main as it grows: the colour is these lights' (a mask of their
    // indices), in whatever order the program adds them; none: all of them.
    std::optional<std::uint32_t> summedLights;
    // A directional light (Light casters): the direction it shines in, world space; the
    // direction to it is -lightDirection at every point, and it has no position.
    bool directional = false;
    glm::vec3 lightDirection{0.0f};
    // A positioned light's constant, linear and quadratic terms (Light casters' point light):
    // (1, 0, 0) is none.
    glm::vec3 attenuationTerms{1.0f, 0.0f, 0.0f};
    // A spot light (Light casters' flashlight): its cone's cosines, and the light's terms as a
    // point light at its place gives them (the terms before the cone's intensity).
    bool spot = false;
    float cosInner = 1.0f, cosOuter = 0.0f;
    // 5.3's flashlight: the ambient neither attenuated nor coned.
    bool ambientUndimmed = false;
    // Multiple lights' flashlight: the ambient attenuated and times the cone's intensity.
    bool ambientConed = false;
    LightLedger unconed;
    float shininess = 32.0f;
    // The reference's ledger of the expected scene (the learner's constants): its terms.
    PixelLedger ledger;
    bool blinn = false;  // the exercise's specular is Blinn's (N.H), not Phong's (R.V)
    // The Materials and Maps exercises: the terms carry the material's colours, not objectColor.
    bool materialColours = false;
    // False where the learner's program draws another point of the surface at the pixel than
    // the reference (gl_Position is wrong): the point is the learner's, the ledger's terms are
    // not known there.
    bool termsKnown = true;
    // The triangle under the pixel (world space) and the pixel's weights of its corners: what a
    // value the vertex stage computes at each corner is at the pixel, interpolated.
    bool hasCorners = false;
    glm::vec3 corners[3] = {}, cornerNormals[3] = {};
    glm::vec3 barycentric{0.0f};
    // A corner's own point (cornerPoint): its terms are computed from these strengths (the
    // Basic Lighting exercises' constants), there being no ledger of a corner.
    bool corner = false;
    float ambientStrength = 0.1f, diffuseStrength = 1.0f, specularStrength = 0.5f;
};

// p's quantities of light `light` of `expected` (the scene p was probed in) in place of light 0's.
ProbePoint forLight(const ProbePoint& p, const Scene& expected, std::size_t light);

// p moved to corner k (0-2) of its triangle (p.hasCorners): what a vertex there computes.
ProbePoint cornerPoint(const ProbePoint& p, int k);

// The point the learner's program draws at p's pixel, from its attributes there (model space).
ProbePoint movedTo(const ProbePoint& p, const glm::vec3& aPos, const glm::vec3* aNormal);

// The probe point at (x, y) of `expected` (the scene as the reference draws it for the exercise:
// expectedScene's, at the learner's constants), named `scene`.
ProbePoint probePoint(const Scene& expected, const std::string& scene, const ExerciseTraits& t,
                      int x, int y);

// How a quantity moves to view space: a point (view * (p, 1)), a direction (mat3(view) * d),
// or not at all (a scalar, a colour).
enum class QuantityForm { Point, Direction, Value };
// A step of an 8-bit texel and a little: GL's filter weights are not the reference's, so a
// map's texel, and a colour made of texels, may be that far off.
inline constexpr float kTexelTolerance = 1.5f / 255.0f;
// How a variable is held to it: equal; equal to it times a constant (a strength of the
// learner's); the row's value (a base) to a constant power (the learner's shininess); a sum of
// the row's three terms (its value: the ambient, diffuse and specular terms one after the
// other, then anything added to every point, as a vec4's w) each times a constant of its own.
enum class QuantityFit { Exact, Scale, Power, Terms };

struct QuantityRow {
    std::string_view key;    // "L", "L-negated"
    std::string_view meant;  // the chapter's quantity it is a form of: its own key when right
    bool right = true;
    QuantityForm form = QuantityForm::Value;
    QuantityFit fit = QuantityFit::Exact;
    // Right: the quantity ("L, the unit vector to the light"); wrong: what it is ("the light
    // direction reversed: FragPos - lightPos").
    std::string_view text;
    std::vector<float> (*value)(const ProbePoint&) = nullptr;
    // Right only in a Blinn exercise (true) or only in a Phong one (false); either when unset.
    int blinnOnly = -1;
    // How near a value must be at least (0: the analysis's): a map's texel, which GL filters
    // with weights of its own, may be a step of 1/255 off the reference's.
    float tolerance = 0.0f;
};

std::span<const QuantityRow> quantityRows();
// A row's words, in the Materials and Lighting maps chapters' terms where phonglab sets the
// uniforms (`light.ambient * material.ambient`, not `ambientStrength * lightColor`).
std::string_view quantityText(const QuantityRow& row, bool materials);
// The same as the exercise has it: the Materials chapters' terms where phonglab sets the
// uniforms, the light's vectors from light.direction for a directional light.
std::string_view quantityText(const QuantityRow& row, const ExerciseTraits& t);
const QuantityRow* quantityRow(std::string_view key);

// The chapter's quantity a variable's name says it is ("lightDir" is L, "norm" N), or empty.
std::string_view quantityNamed(std::string_view variable);

// A row's value at p in world or view space; `perVertex`: computed at the triangle's corners and
// interpolated to the pixel, as the vertex stage's values reach it (empty without corners).
std::vector<float> quantityValue(const QuantityRow& row, const ProbePoint& p, bool viewSpace,
                                 bool perVertex = false);

// A Power row per vertex: each corner's base to the power, interpolated (the power of the
// interpolated base is not it); NaN without corners.
float perVertexPower(const QuantityRow& row, const ProbePoint& p, float exponent);

}  // namespace phonglab
