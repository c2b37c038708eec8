// Term views on the CPU, mirrored name for name by shaders/lighting.glsl.
#include "lighting/term_view.h"

#include <algorithm>

#include <glm/common.hpp>
#include <glm/matrix.hpp>

namespace phonglab {

void addToViewSums(ViewSums& sums, const LightTerms& t, const glm::vec3& lightColor,
                   bool termColours, bool first, const ShadingRules& rules) {
    sums.ambient += t.ambient;
    sums.diffuse += t.diffuse;
    sums.specular += t.specular;
    // With a term of its own colour, the light adds its three terms; else, exactly as the
    // chapter sums them, their factors times the one colour.
    sums.lit += termColours ? t.ambient + t.diffuse + t.specular : lightContribution(t, lightColor);
    if (first) {
        sums.nDotL0 = t.NdotL;
        sums.specBase0 = rules.blinn ? t.NdotH : t.RdotV;
        sums.N = t.N;
    }
}

glm::vec3 clipView(const glm::vec3& lit) {
    const bool clips = lit.x > 1.0f || lit.y > 1.0f || lit.z > 1.0f;
    return clips ? glm::vec3(1.0f, 0.0f, 1.0f) : lit;
}

glm::vec3 litColor(const ViewSums& sums, const Material& m, bool materialTermColours) {
    if (!materialTermColours) return sums.lit * m.color;
    return sums.ambient * m.ambientColor + sums.diffuse * m.diffuseColor +
           sums.specular * m.specularColor + sums.emission;
}

// A term's view multiplies by its own colour, which is the object colour unless the scene gives
// the term one: the same figure either way.
glm::vec3 viewColor(TermView view, const ViewSums& sums, const Material& m,
                    bool materialTermColours, const glm::mat3& normalToWorld) {
    switch (view) {
        case TermView::Lit:
            return litColor(sums, m, materialTermColours);
        case TermView::Ambient:
            return sums.ambient * m.ambientColor;
        case TermView::Diffuse:
            return sums.diffuse * m.diffuseColor;
        case TermView::Specular:
            return sums.specular * m.specularColor;
        case TermView::NDotL:
            return glm::vec3(std::max(sums.nDotL0, 0.0f));
        case TermView::SpecBase:
            return glm::vec3(std::max(sums.specBase0, 0.0f));
        case TermView::Normals:
            return normalToWorld * sums.N * 0.5f + 0.5f;
        case TermView::Clip:
            return clipView(litColor(sums, m, materialTermColours));
        case TermView::Uv:
            return glm::vec3(glm::fract(sums.uv), 0.0f);
        case TermView::DiffuseMap:
            return m.diffuseColor;
        case TermView::SpecularMap:
            return m.specularColor;
        case TermView::Emission:
            return sums.emission;
    }
    return {};
}

}  // namespace phonglab
