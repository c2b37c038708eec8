// The quantities' rows: each right form and each known wrong form of one, with its math, in the
// order they are preferred when a variable's values fit more than one.
#include "exercise/chapter_quantities.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "scene/lighting_frame.h"

namespace phonglab {

namespace {

using Floats = std::vector<float>;

Floats v3(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}
Floats v4(const glm::vec4& v) {
    return {v.x, v.y, v.z, v.w};
}
Floats s1(float v) {
    return {v};
}

glm::vec3 aPos(const ProbePoint& p) {
    return glm::vec3(glm::inverse(p.model) * glm::vec4(p.position, 1.0f));
}
// The normal before any matrix, as the mesh gives it (interpolated): the inverse of the normal
// matrix transpose(inverse(mat3(model))) is transpose(mat3(model)).
glm::vec3 aNormal(const ProbePoint& p) {
    return glm::transpose(glm::mat3(p.model)) * p.normalInterpolated;
}
glm::vec4 clip(const ProbePoint& p) {
    return p.projection * p.view * glm::vec4(p.position, 1.0f);
}
glm::vec3 N(const ProbePoint& p) {
    return glm::normalize(p.normalInterpolated);
}
glm::vec3 Lu(const ProbePoint& p) {
    return p.directional ? -p.lightDirection : p.lightPos - p.position;
}
glm::vec3 L(const ProbePoint& p) {
    return glm::normalize(Lu(p));
}
float lightDistance(const ProbePoint& p) {
    return p.directional ? 0.0f : glm::length(p.lightPos - p.position);
}
// The chapter's 1 / (constant + linear d + quadratic d^2), with d^2 or (a slip) d.
float attenuationAt(const ProbePoint& p, bool squared = true) {
    if (p.directional) return 1.0f;
    const float d = lightDistance(p);
    const glm::vec3& a = p.attenuationTerms;
    return 1.0f / (a.x + a.y * d + a.z * (squared ? d * d : d));
}
// The spot's theta, dot(L, normalize(-light.direction)), and its intensity (clamped or not).
float spotTheta(const ProbePoint& p) {
    return glm::dot(glm::normalize(Lu(p)), glm::normalize(-p.lightDirection));
}
float spotIntensityAt(const ProbePoint& p, bool clamped = true) {
    if (p.cosInner == p.cosOuter) return spotTheta(p) > p.cosInner ? 1.0f : 0.0f;
    const float i = (spotTheta(p) - p.cosOuter) / (p.cosInner - p.cosOuter);
    return clamped ? std::clamp(i, 0.0f, 1.0f) : i;
}
glm::vec3 Vu(const ProbePoint& p) {
    return p.viewPos - p.position;
}
glm::vec3 V(const ProbePoint& p) {
    return glm::normalize(Vu(p));
}
glm::vec3 R(const ProbePoint& p) {
    return glm::reflect(-L(p), N(p));
}
glm::vec3 H(const ProbePoint& p) {
    return glm::normalize(L(p) + V(p));
}
float phongBase(const ProbePoint& p) {
    return std::max(glm::dot(V(p), R(p)), 0.0f);
}
float blinnBase(const ProbePoint& p) {
    return std::max(glm::dot(N(p), H(p)), 0.0f);
}
float specBase(const ProbePoint& p) {
    return p.blinn ? blinnBase(p) : phongBase(p);
}
// The ledger of the light the point's quantities are of.
const LightLedger& lightLedger(const ProbePoint& p) {
    static const LightLedger none;
    return p.light < p.ledger.lights.size() ? p.ledger.lights[p.light] : none;
}
// A map's texel as texture() returns it, where the material has the maps and the ledger is the
// point's.
Floats texel(const ProbePoint& p, glm::vec3 MapTexels::*map) {
    if (!p.ledger.maps || !p.termsKnown) return {};
    const glm::vec3 t = p.ledger.maps->texels.*map;
    return {t.x, t.y, t.z, 1.0f};
}

// The emission map's texel at the point (black without one): what every light's sum adds.
glm::vec3 emissionAt(const ProbePoint& p) {
    return p.ledger.maps ? p.ledger.maps->texels.emission : glm::vec3(0.0f);
}

// A term's value, unknown (no value, so no fit) where the ledger is not the point's.
Floats term(const ProbePoint& p, const glm::vec3& v) {
    return p.termsKnown ? v3(v) : Floats{};
}
float specBase(const ProbePoint& p);
// The three terms with the object's colour: the ledger's, or at a corner the chapter's
// equations at the point's strengths.
struct Terms3 {
    glm::vec3 ambient, diffuse, specular;
};
Terms3 termsAt(const ProbePoint& p) {
    if (!p.corner) return {lightLedger(p).ambient, lightLedger(p).diffuse, lightLedger(p).specular};
    const glm::vec3 lc = p.lightColor * p.objectColor;
    const float diff =
        std::max(glm::dot(glm::normalize(p.normalInterpolated), glm::normalize(Lu(p))), 0.0f);
    return {p.ambientStrength * lc, p.diffuseStrength * diff * lc,
            p.specularStrength * std::pow(specBase(p), p.shininess) * lc};
}
// A term without the object's colour, as the Basic Lighting chapter's variables hold it (the
// Materials chapters' terms carry the material's colours and have no objectColor).
glm::vec3 withoutObject(const ProbePoint& p, const glm::vec3& term) {
    if (p.materialColours) return term;
    glm::vec3 out(0.0f);
    for (int i = 0; i < 3; ++i) {
        out[i] = std::fabs(p.objectColor[i]) > 1e-6f ? term[i] / p.objectColor[i] : 0.0f;
    }
    return out;
}

// The three terms with the object's colour one after the other, then what every point adds
// (vec4's w of 1): the bases a colour at the learner's strengths is a sum of.
Floats terms(const ProbePoint& p, bool withW) {
    if (!p.termsKnown) return {};
    Floats out;
    for (const glm::vec3& t :
         {lightLedger(p).ambient, lightLedger(p).diffuse, lightLedger(p).specular}) {
        for (int c = 0; c < 3; ++c) out.push_back(t[c]);
        if (withW) out.push_back(0.0f);
    }
    // What every point adds: the emission map's texel (black without one).
    const glm::vec3 e = p.ledger.maps ? p.ledger.maps->texels.emission : glm::vec3(0.0f);
    for (int c = 0; c < 3; ++c) out.push_back(e[c]);
    if (withW) out.push_back(1.0f);
    return out;
}

// The colour: the ledger's at the pixel, the terms' sum at a corner.
glm::vec3 colour(const ProbePoint& p) {
    const std::uint32_t all = (1u << p.ledger.lights.size()) - 1u;
    if (!p.corner && p.summedLights && (*p.summedLights & all) != all) {
        glm::vec3 sum(0.0f);
        for (std::size_t j = 0; j < p.ledger.lights.size(); ++j) {
            if ((*p.summedLights >> j & 1u) == 0) continue;
            const LightLedger& l = p.ledger.lights[j];
            sum += l.ambient + l.diffuse + l.specular;
        }
        return sum;
    }
    if (!p.corner) return p.ledger.colorUnclamped;
    const Terms3 t = termsAt(p);
    return t.ambient + t.diffuse + t.specular;
}

using enum QuantityForm;
using enum QuantityFit;

// The rows. Order matters only among forms that fit the same values: earlier is preferred.
const QuantityRow kRows[] =
    {
        // The vertex's attributes at the pixel, and the texture coordinates.
        {"aPos", "aPos", true, Value, Exact, "aPos, the position in model space",
         [](const ProbePoint& p) { return v3(aPos(p)); }},
        {"aNormal", "aNormal", true, Value, Exact, "aNormal, the normal in model space",
         [](const ProbePoint& p) { return v3(aNormal(p)); }},
        {"uv", "uv", true, Value, Exact, "TexCoords, the texture coordinates",
         [](const ProbePoint& p) {
             return p.ledger.maps && p.termsKnown ? Floats{p.ledger.maps->uv.x, p.ledger.maps->uv.y}
                                                  : Floats{};
         }},
        // The maps' texels as texture() gives them (alpha 1: the maps are RGB).
        {"texelDiffuse", "texelDiffuse", true, Value, Exact,
         "the diffuse map's texel: texture(material.diffuse, TexCoords)",
         [](const ProbePoint& p) { return texel(p, &MapTexels::diffuse); }, -1, kTexelTolerance},
        {"texelSpecular", "texelSpecular", true, Value, Exact,
         "the specular map's texel: texture(material.specular, TexCoords)",
         [](const ProbePoint& p) { return texel(p, &MapTexels::specular); }, -1, kTexelTolerance},
        {"texelEmission", "texelEmission", true, Value, Exact,
         "the emission map's texel: texture(material.emission, TexCoords)",
         [](const ProbePoint& p) { return texel(p, &MapTexels::emission); }, -1, kTexelTolerance},
        {"emission", "emission", true, Value, Exact,
         "the emission: texture(material.emission, TexCoords).rgb",
         [](const ProbePoint& p) {
             const Floats t = texel(p, &MapTexels::emission);
             return t.empty() ? t : Floats{t[0], t[1], t[2]};
         },
         -1, kTexelTolerance},
        // Where the fragment is, and its normal.
        {"P", "P", true, Point, Exact, "FragPos, the fragment's position",
         [](const ProbePoint& p) { return v3(p.position); }},
        {"clip", "clip", true, Value, Exact, "gl_Position, the clip-space position",
         [](const ProbePoint& p) { return v4(clip(p)); }},
        {"Ni", "Ni", true, Direction, Exact, "Normal, the normal through the normal matrix",
         [](const ProbePoint& p) { return v3(p.normalInterpolated); }},
        {"N", "N", true, Direction, Exact, "norm, the unit normal: normalize(Normal)",
         [](const ProbePoint& p) { return v3(N(p)); }},
        {"lightPosView", "lightPosView", true, Value, Exact,
         "the light's position in view space: view * vec4(lightPos, 1.0)",
         [](const ProbePoint& p) {
             if (p.directional) return Floats{};
             return v3(glm::vec3(p.view * glm::vec4(p.lightPos, 1.0f)));
         }},
        // The uniforms as a program copies them (a struct's member, a local).
        {"lightPos", "lightPos", true, Point, Exact, "lightPos, the light's position",
         [](const ProbePoint& p) { return p.directional ? Floats{} : v3(p.lightPos); }},
        {"viewPos", "viewPos", true, Point, Exact, "viewPos, the camera's position",
         [](const ProbePoint& p) { return v3(p.viewPos); }},
        {"lightColor", "lightColor", true, Value, Exact, "lightColor, the light's colour",
         [](const ProbePoint& p) { return v3(p.lightColor); }},
        // The vectors of the lighting.
        {"Lu", "Lu", true, Direction, Exact, "lightPos - FragPos, towards the light",
         [](const ProbePoint& p) { return v3(Lu(p)); }},
        {"L", "L", true, Direction, Exact, "L, the unit vector to the light",
         [](const ProbePoint& p) { return v3(L(p)); }},
        {"Vu", "Vu", true, Direction, Exact, "viewPos - FragPos, towards the viewer",
         [](const ProbePoint& p) { return v3(Vu(p)); }},
        {"V", "V", true, Direction, Exact, "V, the unit vector to the viewer",
         [](const ProbePoint& p) { return v3(V(p)); }},
        {"R", "R", true, Direction, Exact, "R, the light reflected: reflect(-lightDir, norm)",
         [](const ProbePoint& p) { return v3(R(p)); }},
        {"H", "H", true, Direction, Exact, "H, the halfway vector: normalize(lightDir + viewDir)",
         [](const ProbePoint& p) { return v3(H(p)); }},
        // The factors.
        {"NdotL", "NdotL", true, Value, Exact, "dot(N, L)",
         [](const ProbePoint& p) { return s1(glm::dot(N(p), L(p))); }},
        {"diff", "diff", true, Value, Exact, "the diffuse factor max(dot(N, L), 0.0)",
         [](const ProbePoint& p) { return s1(std::max(glm::dot(N(p), L(p)), 0.0f)); }},
        {"RdotV", "RdotV", true, Value, Exact, "dot(V, R)",
         [](const ProbePoint& p) { return s1(glm::dot(V(p), R(p))); }},
        {"NdotH", "NdotH", true, Value, Exact, "dot(N, H)",
         [](const ProbePoint& p) { return s1(glm::dot(N(p), H(p))); }},
        {"base", "base", true, Value, Exact, "the specular base max(dot(V, R), 0.0)",
         [](const ProbePoint& p) { return s1(phongBase(p)); }, 0},
        {"baseBlinn", "base", true, Value, Exact, "the specular base max(dot(N, H), 0.0)",
         [](const ProbePoint& p) { return s1(blinnBase(p)); }, 1},
        {"spec", "spec", true, Value, Power,
         "the specular factor pow(max(dot(V, R), 0.0), shininess)",
         [](const ProbePoint& p) { return s1(phongBase(p)); }, 0},
        {"specBlinn", "spec", true, Value, Power,
         "the specular factor pow(max(dot(N, H), 0.0), shininess)",
         [](const ProbePoint& p) { return s1(blinnBase(p)); }, 1},
        // The terms, with and without the object's colour, at the learner's strengths.
        {"ambient", "ambient", true, Value, Scale, "the ambient term: ambientStrength * lightColor",
         [](const ProbePoint& p) { return term(p, withoutObject(p, termsAt(p).ambient)); }},
        {"ambientOc", "ambient", true, Value, Scale, "the ambient term times objectColor",
         [](const ProbePoint& p) { return term(p, termsAt(p).ambient); }},
        {"diffuse", "diffuse", true, Value, Scale, "the diffuse term: diff * lightColor",
         [](const ProbePoint& p) { return term(p, withoutObject(p, termsAt(p).diffuse)); }},
        {"diffuseOc", "diffuse", true, Value, Scale, "the diffuse term times objectColor",
         [](const ProbePoint& p) { return term(p, termsAt(p).diffuse); }},
        {"specular", "specular", true, Value, Scale,
         "the specular term: specularStrength * spec * lightColor",
         [](const ProbePoint& p) { return term(p, withoutObject(p, termsAt(p).specular)); }},
        {"specularOc", "specular", true, Value, Scale, "the specular term times objectColor",
         [](const ProbePoint& p) { return term(p, termsAt(p).specular); }},
        // Light casters' attenuation, and the terms before it (the chapter multiplies each by it
        // last): after the terms, which win a tie where a light has none.
        {"distance", "distance", true, Value, Exact,
         "distance, the light's: length(light.position - FragPos)",
         [](const ProbePoint& p) { return p.directional ? Floats{} : s1(lightDistance(p)); }},
        {"attenuation", "attenuation", true, Value, Exact,
         "the attenuation: 1.0 / (light.constant + light.linear * distance + light.quadratic * "
         "(distance * distance))",
         [](const ProbePoint& p) { return p.directional ? Floats{} : s1(attenuationAt(p)); }},
        {"attenuation-not-squared", "attenuation", false, Value, Exact,
         "the attenuation with the distance not squared: light.quadratic * distance, where "
         "light.quadratic * (distance * distance) is due",
         [](const ProbePoint& p) {
             return p.directional ? Floats{} : s1(attenuationAt(p, false));
         }},
        {"spotDir", "spotDir", true, Direction, Exact,
         "the spot's direction towards the light: normalize(-light.direction)",
         [](const ProbePoint& p) {
             return p.spot ? v3(glm::normalize(-p.lightDirection)) : Floats{};
         }},
        {"spotDir-unnegated", "spotDir", false, Direction, Exact,
         "light.direction as it is: it points from the light; normalize(-light.direction) points "
         "to it, as lightDir does",
         [](const ProbePoint& p) {
             return p.spot ? v3(glm::normalize(p.lightDirection)) : Floats{};
         }},
        {"theta", "theta", true, Value, Exact,
         "theta, the angle's cosine: dot(lightDir, normalize(-light.direction))",
         [](const ProbePoint& p) { return p.spot ? s1(spotTheta(p)) : Floats{}; }},
        {"theta-unnegated", "theta", false, Value, Exact,
         "theta from light.direction as it is: dot(lightDir, normalize(light.direction)); the "
         "spot's direction is from the light, negate it to compare with lightDir",
         [](const ProbePoint& p) { return p.spot ? s1(-spotTheta(p)) : Floats{}; }},
        {"theta-angle", "theta", false, Value, Exact,
         "theta as the angle, acos of the cosine: light.cutOff is the cosine of 12.5 degrees, so "
         "compare the cosine dot(lightDir, normalize(-light.direction)) with it",
         [](const ProbePoint& p) {
             return p.spot ? s1(std::acos(std::clamp(spotTheta(p), -1.0f, 1.0f))) : Floats{};
         }},
        {"epsilon", "epsilon", true, Value, Exact,
         "epsilon, the soft edge's width in cosines: light.cutOff - light.outerCutOff",
         [](const ProbePoint& p) {
             return p.spot && p.cosInner != p.cosOuter ? s1(p.cosInner - p.cosOuter) : Floats{};
         }},
        {"epsilon-swapped", "epsilon", false, Value, Exact,
         "epsilon with the cut-offs swapped, light.outerCutOff - light.cutOff: it is negative, "
         "the intensity 0 inside the cone and growing outside it",
         [](const ProbePoint& p) {
             return p.spot && p.cosInner != p.cosOuter ? s1(p.cosOuter - p.cosInner) : Floats{};
         }},
        {"intensity", "intensity", true, Value, Exact,
         "the cone's intensity: clamp((theta - light.outerCutOff) / epsilon, 0.0, 1.0), epsilon "
         "light.cutOff - light.outerCutOff",
         [](const ProbePoint& p) { return p.spot ? s1(spotIntensityAt(p)) : Floats{}; }},
        {"intensity-unclamped", "intensity", false, Value, Exact,
         "the cone's intensity not clamped: (theta - light.outerCutOff) / epsilon goes below 0 and "
         "above 1; clamp it to [0, 1]",
         [](const ProbePoint& p) { return p.spot ? s1(spotIntensityAt(p, false)) : Floats{}; }},
        // A spot's diffuse and specular terms before its cone and attenuation multiply them.
        {"diffuseRaw", "diffuse", true, Value, Scale,
         "the diffuse term before the cone's intensity and the attenuation",
         [](const ProbePoint& p) {
             if (!p.spot) return Floats{};
             return term(p, withoutObject(p, p.unconed.diffuse / attenuationAt(p)));
         }},
        {"specularRaw", "specular", true, Value, Scale,
         "the specular term before the cone's intensity and the attenuation",
         [](const ProbePoint& p) {
             if (!p.spot) return Floats{};
             return term(p, withoutObject(p, p.unconed.specular / attenuationAt(p)));
         }},
        {"ambientRaw", "ambient", true, Value, Scale,
         "the ambient term before the cone's intensity and the attenuation",
         [](const ProbePoint& p) {
             if (!p.spot || !p.ambientConed) return Floats{};
             return term(p, withoutObject(p, p.unconed.ambient / attenuationAt(p)));
         }},
        {"ambient-not-coned", "ambient", false, Value, Scale,
         "the spot's ambient term attenuated but not times the cone's intensity: Multiple lights "
         "multiplies all three terms by attenuation * intensity",
         [](const ProbePoint& p) {
             if (!p.spot || !p.ambientConed) return Floats{};
             return term(p, withoutObject(p, p.unconed.ambient));
         }},
        {"ambientUnattenuated", "ambient", true, Value, Scale,
         "the ambient term before the attenuation",
         [](const ProbePoint& p) {
             if (p.ambientConed) return Floats{};
             // 5.3's ambient is not attenuated: it is its own before the attenuation.
             const float a = p.ambientUndimmed ? 1.0f : attenuationAt(p);
             return term(p, withoutObject(p, termsAt(p).ambient / a));
         }},
        {"diffuseUnattenuated", "diffuse", true, Value, Scale,
         "the diffuse term before the attenuation",
         [](const ProbePoint& p) {
             return term(p, withoutObject(p, termsAt(p).diffuse / attenuationAt(p)));
         }},
        {"specularUnattenuated", "specular", true, Value, Scale,
         "the specular term before the attenuation",
         [](const ProbePoint& p) {
             return term(p, withoutObject(p, termsAt(p).specular / attenuationAt(p)));
         }},
        {"ambient-attenuated", "ambient", false, Value, Scale,
         "the ambient term attenuated: the chapter's hard-edged flashlight leaves it as it is, the "
         "same inside and outside the cone (else the light looks darker inside than out at a "
         "distance)",
         [](const ProbePoint& p) {
             if (!p.ambientUndimmed || p.directional) return Floats{};
             return term(p, withoutObject(p, termsAt(p).ambient * attenuationAt(p)));
         }},
        {"result-ambient-unattenuated", "result", false, Value, Exact,
         "the colour with the ambient term not attenuated: ambient *= attenuation is missing",
         [](const ProbePoint& p) {
             if (p.ambientUndimmed) return Floats{};
             const Terms3 t = termsAt(p);
             return term(p, t.ambient / attenuationAt(p) + t.diffuse + t.specular + emissionAt(p));
         }},
        {"result", "result", true, Value, Exact,
         "the colour: (ambient + diffuse + specular) * objectColor",
         [](const ProbePoint& p) { return term(p, colour(p)); }},
        {"FragColor", "FragColor", true, Value, Exact, "FragColor = vec4(result, 1.0)",
         [](const ProbePoint& p) {
             return p.termsKnown ? v4(glm::vec4(colour(p), 1.0f)) : Floats{};
         }},
        {"lighting", "lighting", true, Value, Exact,
         "the light's sum ambient + diffuse + specular, before objectColor",
         [](const ProbePoint& p) {
             const Terms3 t = termsAt(p);
             return term(p, withoutObject(p, t.ambient + t.diffuse + t.specular));
         }},
        // The same at strengths of the learner's own (explain's scene has its own).
        {"resultTerms", "result", true, Value, Terms,
         "the colour: (ambient + diffuse + specular) * objectColor",
         [](const ProbePoint& p) { return terms(p, false); }},
        {"FragColorTerms", "FragColor", true, Value, Terms, "FragColor = vec4(result, 1.0)",
         [](const ProbePoint& p) { return terms(p, true); }},
        // Wrong forms. FragPos:
        {"P-model", "P", false, Value, Exact,
         "FragPos in model space: the model matrix is not applied (FragPos = aPos)",
         [](const ProbePoint& p) { return v3(aPos(p)); }},
        {"P-clip", "P", false, Value, Exact,
         "FragPos in clip space (projection * view * model), where the lighting needs world space",
         [](const ProbePoint& p) { return v3(glm::vec3(clip(p))); }},
        {"P-ndc", "P", false, Value, Exact,
         "FragPos in normalized device coordinates (clip space divided by w)",
         [](const ProbePoint& p) {
             const glm::vec4 c = clip(p);
             return v3(glm::vec3(c) / c.w);
         }},
        // The normal:
        {"Ni-model", "Ni", false, Value, Exact,
         "the model-space normal: the normal matrix is not applied (Normal = aNormal)",
         [](const ProbePoint& p) { return v3(aNormal(p)); }},
        {"N-model", "N", false, Value, Exact,
         "the model-space normal, normalized: the normal matrix is not applied",
         [](const ProbePoint& p) { return v3(glm::normalize(aNormal(p))); }},
        {"Ni-mat3", "Ni", false, Value, Exact,
         "the normal through mat3(model), not the normal matrix transpose(inverse(mat3(model))): "
         "tilted where the object is scaled unevenly",
         [](const ProbePoint& p) { return v3(glm::mat3(p.model) * aNormal(p)); }},
        {"N-mat3", "N", false, Value, Exact,
         "the normal through mat3(model), normalized, not through the normal matrix: tilted where "
         "the object is scaled unevenly",
         [](const ProbePoint& p) { return v3(glm::normalize(glm::mat3(p.model) * aNormal(p))); }},
        {"Ni-point", "Ni", false, Value, Exact,
         "the normal as a point (w = 1.0): the model's translation is added to it",
         [](const ProbePoint& p) { return v3(glm::vec3(p.model * glm::vec4(aNormal(p), 1.0f))); }},
        {"N-point", "N", false, Value, Exact,
         "the normal as a point (w = 1.0), normalized: the model's translation is added to it",
         [](const ProbePoint& p) {
             return v3(glm::normalize(glm::vec3(p.model * glm::vec4(aNormal(p), 1.0f))));
         }},
        {"N-unnormalized", "N", false, Direction, Exact,
         "the normal as interpolated, not normalized: normalize(Normal) is missing",
         [](const ProbePoint& p) { return v3(p.normalInterpolated); }},
        // The light and view vectors:
        {"L-negated", "L", false, Direction, Exact,
         "the light direction reversed: normalize(FragPos - lightPos) points from the light",
         [](const ProbePoint& p) { return v3(-L(p)); }},
        {"L-unnormalized", "L", false, Direction, Exact,
         "lightPos - FragPos not normalized: its length is the distance to the light",
         [](const ProbePoint& p) { return v3(Lu(p)); }},
        {"L-negated-unnormalized", "L", false, Direction, Exact,
         "FragPos - lightPos: reversed and not normalized",
         [](const ProbePoint& p) { return v3(-Lu(p)); }},
        {"L-mixed", "L", false, Value, Exact,
         "lightPos in world space less FragPos in view space: the two are in different spaces",
         [](const ProbePoint& p) {
             if (p.directional) return Floats{};
             return v3(
                 glm::normalize(p.lightPos - glm::vec3(p.view * glm::vec4(p.position, 1.0f))));
         }},
        {"V-mixed", "V", false, Value, Exact,
         "viewPos in world space less FragPos in view space: the two are in different spaces",
         [](const ProbePoint& p) {
             return v3(glm::normalize(p.viewPos - glm::vec3(p.view * glm::vec4(p.position, 1.0f))));
         }},
        {"V-negated", "V", false, Direction, Exact,
         "the view direction reversed: normalize(FragPos - viewPos) points from the viewer",
         [](const ProbePoint& p) { return v3(-V(p)); }},
        {"V-unnormalized", "V", false, Direction, Exact,
         "viewPos - FragPos not normalized: its length is the distance to the viewer",
         [](const ProbePoint& p) { return v3(Vu(p)); }},
        {"V-negated-unnormalized", "V", false, Direction, Exact,
         "FragPos - viewPos: reversed and not normalized",
         [](const ProbePoint& p) { return v3(-Vu(p)); }},
        {"R-negated", "R", false, Direction, Exact,
         "reflect(lightDir, norm): reflect() wants the vector from the light, -lightDir",
         [](const ProbePoint& p) { return v3(-R(p)); }},
        {"H-unnormalized", "H", false, Direction, Exact, "lightDir + viewDir not normalized",
         [](const ProbePoint& p) { return v3(L(p) + V(p)); }},
        // The factors:
        {"diff-unclamped", "diff", false, Value, Exact,
         "dot(norm, lightDir) without max(..., 0.0): negative where the face turns from the light",
         [](const ProbePoint& p) { return s1(glm::dot(N(p), L(p))); }},
        {"base-unclamped", "base", false, Value, Exact,
         "dot(viewDir, reflectDir) without max(..., 0.0)",
         [](const ProbePoint& p) { return s1(glm::dot(V(p), R(p))); }},
        {"spec-ndotl", "spec", false, Value, Power,
         "the specular from the diffuse factor max(dot(norm, lightDir), 0.0), not from the view "
         "and "
         "the reflection",
         [](const ProbePoint& p) { return s1(std::max(glm::dot(N(p), L(p)), 0.0f)); }},
        // The terms:
        {"ambient-uncoloured", "ambient", false, Value, Scale,
         "the ambient strength alone: lightColor is not applied",
         [](const ProbePoint&) { return v3(glm::vec3(1.0f)); }},
        {"diffuse-uncoloured", "diffuse", false, Value, Scale,
         "the diffuse factor alone: lightColor is not applied",
         [](const ProbePoint& p) { return v3(glm::vec3(std::max(glm::dot(N(p), L(p)), 0.0f))); }},
        {"result-no-emission", "result", false, Value, Exact,
         "the lit colour without the emission: the emission map's texel is not added",
         [](const ProbePoint& p) {
             const Terms3 t = termsAt(p);
             return term(p, t.ambient + t.diffuse + t.specular);
         }},
        {"result-no-object", "result", false, Value, Exact, "the terms' sum without objectColor",
         [](const ProbePoint& p) { return term(p, withoutObject(p, p.ledger.colorUnclamped)); }},
        {"diffuse-unconed", "diffuse", false, Value, Scale,
         "the diffuse term attenuated but not times the cone's intensity: diffuse *= intensity is "
         "missing",
         [](const ProbePoint& p) {
             if (!p.spot) return Floats{};
             return term(p, withoutObject(p, p.unconed.diffuse));
         }},
        {"specular-unconed", "specular", false, Value, Scale,
         "the specular term attenuated but not times the cone's intensity: specular *= intensity "
         "is missing",
         [](const ProbePoint& p) {
             if (!p.spot) return Floats{};
             return term(p, withoutObject(p, p.unconed.specular));
         }},
        // A term left out of the attenuation or the cone (after the right forms: where the
        // attenuation is 1 or the cone's intensity 1 at every point, they are the same).
        {"result-diffuse-unattenuated", "result", false, Value, Exact,
         "the colour with the diffuse term not attenuated: diffuse *= attenuation is missing",
         [](const ProbePoint& p) {
             if (p.directional || attenuationAt(p) == 1.0f) return Floats{};
             const Terms3 t = termsAt(p);
             return term(p, t.ambient + t.diffuse / attenuationAt(p) + t.specular + emissionAt(p));
         }},
        {"result-specular-unattenuated", "result", false, Value, Exact,
         "the colour with the specular term not attenuated: specular *= attenuation is missing",
         [](const ProbePoint& p) {
             if (p.directional || attenuationAt(p) == 1.0f) return Floats{};
             const Terms3 t = termsAt(p);
             return term(p, t.ambient + t.diffuse + t.specular / attenuationAt(p) + emissionAt(p));
         }},
        {"result-diffuse-unconed", "result", false, Value, Exact,
         "the colour with the diffuse term not times the cone's intensity: diffuse *= intensity "
         "is missing",
         [](const ProbePoint& p) {
             if (!p.spot) return Floats{};
             const Terms3 t = termsAt(p);
             return term(p, t.ambient + p.unconed.diffuse + t.specular + emissionAt(p));
         }},
        {"result-specular-unconed", "result", false, Value, Exact,
         "the colour with the specular term not times the cone's intensity: specular *= "
         "intensity is missing",
         [](const ProbePoint& p) {
             if (!p.spot) return Floats{};
             const Terms3 t = termsAt(p);
             return term(p, t.ambient + t.diffuse + p.unconed.specular + emissionAt(p));
         }},
};

// The names that say which quantity a variable is, lower case without underscores.
struct QuantityNames {
    std::string_view key;
    std::string_view names[12];
};
const QuantityNames kNames[] = {
    {"P",
     {"fragpos", "pos", "position", "worldpos", "fragposition", "p", "worldposition", "vertexpos",
      "fragmentposition"}},
    {"clip", {"glposition", "clippos", "clip"}},
    {"N", {"norm", "n", "normalized", "unitnormal", "nrm", "nnormal", "normaldir"}},
    {"Ni", {"normal", "worldnormal", "interpolatednormal"}},
    {"L",
     {"lightdir", "l", "tolight", "lightdirection", "ldir", "lightvec", "lightvector", "lightdirn",
      "lightray"}},
    {"V",
     {"viewdir", "v", "eye", "toeye", "toview", "viewdirection", "eyedir", "viewvec", "toviewer",
      "vdir", "eyevec", "camdir"}},
    {"R", {"reflectdir", "r", "reflection", "reflected", "reflectdirection", "refl", "reflectvec"}},
    {"H", {"halfwaydir", "h", "halfway", "halfvector", "halfdir", "halfwayvector"}},
    {"diff",
     {"diff", "ndotl", "lambert", "diffusefactor", "diffuseintensity", "df",
      "diffusestrengthfactor"}},
    {"spec",
     {"spec", "specfactor", "shine", "specularfactor", "specintensity", "specularintensity", "sp",
      "specpower"}},
    {"ambient", {"ambient", "amb", "ambientcolor", "ambientlight", "ambientcolour", "ambientterm"}},
    {"diffuse", {"diffuse", "diffusecolor", "diffuselight", "diffusecolour", "diffuseterm"}},
    {"specular", {"specular", "specularcolor", "specularlight", "specularcolour", "specularterm"}},
    {"result",
     {"result", "color", "colour", "lighting", "final", "finalcolor", "res", "total", "finalcolour",
      "lit"}},
    {"FragColor", {"fragcolor", "outcolor", "outcolour", "fragcolour", "fragment"}},
    {"lightPosView", {"lightpos", "lightposition", "viewlightpos", "lightposview"}},
    {"viewPos", {"viewpos", "campos", "camerapos", "eyepos", "viewposition", "cameraposition"}},
    {"lightColor", {"lightcolor", "lightcolour"}},
    {"distance", {"distance", "dist", "d", "lightdistance"}},
    {"attenuation", {"attenuation", "att", "atten", "falloff"}},
    {"theta", {"theta", "costheta", "angle", "cosangle"}},
    {"epsilon", {"epsilon", "eps", "edge", "softness", "width"}},
    {"intensity", {"intensity", "spotintensity", "spot", "cone", "spotfactor"}},
    {"aPos", {"apos"}},
    {"aNormal", {"anormal"}},
    {"uv", {"texcoords", "uv", "texcoord", "tc", "atexcoords", "uvs"}},
    {"lighting",
     {"lightingcolor", "lightingcolour", "vertexcolor", "vertexlight", "gouraud", "lightcolorsum",
      "vertexlighting"}},
};

// The terms as the Materials chapter writes them (the maps' texels in place of the colours).
constexpr std::pair<std::string_view, std::string_view> kMaterialsTexts[] = {
    {"ambient", "the ambient term: light.ambient * material.ambient"},
    {"ambientOc", "the ambient term: light.ambient * material.ambient"},
    {"diffuse", "the diffuse term: light.diffuse * (diff * material.diffuse)"},
    {"diffuseOc", "the diffuse term: light.diffuse * (diff * material.diffuse)"},
    {"specular", "the specular term: light.specular * (spec * material.specular)"},
    {"specularOc", "the specular term: light.specular * (spec * material.specular)"},
    {"result", "the colour: ambient + diffuse + specular"},
    {"resultTerms", "the colour: ambient + diffuse + specular"},
    {"spec", "the specular factor pow(max(dot(V, R), 0.0), material.shininess)"},
    {"specBlinn", "the specular factor pow(max(dot(N, H), 0.0), material.shininess)"},
};

}  // namespace

// A directional light's vectors, from light.direction.
constexpr std::pair<std::string_view, std::string_view> kDirectionalTexts[] = {
    {"Lu", "-light.direction, towards the light"},
    {"L", "L, the unit vector to the light: normalize(-light.direction)"},
    {"L-negated",
     "light.direction not negated: it is the direction the light shines in, from the light; "
     "the direction to it is normalize(-light.direction)"},
    {"L-unnormalized", "-light.direction not normalized"},
    {"L-negated-unnormalized", "light.direction as it is: not negated, not normalized"},
};

std::string_view quantityText(const QuantityRow& row, const ExerciseTraits& t) {
    if (t.light == LightKind::Directional) {
        for (const auto& [key, text] : kDirectionalTexts) {
            if (key == row.key) return text;
        }
    }
    return quantityText(row, t.setsUniforms());
}

std::string_view quantityText(const QuantityRow& row, bool materials) {
    if (materials) {
        for (const auto& [key, text] : kMaterialsTexts) {
            if (key == row.key) return text;
        }
    }
    return row.text;
}

std::span<const QuantityRow> quantityRows() {
    return kRows;
}

const QuantityRow* quantityRow(std::string_view key) {
    for (const QuantityRow& r : kRows) {
        if (r.key == key) return &r;
    }
    return nullptr;
}

std::string_view quantityNamed(std::string_view variable) {
    // The last part of a member or a swizzle's base: "fs_in.FragPos" is FragPos.
    std::string_view base = variable;
    if (const std::size_t dot = base.rfind('.'); dot != std::string_view::npos) {
        const std::string_view after = base.substr(dot + 1);
        const bool swizzle = after.find_first_not_of("xyzwrgba") == std::string_view::npos;
        base = swizzle ? base.substr(0, dot) : after;
        if (swizzle) {
            if (const std::size_t d = base.rfind('.'); d != std::string_view::npos) {
                base = base.substr(d + 1);
            }
        }
    }
    std::string folded;
    for (char c : base) {
        if (c != '_') folded += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    // A renamed local ("lightPos_2") keeps its name's meaning.
    while (!folded.empty() && std::isdigit(static_cast<unsigned char>(folded.back()))) {
        folded.pop_back();
    }
    for (const QuantityNames& q : kNames) {
        for (std::string_view n : q.names) {
            if (!n.empty() && n == folded) return q.key;
        }
    }
    return {};
}

namespace {
// Corner k of p's triangle as a point of its own.
}  // namespace

std::vector<float> quantityValue(const QuantityRow& row, const ProbePoint& p, bool viewSpace,
                                 bool perVertex) {
    std::vector<float> v;
    if (perVertex) {
        if (!p.hasCorners || row.fit == QuantityFit::Terms) return {};
        for (int k = 0; k < 3; ++k) {
            const std::vector<float> c = row.value(cornerPoint(p, k));
            if (c.empty() || (k > 0 && c.size() != v.size())) return {};
            if (k == 0) v.assign(c.size(), 0.0f);
            for (std::size_t i = 0; i < c.size(); ++i) v[i] += p.barycentric[k] * c[i];
        }
    } else {
        v = row.value(p);
    }
    if (!viewSpace || row.form == QuantityForm::Value || v.size() != 3) return v;
    const glm::vec3 x(v[0], v[1], v[2]);
    const glm::vec3 y = row.form == QuantityForm::Point ? glm::vec3(p.view * glm::vec4(x, 1.0f))
                                                        : glm::mat3(p.view) * x;
    return {y.x, y.y, y.z};
}

ProbePoint probePoint(const Scene& expected, const std::string& scene, const ExerciseTraits& t,
                      int x, int y) {
    ProbePoint p;
    p.scene = scene;
    p.x = x;
    p.y = y;
    p.ledger = referenceLedger(expected, x, y);
    p.onObject = p.ledger.hit == SurfaceKind::Object;
    const LightingFrame f = lightingFrame(expected);
    p.view = f.view;
    p.projection = f.projection;
    if (p.onObject && p.ledger.index < f.objects.size()) p.model = f.objects[p.ledger.index].model;
    // The ledger is in the scene's lighting space; the chapter's uniforms are in world space.
    const bool view = f.surfaceSpace == LightingSpace::View;
    const glm::mat4 toWorld = view ? glm::inverse(f.view) : glm::mat4(1.0f);
    p.position = glm::vec3(toWorld * glm::vec4(p.ledger.position, 1.0f));
    p.normalInterpolated = glm::mat3(toWorld) * p.ledger.normalInterpolated;
    p.viewPos = viewerPosition(expected);
    p.objectColor = p.ledger.material.color;
    p.shininess = p.ledger.material.shininess;
    if (p.ledger.triangle) {
        p.hasCorners = true;
        for (int k = 0; k < 3; ++k) {
            p.corners[k] = glm::vec3(toWorld * glm::vec4(p.ledger.triangle->corners[k], 1.0f));
            p.cornerNormals[k] = glm::mat3(toWorld) * p.ledger.triangle->cornerNormals[k];
        }
        p.barycentric = p.ledger.triangle->barycentric;
    }
    p.ambientStrength = p.ledger.material.ambient;
    p.diffuseStrength = p.ledger.material.diffuse;
    p.specularStrength = p.ledger.material.specular;
    p.blinn = t.specularModel == SpecularModel::Blinn;
    p.materialColours = t.setsUniforms();
    return forLight(p, expected, 0);
}

ProbePoint forLight(const ProbePoint& from, const Scene& expected, std::size_t light) {
    ProbePoint p = from;
    const Light& l = expected.lights.at(light);
    p.light = light;
    p.lightPos = effectiveLightPosition(expected, light);
    p.directional = l.kind == LightKind::Directional;
    p.lightDirection = effectiveLightDirection(expected, light);
    p.attenuationTerms = l.attenuation;
    p.ambientUndimmed = l.ambientFalloff == AmbientFalloff::None;
    p.ambientConed = l.ambientFalloff == AmbientFalloff::AttenuatedAndCone;
    p.lightColor = l.color;
    p.spot = false;
    p.unconed = {};
    if (l.kind == LightKind::Spot && p.onObject) {
        p.spot = true;
        p.cosInner = std::cos(glm::radians(l.cutoffDegrees.x));
        p.cosOuter = std::cos(glm::radians(l.cutoffDegrees.y));
        // The terms before the cone: the light as a point light there.
        Scene point = expected;
        point.lights.at(light).kind = LightKind::Point;
        const PixelLedger unconed = referenceLedger(point, p.x, p.y);
        if (light < unconed.lights.size()) p.unconed = unconed.lights[light];
    }
    return p;
}

ProbePoint cornerPoint(const ProbePoint& p, int k) {
    ProbePoint c = p;
    c.corner = true;
    c.hasCorners = false;
    c.position = p.corners[k];
    c.normalInterpolated = p.cornerNormals[k];
    return c;
}

ProbePoint movedTo(const ProbePoint& p, const glm::vec3& aPos, const glm::vec3* aNormal) {
    ProbePoint m = p;
    m.termsKnown = false;
    m.position = glm::vec3(p.model * glm::vec4(aPos, 1.0f));
    if (aNormal != nullptr) {
        m.normalInterpolated = glm::transpose(glm::inverse(glm::mat3(p.model))) * *aNormal;
    }
    return m;
}

float perVertexPower(const QuantityRow& row, const ProbePoint& p, float exponent) {
    if (!p.hasCorners) return std::nanf("");
    float sum = 0.0f;
    for (int k = 0; k < 3; ++k) {
        const std::vector<float> base = row.value(cornerPoint(p, k));
        if (base.size() != 1) return std::nanf("");
        sum += p.barycentric[k] * std::pow(std::max(base[0], 0.0f), exponent);
    }
    return sum;
}

}  // namespace phonglab
