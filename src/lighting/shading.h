// The shading axes: where the equations are evaluated, which specular term, which normal, which
// space. `--shading` names are shorthands for combinations of them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "lighting/gamma.h"
#include "lighting/mistake.h"
#include "lighting/term_view.h"

namespace phonglab {

enum class Evaluate { Fragment = 0, Vertex = 1 };  // vertex: Gouraud (exercise 4)
enum class SpecularModel { Phong = 0, Blinn = 1 };
// interpolated: the vertex normals; face: one normal per triangle from its edges (flat shading).
enum class NormalSource { Interpolated = 0, Face = 1 };
enum class LightingSpace { World = 0, View = 1 };  // exercise 3
// chapter: the terms of lighting.glsl; custom: the customLight function of custom_light.glsl
// (yours with --custom FILE.glsl, docs/CUSTOM_LIGHTING.md; the built-in one is the chapter's).
enum class LightingModel { Chapter = 0, Custom = 1 };

inline constexpr std::array<std::string_view, 2> kEvaluateNames = {"fragment", "vertex"};
inline constexpr std::array<std::string_view, 2> kSpecularModelNames = {"phong", "blinn"};
inline constexpr std::array<std::string_view, 2> kNormalSourceNames = {"interpolated", "face"};
inline constexpr std::array<std::string_view, 2> kLightingSpaceNames = {"world", "view"};
inline constexpr std::array<std::string_view, 2> kLightingModelNames = {"chapter", "custom"};

struct Shading {
    Evaluate evaluate = Evaluate::Fragment;
    SpecularModel specular = SpecularModel::Phong;
    NormalSource normals = NormalSource::Interpolated;
    LightingSpace space = LightingSpace::World;
    LightingModel model = LightingModel::Chapter;
    bool specularGuard = true;
    // Off transforms normals by mat3(model), the mistake the chapter warns about.
    bool normalMatrix = true;
    TermView view = TermView::Lit;    // what the image shows
    Mistake mistake = Mistake::None;  // one of the chapter's classic mistakes, made on purpose
    Gamma gamma = Gamma::Linear;      // the final colour written as it is, or sRGB-encoded
    friend bool operator==(const Shading&, const Shading&) = default;
};

// The shorthands `--shading` accepts; each sets evaluate, specular, normals and the model.
struct ShadingShorthand {
    std::string_view name;
    Evaluate evaluate;
    SpecularModel specular;
    NormalSource normals;
    LightingModel model;
    std::string_view meaning;
};
inline constexpr std::array<ShadingShorthand, 5> kShadingShorthands = {{
    {"phong", Evaluate::Fragment, SpecularModel::Phong, NormalSource::Interpolated,
     LightingModel::Chapter, "per fragment, reflection vector (the chapter's fragment shader)"},
    {"gouraud", Evaluate::Vertex, SpecularModel::Phong, NormalSource::Interpolated,
     LightingModel::Chapter, "per vertex, colour interpolated (exercise 4)"},
    {"blinn", Evaluate::Fragment, SpecularModel::Blinn, NormalSource::Interpolated,
     LightingModel::Chapter, "per fragment, half vector instead of the reflection vector"},
    {"flat", Evaluate::Fragment, SpecularModel::Phong, NormalSource::Face, LightingModel::Chapter,
     "per fragment, one normal per triangle from its edges"},
    {"custom", Evaluate::Fragment, SpecularModel::Phong, NormalSource::Interpolated,
     LightingModel::Custom,
     "per fragment, your own lighting function (--custom FILE.glsl; docs/CUSTOM_LIGHTING.md)"},
}};

// Applies a shorthand's four axes; the others are kept.
void applyShorthand(Shading& s, const ShadingShorthand& shorthand);
// The shorthand whose axes the shading has, if any.
std::optional<std::string_view> shorthandOf(const Shading& s);

// The shorthand's name, or "vertex+blinn+face" style for a combination without one; and the space.
std::string describe(const Shading& s);

}  // namespace phonglab
