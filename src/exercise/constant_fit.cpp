// The constants' fit: samples of the reference's terms, least squares, the shininess's search.
#include "exercise/constant_fit.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>

#include "exercise/expected_scene.h"
#include "exercise/figure_text.h"
#include "lighting/light_terms.h"
#include "lighting/map_texels.h"

namespace phonglab {

Sample sampleAt(const ExerciseTraits& t, const ReferenceRenderer& r, const ReferenceHit& hit,
                const glm::vec3& yours) {
    const LightingFrame& f = r.frame();
    ShadingRules rules = f.rules;
    rules.specularGuard = false;
    Material unit;
    unit.ambient = 1.0f;
    unit.diffuse = 1.0f;
    unit.specular = 1.0f;
    unit.shininess = 1.0f;
    const ObjectFrame& o = f.objects.at(hit.surface.index());
    // With maps, the texels at the pixel in place of the colours (and the emission beside).
    const Material m = withMapTexels(o.material, hit.maps, hit.texels, o.tint);
    Sample s;
    s.yours = yours;
    s.emission = hit.texels.emission * o.tint;
    s.materialShininess = m.shininess;
    auto add = [&](const LightSource& l, const glm::vec3& p, const glm::vec3& n, float w) {
        if (s.pointCount == kMaxShadedPoints) return;
        const LightTerms lt = lightTerms(l, unit, p, n, f.viewPos, rules);
        // A term's tint: its light colour times its material colour (the one light colour and
        // the object colour in the Basic Lighting exercises, whose strengths are what the fit
        // finds; a term's own colour has strength 1).
        s.ambientTint += w * lt.ambientFactor * lt.ambientAttenuation * l.ambient * m.ambientColor;
        s.points[s.pointCount++] = {w,
                                    lt.diffuseFactor,
                                    rules.blinn ? lt.NdotH : lt.RdotV,
                                    lt.NdotL,
                                    lt.spotIntensity,
                                    lt.attenuation * l.diffuse * m.diffuseColor,
                                    lt.attenuation * l.specular * m.specularColor};
    };
    if (t.evaluate == Evaluate::Vertex) {
        // As the chapter's Gouraud shader: each corner lit, the sums interpolated (one light:
        // the Basic Lighting chapter's).
        for (int k = 0; k < 3; ++k) {
            add(f.lights.at(0), hit.corners[k], hit.cornerNormals[k], hit.barycentric[k]);
        }
        s.ambient = 1.0f;
    } else {
        for (const LightSource& l : f.lights) add(l, hit.fragPos, hit.normal, 1.0f);
        s.ambient = 1.0f;
    }
    return s;
}

// The sample's terms at a shininess and guard, as lightTerms computes them.
Basis basisAt(const ExerciseTraits& t, const Sample& s, float shininess, bool guard) {
    Basis b;
    b.ambientTint = s.ambientTint;
    b.ambient = s.ambient;
    b.emission = s.emission;
    // Where phonglab sets the uniforms, the shininess is a scale of the material's exponent.
    if (t.setsUniforms()) shininess *= s.materialShininess;
    // Each term's factor summed over the points and lights, its tint their factor-weighted
    // mean: tint times factor is then each light's sum, as the shader adds them.
    glm::vec3 diffuse{0.0f}, specular{0.0f}, diffuseTints{0.0f}, specularTints{0.0f};
    for (int k = 0; k < s.pointCount; ++k) {
        const ShadedPoint& p = s.points[k];
        const float d = p.weight * p.diffuse;
        b.diffuse += d;
        diffuse += d * p.diffuseTint;
        diffuseTints += p.weight * p.diffuseTint;
        if (t.specular && !(guard && p.NdotL <= 0.0f)) {
            const float sp = p.weight * specularPower(p.base, shininess) * p.spot;
            b.specular += sp;
            specular += sp * p.specularTint;
        }
        specularTints += p.weight * p.specularTint;
    }
    // Where a term is 0 its tint is the points' weighted sum over the lights (the diagnosis
    // weighs a term's size by it).
    b.diffuseTint = b.diffuse > 0.0f ? diffuse / b.diffuse : diffuseTints;
    b.specularTint = b.specular > 0.0f ? specular / b.specular : specularTints;
    return b;
}

glm::vec3 unclampedColourOf(const Basis& b, const LearnerConstants& c) {
    return b.ambientTint * (c.ambient * b.ambient) + b.diffuseTint * (c.diffuse * b.diffuse) +
           b.specularTint * (c.specular * b.specular) + b.emission;
}

glm::vec3 colourOf(const Basis& b, const LearnerConstants& c) {
    return glm::clamp(unclampedColourOf(b, c), 0.0f, 1.0f);
}

std::vector<SceneSamples> sample(Exercise e, const std::vector<BatteryScene>& battery,
                                 const std::vector<Image>& yours, Mistake mistake) {
    std::vector<SceneSamples> out;
    for (std::size_t i = 0; i < battery.size(); ++i) {
        SceneSamples s;
        // The constants do not matter here but for the materials exercise, whose material
        // they scale: there, the uniforms as set.
        const LearnerConstants neutral =
            e->traits.setsUniforms() ? kConstantsAsSet : LearnerConstants{};
        const ReferenceRenderer reference(
            shadedFor(e->traits, expectedScene(e, battery[i], neutral, mistake), mistake));
        const Image& img = yours.at(i);
        // Every other pixel both ways: the fit needs thousands, not all.
        for (int y = 1; y < img.height(); y += 2) {
            for (int x = 1; x < img.width(); x += 2) {
                std::optional<ReferenceHit> hit = reference.trace(x, y);
                if (!hit || hit->surface.kind() != SurfaceKind::Object) continue;
                const Rgba8 p = img.at(x, y);
                s.samples.push_back(
                    sampleAt(e->traits, reference, *hit, glm::vec3(p.r, p.g, p.b) / 255.0f));
            }
        }
        out.push_back(std::move(s));
    }
    return out;
}

namespace {

// The sum of squared differences between the samples and the colours of the constants.
double residual(const ExerciseTraits& t, const std::vector<SceneSamples>& scenes,
                const LearnerConstants& c) {
    double sum = 0.0;
    for (const SceneSamples& s : scenes) {
        for (const Sample& p : s.samples) {
            const glm::vec3 d = colourOf(basisAt(t, p, c.shininess, c.specularGuard), c) - p.yours;
            sum += glm::dot(d, d);
        }
    }
    return sum;
}

}  // namespace

// Whether the samples could pass at `c`: a fifth of them more than 4 steps off cannot (the
// thresholds allow a mean of half a step over the object, and only the edges, a few per cent
// of the samples, differ by more). A screen before the whole images are drawn.
bool closeOnSamples(const ExerciseTraits& t, const std::vector<SceneSamples>& scenes,
                    const LearnerConstants& c) {
    std::size_t off = 0, all = 0;
    for (const SceneSamples& s : scenes) {
        for (const Sample& p : s.samples) {
            const glm::vec3 d =
                glm::abs(colourOf(basisAt(t, p, c.shininess, c.specularGuard), c) - p.yours);
            off += std::max({d.x, d.y, d.z}) > 4.0f / 255.0f ? 1 : 0;
            ++all;
        }
    }
    return off * 5 <= all;
}

namespace {

// Least squares for the strengths at one shininess and guard; returns the residual.
double fitStrengths(const ExerciseTraits& t, const std::vector<SceneSamples>& scenes,
                    LearnerConstants& c) {
    const int n = t.specular ? 3 : 2;
    for (int pass = 0; pass < 2; ++pass) {
        double ata[3][3] = {}, atb[3] = {};
        for (const SceneSamples& s : scenes) {
            for (const Sample& p : s.samples) {
                const Basis b = basisAt(t, p, c.shininess, c.specularGuard);
                // Where the learner's channel clips (at 1, or at 0 below a negative sum), or
                // (second pass) the fit says it would, the colour says nothing linear.
                const glm::vec3 raw = unclampedColourOf(b, c);
                for (int ch = 0; ch < 3; ++ch) {
                    if (p.yours[ch] >= 254.0f / 255.0f || p.yours[ch] <= 0.0f) continue;
                    if (pass == 1 && (raw[ch] > 1.0f || raw[ch] < 0.0f)) continue;
                    const double row[3] = {b.ambientTint[ch] * b.ambient,
                                           b.diffuseTint[ch] * b.diffuse,
                                           b.specularTint[ch] * b.specular};
                    for (int i = 0; i < n; ++i) {
                        for (int j = 0; j < n; ++j) ata[i][j] += row[i] * row[j];
                        atb[i] += row[i] * (p.yours[ch] - b.emission[ch]);
                    }
                }
            }
        }
        // Gaussian elimination with a little ridge, so a term absent everywhere stays 0.
        double m[3][4] = {};
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < n; ++j) m[i][j] = ata[i][j] + (i == j ? 1e-9 : 0.0);
            m[i][3] = atb[i];
        }
        for (int col = 0; col < n; ++col) {
            int pivot = col;
            for (int r = col + 1; r < n; ++r)
                if (std::abs(m[r][col]) > std::abs(m[pivot][col])) pivot = r;
            std::swap(m[col], m[pivot]);
            if (std::abs(m[col][col]) < 1e-12) continue;
            for (int r = 0; r < n; ++r) {
                if (r == col) continue;
                const double k = m[r][col] / m[col][col];
                for (int j = col; j < 4; ++j) m[r][j] -= k * m[col][j];
            }
        }
        double x[3] = {0, 0, 0};
        for (int i = 0; i < n; ++i) x[i] = std::abs(m[i][i]) < 1e-12 ? 0.0 : m[i][3] / m[i][i];
        c.ambient = static_cast<float>(std::max(0.0, x[0]));
        c.diffuse = static_cast<float>(std::max(0.0, x[1]));
        c.specular = n == 3 ? static_cast<float>(std::max(0.0, x[2])) : 0.0f;
    }
    return residual(t, scenes, c);
}

}  // namespace

