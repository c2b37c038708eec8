// The exercises' batteries, the constants' fit, the verdicts and the diagnosis.
#include "reference/exercise_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "lighting/light_terms.h"
#include "reference/reference_check.h"
#include "reference/reference_renderer.h"
#include "scene/material_table.h"
#include "scene/scene_flags.h"
#include "util/float_text.h"
#include "util/suggest.h"

namespace phonglab {

namespace {

// The battery, by flags: geometry, cameras and lights; the exercise's shading is the
// reference's (expectedScene), since the learner's program is its own shading.
struct BatteryRow {
    const char* name;
    std::vector<std::string> flags;
};
const std::vector<BatteryRow>& batteryRows() {
    static const std::vector<BatteryRow> rows = {
        {"cube, the chapter's view", {}},
        {"cube turned", {"--rotate", "35,1,1,0"}},
        {"cube stretched and turned", {"--scale", "2,0.5,1", "--rotate", "30,0,1,1"}},
        {"cube moved", {"--translate", "0.6,-0.3,-0.5"}},
        {"cube from above", {"--camera", "1.5,2.5,2.5"}},
        {"cube, light beside", {"--light-pos", "3,0.2,0"}},
        {"cube, light behind", {"--light-pos", "-1,0.5,-2.5", "--camera", "-1.6,1.2,2.6"}},
        {"cube, light grazing the top", {"--light-pos", "0.3,2.5,0.1", "--camera", "1,2,3"}},
        {"cube tall, seen from the side",
         {"--scale", "0.6,1.8,1", "--rotate", "60,1,0,0", "--camera", "-2,1,2.5"}},
        {"sphere", {"--mesh", "sphere"}},
        {"sphere squashed and turned",
         {"--mesh", "sphere", "--scale", "1.6,0.6,1", "--rotate", "40,0,0,1"}},
        {"sphere stretched, light left",
         {"--mesh", "sphere", "--scale", "0.7,1.5,0.8", "--rotate", "25,1,0,0", "--light-pos",
          "-1.8,0.8,1.6"}},
        {"sphere flattened, from above",
         {"--mesh", "sphere", "--scale", "1.3,0.5,1.3", "--camera", "0.8,2.4,2.4"}},
        {"sphere, light left",
         {"--mesh", "sphere", "--light-pos", "-2,0.5,1.5", "--camera", "0.5,0.3,3"}},
        // Convex shapes only: where a surface hides part of itself (a torus), the line between
        // the two falls on either pixel by a driver's depth precision, a difference no learner
        // could help.
        {"sphere stretched, light close",
         {"--mesh", "sphere", "--scale", "1.4,0.8,1", "--light-pos", "0.5,0.5,0.9"}},
        {"sphere, coloured light and object",
         {"--mesh", "sphere", "--camera", "2,1,4", "--light-color", "1,0.8,0.6", "--object-color",
          "0.3,0.6,1"}},
    };
    return rows;
}

// What the reference gives a pixel, without the strengths: the light's colour times the
// object's (and the attenuation), and each term's factor at unit strength.
struct Basis {
    // Each term's colour: the light's (the term's own, or its one colour) times the material's
    // (the term's own, or the object colour), and the attenuation.
    glm::vec3 ambientTint{0.0f}, diffuseTint{0.0f}, specularTint{0.0f};
    float ambient = 0.0f, diffuse = 0.0f, specular = 0.0f;
    glm::vec3 emission{0.0f};  // the emission map's texel, added whatever the constants
};

// What a shaded point gives whatever the constants: its weight in the pixel (a corner's
// barycentric under Gouraud, 1 per fragment), the unit diffuse factor, the specular base (R.V or
// N.H), N.L for the guard and the spot factor. The fit raises only the base to each shininess.
struct ShadedPoint {
    float weight = 0.0f, diffuse = 0.0f, base = 0.0f, NdotL = 0.0f, spot = 1.0f;
};

// A sampled pixel of a scene: the learner's colour there, and what the reference's terms are
// there before the strengths.
struct Sample {
    glm::vec3 yours{0.0f};
    glm::vec3 ambientTint{0.0f}, diffuseTint{0.0f}, specularTint{0.0f};
    glm::vec3 emission{0.0f};
    float materialShininess = 1.0f;  // the exponent the materials exercise's scale multiplies
    float ambient = 0.0f;            // the weights' sum
    std::array<ShadedPoint, 3> points{};
    int pointCount = 0;
};

struct SceneSamples {
    std::vector<Sample> samples;
};

bool perVertex(Exercise e) {
    return e == Exercise::Gouraud;
}

Sample sampleAt(Exercise e, const ReferenceRenderer& r, const ReferenceHit& hit,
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
    const LightSource& l = f.lights.at(0);
    Sample s;
    s.yours = yours;
    s.emission = hit.texels.emission * o.tint;
    s.materialShininess = m.shininess;
    auto add = [&](const glm::vec3& p, const glm::vec3& n, float w) {
        const LightTerms t = lightTerms(l, unit, p, n, f.viewPos, rules);
        // A term's tint: its light colour times its material colour (the one light colour and
        // the object colour in the Basic Lighting exercises, whose strengths are what the fit
        // finds; a term's own colour has strength 1).
        s.ambientTint += w * t.attenuation * l.ambient * m.ambientColor;
        s.diffuseTint += w * t.attenuation * l.diffuse * m.diffuseColor;
        s.specularTint += w * t.attenuation * l.specular * m.specularColor;
        s.ambient += w * t.ambientFactor;
        s.points[s.pointCount++] = {w, t.diffuseFactor, rules.blinn ? t.NdotH : t.RdotV, t.NdotL,
                                    t.spotIntensity};
    };
    if (perVertex(e)) {
        // As the chapter's Gouraud shader: each corner lit, the sums interpolated. The tints are
        // the same at every corner (one light, no attenuation in the battery).
        for (int k = 0; k < 3; ++k) add(hit.corners[k], hit.cornerNormals[k], hit.barycentric[k]);
    } else {
        add(hit.fragPos, hit.normal, 1.0f);
    }
    return s;
}

// The sample's terms at a shininess and guard, as lightTerms computes them.
Basis basisAt(Exercise e, const Sample& s, float shininess, bool guard) {
    Basis b;
    b.ambientTint = s.ambientTint;
    b.diffuseTint = s.diffuseTint;
    b.specularTint = s.specularTint;
    b.ambient = s.ambient;
    b.emission = s.emission;
    // Where phonglab sets the uniforms, the shininess is a scale of the material's exponent.
    if (phonglabSetsUniforms(e)) shininess *= s.materialShininess;
    for (int k = 0; k < s.pointCount; ++k) {
        const ShadedPoint& p = s.points[k];
        b.diffuse += p.weight * p.diffuse;
        if (e != Exercise::Diffuse && !(guard && p.NdotL <= 0.0f)) {
            b.specular += p.weight * specularPower(p.base, shininess) * p.spot;
        }
    }
    return b;
}

glm::vec3 unclampedColourOf(const Basis& b, const LearnerConstants& c) {
    return b.ambientTint * (c.ambient * b.ambient) + b.diffuseTint * (c.diffuse * b.diffuse) +
           b.specularTint * (c.specular * b.specular) + b.emission;
}

glm::vec3 colourOf(const Basis& b, const LearnerConstants& c) {
    return glm::clamp(unclampedColourOf(b, c), 0.0f, 1.0f);
}

float largest(const glm::vec3& v) {
    return std::max({v.x, v.y, v.z});
}

Scene shadedFor(Exercise e, Scene s, Mistake mistake) {
    s.shading.evaluate = e == Exercise::Gouraud ? Evaluate::Vertex : Evaluate::Fragment;
    s.shading.specular = e == Exercise::Blinn ? SpecularModel::Blinn : SpecularModel::Phong;
    s.shading.space = e == Exercise::ViewSpace ? LightingSpace::View : LightingSpace::World;
    s.shading.normals = NormalSource::Interpolated;
    s.shading.model = LightingModel::Chapter;
    s.shading.mistake = mistake;
    return s;
}

std::vector<SceneSamples> sample(Exercise e, const std::vector<BatteryScene>& battery,
                                 const std::vector<Image>& yours, Mistake mistake) {
    std::vector<SceneSamples> out;
    for (std::size_t i = 0; i < battery.size(); ++i) {
        SceneSamples s;
        // The constants do not matter here but for the materials exercise, whose material
        // they scale: there, the uniforms as set.
        const LearnerConstants neutral =
            phonglabSetsUniforms(e) ? kConstantsAsSet : LearnerConstants{};
        const ReferenceRenderer reference(
            shadedFor(e, expectedScene(e, battery[i], neutral, mistake), mistake));
        const Image& img = yours.at(i);
        // Every other pixel both ways: the fit needs thousands, not all.
        for (int y = 1; y < img.height(); y += 2) {
            for (int x = 1; x < img.width(); x += 2) {
                std::optional<ReferenceHit> hit = reference.trace(x, y);
                if (!hit || hit->surface.kind() != SurfaceKind::Object) continue;
                const Rgba8 p = img.at(x, y);
                s.samples.push_back(
                    sampleAt(e, reference, *hit, glm::vec3(p.r, p.g, p.b) / 255.0f));
            }
        }
        out.push_back(std::move(s));
    }
    return out;
}

// The sum of squared differences between the samples and the colours of the constants.
double residual(Exercise e, const std::vector<SceneSamples>& scenes, const LearnerConstants& c) {
    double sum = 0.0;
    for (const SceneSamples& s : scenes) {
        for (const Sample& p : s.samples) {
            const glm::vec3 d = colourOf(basisAt(e, p, c.shininess, c.specularGuard), c) - p.yours;
            sum += glm::dot(d, d);
        }
    }
    return sum;
}

// Whether the samples could pass at `c`: a fifth of them more than 4 steps off cannot (the
// thresholds allow a mean of half a step over the object, and only the edges, a few per cent
// of the samples, differ by more). A screen before the whole images are drawn.
bool closeOnSamples(Exercise e, const std::vector<SceneSamples>& scenes,
                    const LearnerConstants& c) {
    std::size_t off = 0, all = 0;
    for (const SceneSamples& s : scenes) {
        for (const Sample& p : s.samples) {
            const glm::vec3 d =
                glm::abs(colourOf(basisAt(e, p, c.shininess, c.specularGuard), c) - p.yours);
            off += std::max({d.x, d.y, d.z}) > 4.0f / 255.0f ? 1 : 0;
            ++all;
        }
    }
    return off * 5 <= all;
}

// Least squares for the strengths at one shininess and guard; returns the residual.
double fitStrengths(Exercise e, const std::vector<SceneSamples>& scenes, LearnerConstants& c) {
    const int n = e == Exercise::Diffuse ? 2 : 3;
    for (int pass = 0; pass < 2; ++pass) {
        double ata[3][3] = {}, atb[3] = {};
        for (const SceneSamples& s : scenes) {
            for (const Sample& p : s.samples) {
                const Basis b = basisAt(e, p, c.shininess, c.specularGuard);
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
    return residual(e, scenes, c);
}

// The constants whose colours fit the samples best, as fitted (gradeExercise tries them
// rounded first).
LearnerConstants fitConstants(Exercise e, const std::vector<SceneSamples>& scenes) {
    LearnerConstants best;
    double bestResidual = std::numeric_limits<double>::infinity();
    auto tryOne = [&](float shininess, bool guard) {
        LearnerConstants c;
        c.shininess = shininess;
        c.specularGuard = guard;
        const double r = fitStrengths(e, scenes, c);
        if (r < bestResidual) {
            bestResidual = r;
            best = c;
        }
        return r;
    };
    if (e == Exercise::Diffuse) {
        tryOne(32.0f, false);
        return best;
    }
    // The exponent itself, or for the materials exercise its scale of material.shininess
    // (1/128: the table's shininess used without the chapter's factor).
    const bool scale = phonglabSetsUniforms(e);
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

std::string number(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", static_cast<double>(v));
    return buf;
}

// Round numbers, tried before the fitted ones: "0.1", not "0.1003".
float snapped(float v, float step) {
    return std::round(v / step) * step;
}

LearnerConstants rounded(Exercise e, LearnerConstants c) {
    c.ambient = snapped(c.ambient, 0.01f);
    c.diffuse = snapped(c.diffuse, 0.01f);
    c.specular = snapped(c.specular, 0.01f);
    if (!phonglabSetsUniforms(e)) {
        c.shininess = std::max(1.0f, std::round(c.shininess));
    } else {
        // A scale of material.shininess: 1 as set, 1/128 without the chapter's factor, else
        // three figures.
        const float ratios[] = {1.0f, 1.0f / 128.0f};
        const auto near = std::find_if(std::begin(ratios), std::end(ratios), [&](float r) {
            return std::abs(std::log2(c.shininess / r)) < 0.05f;
        });
        c.shininess = near != std::end(ratios) ? *near : std::stof(number(c.shininess));
    }
    return c;
}

std::string rgbText(const glm::vec3& c) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%d, %d, %d)", static_cast<int>(std::lround(c.x * 255.0f)),
                  static_cast<int>(std::lround(c.y * 255.0f)),
                  static_cast<int>(std::lround(c.z * 255.0f)));
    return buf;
}

}  // namespace

std::optional<Exercise> exerciseNamed(std::string_view name) {
    for (std::size_t i = 0; i < kExerciseNames.size(); ++i) {
        if (kExerciseNames[i] == name) return static_cast<Exercise>(i);
    }
    return std::nullopt;
}

std::string exerciseListText() {
    std::string s;
    for (std::size_t i = 0; i < kExerciseNames.size(); ++i) {
        s += (i ? ", " : "") + std::string(kExerciseNames[i]) + " (" +
             std::string(kExerciseMeanings[i]) + ")";
    }
    return s;
}

std::string exerciseRefusalText(const std::string& given) {
    return "one of " + exerciseListText() +
           didYouMean(given,
                      std::vector<std::string>(kExerciseNames.begin(), kExerciseNames.end()));
}

std::vector<BatteryScene> exerciseBattery(Exercise e) {
    std::vector<BatteryScene> out;
    const std::vector<BatteryRow>& rows = batteryRows();
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const BatteryRow& r = rows[i];
        std::vector<std::string> flags = {"--size", "320x240"};
        std::string name = r.name;
        if (e == Exercise::Materials) {
            // A table material each (16 of the 24, dark and bright, metals, stones, plastics and
            // rubbers), under the chapter's light: ambient 0.2, diffuse 0.5, specular 1, every
            // fourth scene's in colours of its own (a term's light and its material's told apart).
            const TableMaterial& m = kMaterialTable[(i * 5) % kMaterialTable.size()];
            const bool coloured = i % 4 == 3;
            flags.insert(flags.end(),
                         {"--material", std::string(m.name), "--light",
                          coloured ? "point:ambient=0.25,0.15,0.1:diffuse=0.4,0.55,0.7:specular=1,"
                                     "0.9,0.6"
                                   : "point:ambient=0.2,0.2,0.2:diffuse=0.5,0.5,0.5:specular=1,1,"
                                     "1"});
            name += ", " + std::string(m.name);
        }
        if (usesMaps(e)) {
            // The chapter's crate maps, the chapter's light (ambient 0.2, diffuse 0.5, specular
            // 1, every fourth scene's in colours of its own) and material.shininess 64 (every
            // third 16: a wide highlight over the wood and steel). The strengths are the light's
            // here, as the chapter has them: the material's are 1.
            const bool coloured = i % 4 == 3;
            flags.insert(flags.end(),
                         {"--diffuse-map", "builtin:crate", "--specular-map",
                          e == Exercise::ColouredSpecular ? "builtin:crate-specular-colour"
                                                          : "builtin:crate-specular",
                          "--ambient", "1", "--diffuse", "1", "--specular", "1", "--shininess",
                          i % 3 == 2 ? "16" : "64", "--light",
                          coloured ? "point:ambient=0.25,0.15,0.1:diffuse=0.4,0.55,0.7:specular=1,"
                                     "0.9,0.6"
                                   : "point:ambient=0.2,0.2,0.2:diffuse=0.5,0.5,0.5:specular=1,1,"
                                     "1"});
            if (e == Exercise::Emission) {
                flags.insert(flags.end(), {"--emission-map", "builtin:crate-emission"});
            }
        }
        flags.insert(flags.end(), r.flags.begin(), r.flags.end());
        out.push_back({name, flags, sceneFromArgs(flags)});
    }
    return out;
}

std::string constantsText(Exercise e, const LearnerConstants& c) {
    if (usesMaps(e)) {
        // What the images have of the maps and the uniforms: each 1 when used as set.
        return "light.ambient x diffuse map x" + number(c.ambient) +
               ", light.diffuse x diffuse map x" + number(c.diffuse) +
               ", light.specular x specular map x" + number(c.specular) + ", material.shininess x" +
               number(c.shininess) + ", " +
               (c.specularGuard ? "a guard (no highlight where N.L <= 0)" : "no guard");
    }
    if (e == Exercise::Materials) {
        // What the images have of the uniforms: each 1 when they are used as set.
        return "material.ambient x" + number(c.ambient) + ", material.diffuse x" +
               number(c.diffuse) + ", material.specular x" + number(c.specular) +
               ", material.shininess x" + number(c.shininess) + ", " +
               (c.specularGuard ? "a guard (no highlight where N.L <= 0)" : "no guard");
    }
    std::string s = "ambient " + number(c.ambient) + ", diffuse " + number(c.diffuse);
    if (e != Exercise::Diffuse) {
        s += ", specular " + number(c.specular) + ", shininess " + number(c.shininess) + ", " +
             (c.specularGuard ? "a guard (no highlight where N.L <= 0)" : "no guard");
    }
    return s;
}

Scene expectedScene(Exercise e, const BatteryScene& b, const LearnerConstants& c, Mistake mistake) {
    Scene s = shadedFor(e, b.scene, mistake);
    MaterialSpec& m = s.materials.at(0);
    if (usesMaps(e)) {
        // Exercise 1: the learner inverts the map phonglab binds, so the reference reads the
        // inverted one.
        if (e == Exercise::InvertedSpecular) m.maps[1] = "builtin:crate-specular-inverted";
        // The maps' texels take the colours' place, so the scales are the strengths' (1 in the
        // battery: the light's terms carry the chapter's 0.2, 0.5 and 1).
        m.ambient *= c.ambient;
        m.diffuse *= c.diffuse;
        m.specular *= c.specular;
        m.shininess *= c.shininess;
        s.shading.specularGuard = c.specularGuard;
        return s;
    }
    if (e == Exercise::Materials) {
        // The table's colours and exponent scaled: the uniforms as the images have them.
        auto scale = [](std::optional<glm::vec3>& colour, float k) {
            if (colour) *colour *= k;
        };
        scale(m.ambientColor, c.ambient);
        scale(m.diffuseColor, c.diffuse);
        scale(m.specularColor, c.specular);
        m.shininess *= c.shininess;
        s.shading.specularGuard = c.specularGuard;
        return s;
    }
    m.ambient = c.ambient;
    m.diffuse = c.diffuse;
    m.specular = e == Exercise::Diffuse ? 0.0f : c.specular;
    m.shininess = c.shininess;
    s.shading.specularGuard = c.specularGuard;
    return s;
}

std::string verdictText(const CheckReport& r) {
    const auto passed = std::count_if(r.scenes.begin(), r.scenes.end(),
                                      [](const SceneVerdict& v) { return v.passed; });
    char tolerance[64];
    std::snprintf(tolerance, sizeof tolerance, "(max %d/255, mean %s/255)",
                  kObjectTolerance.maxDiff,
                  number(static_cast<float>(kObjectTolerance.meanDiff)).c_str());
    std::string missing;
    for (const std::string& t : r.missingTerms) missing += (missing.empty() ? "" : " and ") + t;
    return std::string(r.passed ? "passed" : "failed") + ": " + std::to_string(passed) + " of " +
           std::to_string(r.scenes.size()) + " scenes within the thresholds " + tolerance +
           (missing.empty() ? ""
                            : ", but the " + missing + " term" +
                                  (r.missingTerms.size() > 1 ? "s are" : " is") + " missing");
}

std::string pixelText(const Diagnosis& d) {
    if (d.x < 0) return {};
    char line[160];
    std::snprintf(line, sizeof line, "at (%d, %d) of '%s': yours (%d, %d, %d), ", d.x, d.y,
                  d.pixelScene.c_str(), d.yours.r, d.yours.g, d.yours.b);
    return line + d.ledger;
}

LearnerConstants findConstants(Exercise e, const std::vector<BatteryScene>& battery,
                               const std::vector<Image>& yours, Mistake mistake) {
    return fitConstants(e, sample(e, battery, yours, mistake));
}

namespace {

// `yours` with each channel that is one step off the reference at a rounding tie of the exact
// value (ReferenceImage::ties) set to the reference's: either neighbour is right there.
Image withTiesForgiven(Image mine, const ReferenceImage& ref) {
    for (int y = 0; y < mine.height(); ++y) {
        for (int x = 0; x < mine.width(); ++x) {
            const std::uint8_t t = ref.ties[static_cast<std::size_t>(y) * mine.width() + x];
            if (t == 0) continue;
            Rgba8& p = mine.at(x, y);
            const Rgba8 q = ref.color.at(x, y);
            std::uint8_t* pc[3] = {&p.r, &p.g, &p.b};
            const std::uint8_t qc[3] = {q.r, q.g, q.b};
            for (int ch = 0; ch < 3; ++ch) {
                if (((t >> ch) & 1u) && std::abs(int(*pc[ch]) - int(qc[ch])) == 1) *pc[ch] = qc[ch];
            }
        }
    }
    return mine;
}

// A slip of the Materials chapter's shader, as the scene it draws: the reference drawn of it
// tells the learner's images apart.
using SceneSlip = void (*)(Scene&);

std::vector<SceneVerdict> verdicts(Exercise e, const std::vector<BatteryScene>& battery,
                                   const std::vector<Image>& yours, const LearnerConstants& c,
                                   Mistake mistake, std::vector<Image>* expected,
                                   SceneSlip slip = nullptr, bool coarseWeights = false) {
    std::vector<SceneVerdict> out;
    for (std::size_t i = 0; i < battery.size(); ++i) {
        Scene scene = expectedScene(e, battery[i], c, mistake);
        if (slip != nullptr) slip(scene);
        const ReferenceImage ref = renderReference(scene);
        const ReferenceComparison cmp =
            compareWithReference(withTiesForgiven(yours.at(i), ref), ref, coarseWeights);
        SceneVerdict v;
        v.name = battery[i].name;
        v.passed = withinSpine(cmp);
        v.max = cmp.object.maxDiff;
        v.mean = cmp.object.worstMean();
        v.worstX = cmp.object.worstX;
        v.worstY = cmp.object.worstY;
        out.push_back(v);
        if (expected != nullptr) expected->push_back(ref.color);
    }
    return out;
}

bool allPass(const std::vector<SceneVerdict>& v) {
    return std::all_of(v.begin(), v.end(), [](const SceneVerdict& s) { return s.passed; });
}

// The found constants `c` at which every image is within the thresholds of the reference:
// rounded first, as the found constants are reported (a fit a few thousandths off moves a flat
// face's mean), then as fitted.
std::optional<LearnerConstants> passingAt(Exercise e, const std::vector<BatteryScene>& scenes,
                                          const std::vector<Image>& yours,
                                          const LearnerConstants& c, Mistake mistake) {
    for (const LearnerConstants& tried : {rounded(e, c), c}) {
        if (allPass(verdicts(e, scenes, yours, tried, mistake, nullptr))) return tried;
    }
    return std::nullopt;
}

// The terms, each judged where it is what the pixel shows, and the worst pixel, against the
// reference at `at`: the message, unless one was found already.
void diagnoseTerms(Exercise e, const std::vector<BatteryScene>& battery,
                   const std::vector<Image>& yours, std::vector<SceneSamples>& samples,
                   const std::vector<std::size_t>& failing, const LearnerConstants& at,
                   const CheckReport& report, Diagnosis& d) {
    double worst[3] = {0, 0, 0};  // ambient, diffuse, specular regions
    if (samples.empty()) samples = sample(e, battery, yours, Mistake::None);
    for (const std::size_t i : failing) {
        const SceneSamples& sc = samples[i];
        for (const Sample& p : sc.samples) {
            const Basis b = basisAt(e, p, at.shininess, at.specularGuard);
            const glm::vec3 diff = glm::abs(colourOf(b, at) - p.yours) * 255.0f;
            const double err = std::max({diff.x, diff.y, diff.z});
            // The diffuse exercise has no specular term: where a highlight would be (the
            // chapter's 0.5 and 32) is still told apart, for an image that has one.
            const float highlight =
                e == Exercise::Diffuse
                    ? 0.5f * basisAt(Exercise::Specular, p, 32.0f, false).specular
                    : at.specular * b.specular;
            const int region = highlight * largest(b.specularTint) >= 2.0f / 255.0f ? 2
                               : at.diffuse * b.diffuse * largest(b.diffuseTint) >= 2.0f / 255.0f
                                   ? 1
                                   : 0;
            worst[region] = std::max(worst[region], err);
        }
    }
    const double limit = kObjectTolerance.maxDiff + 1.0;
    d.ambient = worst[0] > limit ? TermVerdict::Wrong : TermVerdict::Ok;
    d.diffuse = worst[1] > limit ? TermVerdict::Wrong : TermVerdict::Ok;
    d.specular = worst[2] > limit ? TermVerdict::Wrong : TermVerdict::Ok;
    // The worst pixel of the worst failing scene.
    std::size_t w = failing[0];
    for (const std::size_t i : failing) {
        if (report.scenes[i].max > report.scenes[w].max) w = i;
    }
    const SceneVerdict& v = report.scenes[w];
    d.pixelScene = v.name;
    d.x = v.worstX;
    d.y = v.worstY;
    if (d.x >= 0) {
        d.yours = yours[w].at(d.x, d.y);
        d.expected = report.expected[w].at(d.x, d.y);
        ReferenceRenderer r(shadedFor(e, expectedScene(e, battery[w], at), Mistake::None));
        if (const auto hit = r.trace(d.x, d.y); hit && hit->surface.kind() == SurfaceKind::Object) {
            const Basis b =
                basisAt(e, sampleAt(e, r, *hit, glm::vec3(0.0f)), at.shininess, at.specularGuard);
            const std::vector<LightTerms> t = r.termsAt(*hit);
            d.ledger =
                usesMaps(e)
                    ? "expected " + rgbText(colourOf(b, at)) +
                          " = light.ambient x diffuse texel x " + number(at.ambient * b.ambient) +
                          " + light.diffuse x diffuse texel x " + number(at.diffuse * b.diffuse) +
                          " + light.specular x specular texel x " +
                          number(at.specular * b.specular) +
                          (e == Exercise::Emission ? " + emission texel " + rgbText(b.emission)
                                                   : std::string())
                : e == Exercise::Materials
                    ? "expected " + rgbText(colourOf(b, at)) +
                          " = light.ambient x material.ambient x " +
                          number(at.ambient * b.ambient) +
                          " + light.diffuse x material.diffuse x " +
                          number(at.diffuse * b.diffuse) +
                          " + light.specular x material.specular x " +
                          number(at.specular * b.specular)
                    : "expected " + rgbText(colourOf(b, at)) + " = (ambient " +
                          number(at.ambient * b.ambient) + " + diffuse " +
                          number(at.diffuse * b.diffuse) + " + specular " +
                          number(at.specular * b.specular) + ") x lightColor x objectColor";
            if (!t.empty() && !perVertex(e)) {
                d.ledger += "; N.L " + number(t[0].NdotL) + ", R.V " + number(t[0].RdotV) +
                            ", N.H " + number(t[0].NdotH);
            }
        }
    }
    if (d.message.empty()) {
        std::vector<std::string> ok, wrong;
        auto say = [&](const char* name, TermVerdict t) {
            (t == TermVerdict::Ok ? ok : wrong).push_back(name);
        };
        say("ambient", d.ambient);
        say("diffuse", d.diffuse);
        if (e != Exercise::Diffuse) say("specular", d.specular);
        // "ambient", "ambient and diffuse", "ambient, diffuse and specular"
        auto list = [](const std::vector<std::string>& names) {
            std::string s;
            for (std::size_t i = 0; i < names.size(); ++i) {
                s += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
            }
            return s;
        };
        const bool extraHighlight = e == Exercise::Diffuse && d.specular == TermVerdict::Wrong;
        char where[160];
        std::snprintf(where, sizeof where, "largest difference at pixel (%d, %d) of scene '%s'",
                      d.x, d.y, d.pixelScene.c_str());
        const std::string matches =
            ok.empty() ? "" : list(ok) + (ok.size() == 1 ? " matches; " : " match; ");
        const std::string doesNot =
            "the " + list(wrong) + (wrong.size() == 1 ? " term does not" : " terms do not");
        if (extraHighlight) {
            d.message = (wrong.empty() ? matches : doesNot + " match; ") +
                        "your image has a highlight (a specular term) where the diffuse "
                        "exercise has none: " +
                        std::string(where);
        } else if (wrong.empty()) {
            d.message = "each term matches on its own, yet the sum does not: " + std::string(where);
        } else {
            d.message = matches + doesNot + ": " + where;
        }
    }
}

// The slips of the chapters whose uniforms phonglab sets, each as the scene its images are of:
// the Materials chapter's, and the Lighting maps chapter's plumbing (where a learner most often
// trips). `only`: the one exercise it belongs to; none: every exercise of its chapter.
struct SetUniformSlip {
    const char* name;
    const char* meaning;
    SceneSlip apply;
    bool maps;  // the Lighting maps chapter's (else the Materials chapter's)
    std::optional<Exercise> only;
};
const SetUniformSlip kSetUniformSlips[] = {
    {"material-terms-swapped",
     "material.ambient and material.diffuse exchanged (ambient = light.ambient * "
     "material.diffuse, diffuse = light.diffuse * (diff * material.ambient)): each term takes its "
     "own member of the material",
     [](Scene& s) {
         MaterialSpec& m = s.materials.at(0);
         std::swap(m.ambientColor, m.diffuseColor);
     },
     false, std::nullopt},
    {"light-terms-swapped",
     "light.ambient and light.diffuse exchanged (ambient = light.diffuse * material.ambient, "
     "diffuse = light.ambient * ...): each term takes its own member of the light",
     [](Scene& s) {
         Light& l = s.lights.at(0);
         std::swap(l.ambient, l.diffuse);
     },
     false, std::nullopt},
    {"shininess-not-times-128",
     "the exponent is the table's shininess as it is (0.6 for emerald), not times 128 (76.8) as "
     "the chapter says: phonglab sets material.shininess to the product, use it as it is",
     [](Scene& s) { s.materials.at(0).shininess /= 128.0f; }, false, std::nullopt},
    {"maps-swapped",
     "each map read through the other's sampler (texture(material.specular, ...) for the "
     "diffuse colour): the diffuse map is material.diffuse, at unit 0, the specular map "
     "material.specular, at unit 1",
     [](Scene& s) { std::swap(s.materials.at(0).maps[0], s.materials.at(0).maps[1]); }, true,
     std::nullopt},
    {"specular-map-unused",
     "the specular term without the specular map's texel (light.specular * spec): the wood "
     "shines as the steel does; multiply by texture(material.specular, TexCoords).rgb",
     [](Scene& s) {
         MaterialSpec& m = s.materials.at(0);
         m.maps[1].clear();
         m.specularColor = glm::vec3(1.0f);
     },
     true, std::nullopt},
    {"specular-map-not-inverted",
     "the specular map used as it is: exercise 1 inverts it, vec3(1.0) - texture(material."
     "specular, TexCoords).rgb, so the wood shines and the steel does not",
     [](Scene& s) { s.materials.at(0).maps[1] = "builtin:crate-specular"; }, true,
     Exercise::InvertedSpecular},
    {"specular-map-one-channel",
     "one channel of the coloured specular map for all three (.r): use its .rgb, each channel "
     "its own",
     [](Scene& s) { s.materials.at(0).maps[1] = "builtin:crate-specular-colour-red"; }, true,
     Exercise::ColouredSpecular},
    {"emission-not-added",
     "the emission map's texel is not in the colour (sampled and never added, or not sampled): "
     "add texture(material.emission, TexCoords).rgb to the result",
     [](Scene& s) { s.materials.at(0).maps[2].clear(); }, true, Exercise::Emission},
};

// The exercises whose uniforms phonglab sets (Materials, Lighting maps): the images are held to
// the reference at the uniforms as set; what the images have of them is found all the same, for
// the diagnosis, and the chapter's slips are tried.
CheckReport gradeSetUniforms(Exercise e, const std::vector<BatteryScene>& battery,
                             const std::vector<Image>& yours, bool coarseWeights) {
    CheckReport report;
    report.exercise = e;
    std::vector<SceneSamples> samples = sample(e, battery, yours, Mistake::None);
    report.found = rounded(e, fitConstants(e, samples));
    report.scenes = verdicts(e, battery, yours, kConstantsAsSet, Mistake::None, &report.expected,
                             nullptr, coarseWeights);
    report.passed = allPass(report.scenes);
    if (report.passed) return report;

    std::vector<std::size_t> failing;
    std::vector<BatteryScene> failingScenes;
    std::vector<Image> failingImages;
    for (std::size_t i = 0; i < report.scenes.size(); ++i) {
        if (report.scenes[i].passed) continue;
        failing.push_back(i);
        failingScenes.push_back(battery[i]);
        failingImages.push_back(yours[i]);
    }
    Diagnosis d;
    // A term the images lack, found at 0 (the starter's TODOs).
    constexpr float kPresent = 0.02f;
    std::vector<std::string> missing;
    if (report.found.diffuse < kPresent) missing.push_back("diffuse");
    if (report.found.specular < kPresent) missing.push_back("specular");
    if (!missing.empty()) {
        report.missingTerms = missing;
        const bool both = missing.size() == 2;
        d.message = "your images have no " +
                    (both ? std::string("diffuse or specular term") : missing[0] + " term") +
                    " (found at 0 times material." + (both ? "diffuse and .specular" : missing[0]) +
                    "): write " + (both ? "them" : "it") + " where the TODO is";
    }
    // A slip of the chapter's: every failing scene within the thresholds of its reference.
    auto trySlip = [&](const char* name, const char* meaning, SceneSlip apply) {
        if (!d.message.empty()) return;
        if (allPass(verdicts(e, failingScenes, failingImages, kConstantsAsSet, Mistake::None,
                             nullptr, apply, coarseWeights))) {
            d.message = "your images match the slip " + std::string(name) + " in " +
                        std::to_string(failing.size()) + " of " + std::to_string(failing.size()) +
                        " failing scenes: " + meaning;
        }
    };
    for (const SetUniformSlip& slip : kSetUniformSlips) {
        if (slip.maps == usesMaps(e) && (!slip.only || *slip.only == e)) {
            trySlip(slip.name, slip.meaning, slip.apply);
        }
    }
    diagnoseTerms(e, battery, yours, samples, failing, kConstantsAsSet, report, d);
    report.diagnosis = d;
    return report;
}

}  // namespace

CheckReport gradeExercise(Exercise e, const std::vector<BatteryScene>& battery,
                          const std::vector<Image>& yours,
                          const std::optional<LearnerConstants>& fixed, const LearnerSource& source,
                          bool coarseWeights) {
    // Nothing of the learner's to find there but slips: phonglab sets every value.
    if (phonglabSetsUniforms(e)) return gradeSetUniforms(e, battery, yours, coarseWeights);
    CheckReport report;
    report.exercise = e;
    report.fixedConstants = fixed.has_value();
    // The samples of every scene, traced once: the fit and the terms' diagnosis read them
    // (given constants need them only for a diagnosis).
    std::vector<SceneSamples> samples;
    if (!fixed) samples = sample(e, battery, yours, Mistake::None);
    const LearnerConstants fitted = fixed ? *fixed : fitConstants(e, samples);
    report.found = fitted;
    if (!fixed) {
        // Round numbers when they pass as well: "ambient 0.1", not "0.102" (the fit of 8-bit
        // images is a few thousandths off).
        report.found = rounded(e, fitted);
        report.scenes = verdicts(e, battery, yours, report.found, Mistake::None, &report.expected);
    }
    if (fixed || !allPass(report.scenes)) {
        report.found = fitted;
        report.expected.clear();
        report.scenes = verdicts(e, battery, yours, fitted, Mistake::None, &report.expected);
    }
    report.passed = allPass(report.scenes);
    // A term the exercise asks for must be there: the least squares find a missing one at 0,
    // which then "matches". (Given constants say what is there: the teacher's.)
    constexpr float kPresent = 0.02f;
    if (report.found.diffuse < kPresent) report.missingTerms.push_back("diffuse");
    if (e != Exercise::Diffuse && report.found.specular < kPresent) {
        report.missingTerms.push_back("specular");
    }
    if (report.passed && !report.missingTerms.empty()) {
        report.passed = false;
        Diagnosis d;
        const bool both = report.missingTerms.size() == 2;
        if (report.found.diffuse < kPresent) d.diffuse = TermVerdict::Wrong;
        if (e != Exercise::Diffuse && report.found.specular < kPresent) {
            d.specular = TermVerdict::Wrong;
        }
        d.message =
            "your images have no " +
            (both ? std::string("diffuse or specular term") : report.missingTerms[0] + " term") +
            " (found at strength 0; every image matches the reference without " +
            (both ? "them" : "it") + "): write " + (both ? "them" : "it") + " where the TODO is";
        report.diagnosis = d;
        return report;
    }
    if (report.passed) {
        // View space shows in the source as the view matrix on the position or the normal
        // (not gl_Position's projection * view, which every program has).
        bool mentionsView = false;
        for (const char* s : {"view * model", "view*model", "mat3(view", "inverse(view",
                              "view * vec4(lightPos", "view*vec4(lightPos"}) {
            mentionsView = mentionsView || source.vertex.find(s) != std::string::npos;
        }
        if (e == Exercise::ViewSpace && !mentionsView) {
            report.hints.push_back(
                "same image, but your vertex shader never multiplies by view: computed in world "
                "space? (the image is the same either way; exercise 3 asks for view space)");
        }
        return report;
    }

    std::vector<std::size_t> failing;
    for (std::size_t i = 0; i < report.scenes.size(); ++i) {
        if (!report.scenes[i].passed) failing.push_back(i);
    }
    Diagnosis d;
    // 0. Gouraud given a per-fragment program.
    if (e == Exercise::Gouraud) {
        const LearnerConstants c = findConstants(Exercise::Specular, battery, yours);
        if (passingAt(Exercise::Specular, battery, yours, c, Mistake::None)) {
            d.message =
                "your lighting is per fragment: it matches the specular exercise, not Gouraud "
                "(compute the lighting in the vertex shader and pass the colour on)";
        }
    }
    // 1. A named mistake: the failing scenes each within the thresholds of that mistake's
    // reference, its strengths found again under it (the rest as found).
    std::vector<BatteryScene> failingScenes;
    std::vector<Image> failingImages;
    for (const std::size_t i : failing) {
        failingScenes.push_back(battery[i]);
        failingImages.push_back(yours[i]);
    }
    if (d.message.empty()) {
        std::vector<std::size_t> matching;
        LearnerConstants underMistake;  // the first matching mistake's constants
        for (std::size_t m = 1; m < kMistakes.size(); ++m) {
            const auto mistake = static_cast<Mistake>(m);
            // The constants found again under the mistake: a mistake that darkens every face
            // throws the first fit off (reversed-light fits as "ambient 0.33, nothing else").
            const std::vector<SceneSamples> under =
                sample(e, failingScenes, failingImages, mistake);
            const LearnerConstants c = fixed ? *fixed : fitConstants(e, under);
            // The samples first: a mistake they already rule out is not drawn whole.
            if (!closeOnSamples(e, under, c) && !closeOnSamples(e, under, rounded(e, c))) continue;
            const std::optional<LearnerConstants> passing =
                fixed ? (allPass(verdicts(e, failingScenes, failingImages, c, mistake, nullptr))
                             ? fixed
                             : std::nullopt)
                      : passingAt(e, failingScenes, failingImages, c, mistake);
            if (passing) {
                if (matching.empty()) underMistake = *passing;
                matching.push_back(m);
            }
        }
        if (!matching.empty()) {
            const std::size_t m = matching[0];
            d.mistake = static_cast<Mistake>(m);
            // The constants are the learner's as the mistake explains the images (a fit without
            // it is thrown off), and what the images should be is drawn at them.
            if (!fixed && !(underMistake == report.found)) {
                report.found = underMistake;
                report.expected.clear();
                report.scenes =
                    verdicts(e, battery, yours, report.found, Mistake::None, &report.expected);
                failing.clear();
                for (std::size_t i = 0; i < report.scenes.size(); ++i) {
                    if (!report.scenes[i].passed) failing.push_back(i);
                }
                if (failing.empty()) failing.push_back(0);  // cannot be: the mistake differs
            }
            d.message = "your images match the mistake " + std::string(kMistakes[m].name) + " in " +
                        std::to_string(failing.size()) + " of " + std::to_string(failing.size()) +
                        " failing scenes: " + std::string(kMistakes[m].meaning);
            for (std::size_t k = 1; k < matching.size(); ++k) {
                d.message += "; " + std::string(kMistakes[matching[k]].name) +
                             " gives the same images (" +
                             std::string(kMistakes[matching[k]].meaning) + ")";
            }
            if (d.mistake == Mistake::NoNormalMatrix) {
                d.message += "; use transpose(inverse(mat3(model)))";
            }
        }
    }
    // 2. The terms, each judged where it is what the pixel shows; 3. the worst pixel.
    diagnoseTerms(e, battery, yours, samples, failing, report.found, report, d);
    report.diagnosis = d;
    return report;
}

}  // namespace phonglab
