// PipelineKey: what one object program assumes of a frame, baked in when it is compiled.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "lighting/light_terms.h"
#include "lighting/shading.h"
#include "scene/lighting_frame.h"
#include "util/field_count.h"

namespace phonglab {

// One term of one light written instead of the colour (for float targets): see Term.
struct TermOutput {
    Term term = Term::Contribution;
    int light = 0;
    friend auto operator<=>(const TermOutput&, const TermOutput&) = default;
};

// What a program assumes of one light: its kind, and whether it is attenuated at all.
struct LightShape {
    LightKind kind = LightKind::Point;
    bool attenuated = false;   // attenuation other than (1, 0, 0)
    bool termColours = false;  // a term with a colour of its own (LightSource::termColours)
    friend auto operator<=>(const LightShape&, const LightShape&) = default;
};

// The variant axes of an object program (sokol's pipeline: render state keyed by variant). The
// rules and the lights' shapes are here, not in a uniform, because llvmpipe runs both sides of a
// branch on a uniform and every trip of a loop with a uniform bound: as constants, the loop over
// the lights unrolls and each light keeps only its own kind's math (measured in
// docs/PERFORMANCE.md). Each key is compiled once, on first use.
struct PipelineKey {
    Evaluate evaluate = Evaluate::Fragment;
    NormalSource normals = NormalSource::Interpolated;
    LightingSpace space = LightingSpace::World;
    LightingModel model = LightingModel::Chapter;
    ShadingRules rules;  // with the mistake, if any
    TermView view = TermView::Lit;
    std::uint8_t lightCount = 1;
    std::array<LightShape, kMaxLights> lights{};  // the first lightCount are used
    std::optional<TermOutput> term;
    bool ledger = false;  // the pixel ledger's figures instead of the colour
    bool naive = false;   // the naive render path's vertex stage (src/render/render_path.h)
    // Only the triangles' edges, from barycentric coordinates: a wireframe where the context has
    // no glPolygonMode (OpenGL ES, WebGL2).
    bool wireframe = false;
    Gamma gamma = Gamma::Linear;  // the final colour sRGB-encoded (ENCODE_SRGB)
    // Each term times the material's colour for it (LightingFrame::materialTermColours).
    bool materialTermColours = false;
    // The lighting maps the draw samples (mapBit()s of MapSlot): MAPS in maps.glsl. Per run, as
    // objects of one frame may have different maps.
    std::uint8_t maps = 0;

    // Every field, in their order: equality and order are both derived from it, so that no
    // field can be left out of one of them (two variants would then share one program), and a
    // field added without being listed here fails to compile (the static_assert below). Not a
    // defaulted <=>: the web build's libc++ has none for std::array and std::optional.
    auto fields() const {
        return std::tie(evaluate, normals, space, model, rules, view, lightCount, lights, term,
                        ledger, naive, wireframe, gamma, materialTermColours, maps);
    }
    friend bool operator==(const PipelineKey& a, const PipelineKey& b) {
        return a.fields() == b.fields();
    }
    friend bool operator<(const PipelineKey& a, const PipelineKey& b) {
        return a.fields() < b.fields();
    }
};
static_assert(fieldCount<PipelineKey>() ==
                  std::tuple_size_v<decltype(std::declval<PipelineKey>().fields())>,
              "PipelineKey::fields() must list every field");

// The key that draws frame `f` of a scene with `shading` (its lights: at most kMaxLights).
PipelineKey pipelineKey(const Shading& shading, const LightingFrame& f,
                        std::optional<TermOutput> term);

// The #defines shaders/object.* read for this key.
std::vector<std::string> shaderDefines(const PipelineKey& key);

}  // namespace phonglab