// The constants whose colours fit the samples best, as fitted (gradeExercise tries them
// rounded first).
LearnerConstants fitConstants(const ExerciseTraits& t, const std::vector<SceneSamples>& scenes) {
    LearnerConstants best;
    double bestResidual = std::numeric_limits<double>::infinity();
    auto tryOne = [&](float shininess, bool guard) {
        LearnerConstants c;
        c.shininess = shininess;
        c.specularGuard = guard;
        const double r = fitStrengths(t, scenes, c);
        if (r < bestResidual) {
            bestResidual = r;
            best = c;
        }
        return r;
    };
    if (!t.specular) {
        tryOne(32.0f, false);
        return best;
    }
    // The exponent itself, or for the materials exercise its scale of material.shininess
    // (1/128: the table's shininess used without the chapter's factor).
    const bool scale = t.setsUniforms();
    for (const bool guard : {false, true}) {
        for (float n = scale ? 1.0f / 512.0f : 1.0f; n <= (scale ? 8.0f : 1024.0f); n *= 2.0f) {
            tryOne(n, guard);
        }
    }
    // The shininess refined between the powers of two around the best (golden section in log2).
    const bool guard = best.specularGuard;
    double lo = std::log2(best.shininess) - 1.0, hi = std::log2(best.shininess) + 1.0;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int i = 0; i < 14; ++i) {
        const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
        const double ra = tryOne(static_cast<float>(std::exp2(a)), guard);
        const double rb = tryOne(static_cast<float>(std::exp2(b)), guard);
        if (ra < rb)
            hi = b;
        else
            lo = a;
    }
    return best;
}

namespace {

// Round numbers, tried before the fitted ones: "0.1", not "0.1003".
float snapped(float v, float step) {
    return std::round(v / step) * step;
}

}  // namespace

LearnerConstants rounded(const ExerciseTraits& t, LearnerConstants c) {
    c.ambient = snapped(c.ambient, 0.01f);
    c.diffuse = snapped(c.diffuse, 0.01f);
    c.specular = snapped(c.specular, 0.01f);
    if (!t.setsUniforms()) {
        c.shininess = std::max(1.0f, std::round(c.shininess));
    } else {
        // A scale of material.shininess: 1 as set, 1/128 without the chapter's factor, else
        // three figures.
        const float ratios[] = {1.0f, 1.0f / 128.0f};
        const auto near = std::find_if(std::begin(ratios), std::end(ratios), [&](float r) {
            return std::abs(std::log2(c.shininess / r)) < 0.05f;
        });
        c.shininess = near != std::end(ratios) ? *near : std::stof(figureText(c.shininess));
    }
    return c;
}

LearnerConstants findConstants(Exercise e, const std::vector<BatteryScene>& battery,
                               const std::vector<Image>& yours, Mistake mistake) {
    return fitConstants(e->traits, sample(e, battery, yours, mistake));
}

}  // namespace phonglab
