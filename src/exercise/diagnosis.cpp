// The diagnosis: the mistakes and slips tried, the terms judged, the worst pixel's figures.
#include "exercise/diagnosis.h"

#include <algorithm>
#include <cstdio>

#include "exercise/expected_scene.h"
#include "exercise/figure_text.h"
#include "exercise/slips.h"
#include "lighting/light_terms.h"
#include "reference/reference_check.h"

namespace phonglab {

namespace {

float largest(const glm::vec3& v) {
    return std::max({v.x, v.y, v.z});
}

}  // namespace

FailingScenes failingScenes(const std::vector<SceneVerdict>& v,
                            const std::vector<BatteryScene>& battery,
                            const std::vector<Image>& yours) {
    FailingScenes f;
    f.index = failingIndices(v);
    for (const std::size_t i : f.index) {
        f.scenes.push_back(battery[i]);
        f.images.push_back(yours[i]);
    }
    return f;
}

MistakeMatch matchMistakes(Exercise e, const FailingScenes& failing,
                           const std::optional<LearnerConstants>& fixed) {
    MistakeMatch out;
    for (std::size_t m = 1; m < kMistakes.size(); ++m) {
        const auto mistake = static_cast<Mistake>(m);
        // The constants found again under the mistake: a mistake that darkens every face
        // throws the first fit off (reversed-light fits as "ambient 0.33, nothing else").
        const std::vector<SceneSamples> under = sample(e, failing.scenes, failing.images, mistake);
        const LearnerConstants c = fixed ? *fixed : fitConstants(e->traits, under);
        // The samples first: a mistake they already rule out is not drawn whole.
        if (!closeOnSamples(e->traits, under, c) &&
            !closeOnSamples(e->traits, under, rounded(e->traits, c))) {
            continue;
        }
        const std::optional<LearnerConstants> passing =
            fixed ? (allPass(verdicts(e, failing.scenes, failing.images, c, mistake, nullptr))
                         ? fixed
                         : std::nullopt)
                  : passingAt(e, failing.scenes, failing.images, c, mistake);
        if (passing) {
            if (out.mistakes.empty()) out.constants = *passing;
            out.mistakes.push_back(mistake);
        }
    }
    return out;
}

std::string mistakeMessage(const MistakeMatch& match, std::size_t failing) {
    const MistakeInfo& first = kMistakes[static_cast<std::size_t>(match.mistakes.at(0))];
    std::string s = "your images match the mistake " + std::string(first.name) + " in " +
                    std::to_string(failing) + " of " + std::to_string(failing) +
                    " failing scenes: " + std::string(first.meaning);
    for (std::size_t k = 1; k < match.mistakes.size(); ++k) {
        const MistakeInfo& other = kMistakes[static_cast<std::size_t>(match.mistakes[k])];
        s += "; " + std::string(other.name) + " gives the same images (" +
             std::string(other.meaning) + ")";
    }
    if (match.mistakes[0] == Mistake::NoNormalMatrix) s += "; use transpose(inverse(mat3(model)))";
    return s;
}

SlipMatch matchSlips(Exercise e, const FailingScenes& failing, bool coarseWeights,
                     std::span<const LearnerConstants> at) {
    const LearnerConstants asSet[] = {kConstantsAsSet};
    if (at.empty()) at = asSet;
    for (const std::string_view name : e->slips) {
        if (name.empty()) break;
        const Slip* slip = slipNamed(name);
        if (slip == nullptr) continue;  // the table test names it
        const LearnerConstants* matched = nullptr;
        for (const LearnerConstants& c : at) {
            if (matched == nullptr &&
                allPass(verdicts(e, failing.scenes, failing.images, c, Mistake::None, nullptr,
                                 slip->apply, coarseWeights))) {
                matched = &c;
            }
        }
        if (matched != nullptr) {
            return {std::string(slip->name),
                    "your images match the slip " + std::string(slip->name) + " in " +
                        std::to_string(failing.index.size()) + " of " +
                        std::to_string(failing.index.size()) +
                        " failing scenes: " + std::string(slip->meaning),
                    *matched};
        }
    }
    return {};
}

void diagnoseTerms(Exercise e, const std::vector<BatteryScene>& battery,
                   const std::vector<Image>& yours, std::vector<SceneSamples>& samples,
                   const std::vector<std::size_t>& failing, const LearnerConstants& at,
                   const std::vector<SceneVerdict>& scenes, const std::vector<Image>& expected,
                   Diagnosis& d) {
    const ExerciseTraits& t = e->traits;
    // The diffuse exercise has no specular term: where the chapter's would be is still told
    // apart, for an image that has one.
    ExerciseTraits withSpecular = t;
    withSpecular.specular = true;
    const bool emissionMap = !e->maps.emission.empty();
    double worst[4] = {0, 0, 0, 0};  // ambient, diffuse, specular and emission regions
    if (samples.empty()) samples = sample(e, battery, yours, Mistake::None);
    for (const std::size_t i : failing) {
        const SceneSamples& sc = samples[i];
        for (const Sample& p : sc.samples) {
            const Basis b = basisAt(t, p, at.shininess, at.specularGuard);
            const glm::vec3 diff = glm::abs(colourOf(b, at) - p.yours) * 255.0f;
            const double err = std::max({diff.x, diff.y, diff.z});
            // The diffuse exercise has no specular term: where a highlight would be (the
            // chapter's 0.5 and 32) is still told apart, for an image that has one.
            const float highlight = !t.specular
                                        ? 0.5f * basisAt(withSpecular, p, 32.0f, false).specular
                                        : at.specular * b.specular;
            const int region = emissionMap && largest(b.emission) >= 2.0f / 255.0f    ? 3
                               : highlight * largest(b.specularTint) >= 2.0f / 255.0f ? 2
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
    if (emissionMap) d.emission = worst[3] > limit ? TermVerdict::Wrong : TermVerdict::Ok;
    // The worst pixel of the worst failing scene.
    std::size_t w = failing[0];
    for (const std::size_t i : failing) {
        if (scenes[i].max > scenes[w].max) w = i;
    }
    const SceneVerdict& v = scenes[w];
    d.pixelScene = v.name;
    d.x = v.worstX;
    d.y = v.worstY;
    if (d.x >= 0) {
        d.yours = yours[w].at(d.x, d.y);
        d.expected = expected[w].at(d.x, d.y);
        ReferenceRenderer r(shadedFor(t, expectedScene(e, battery[w], at), Mistake::None));
        if (const auto hit = r.trace(d.x, d.y); hit && hit->surface.kind() == SurfaceKind::Object) {
            const Basis b =
                basisAt(t, sampleAt(t, r, *hit, glm::vec3(0.0f)), at.shininess, at.specularGuard);
            const std::vector<LightTerms> terms = r.termsAt(*hit);
            // The expected colour as the sum of its terms, each named as the exercise has it.
            auto sum = [&](const char* ambient, const char* diffuse, const char* specular) {
                return "expected " + rgbText(colourOf(b, at)) + " = " + ambient +
                       figureText(at.ambient * b.ambient) + " + " + diffuse +
                       figureText(at.diffuse * b.diffuse) + " + " + specular +
                       figureText(at.specular * b.specular);
            };
            d.ledger =
                t.usesMaps()
                    ? sum("light.ambient x diffuse texel x ", "light.diffuse x diffuse texel x ",
                          "light.specular x specular texel x ") +
                          (emissionMap ? " + emission texel " + rgbText(b.emission) : std::string())
                : t.uniforms == ExerciseUniforms::Materials
                    ? sum("light.ambient x material.ambient x ",
                          "light.diffuse x material.diffuse x ",
                          "light.specular x material.specular x ")
                    : sum("(ambient ", "diffuse ", "specular ") + ") x lightColor x objectColor";
            if (!terms.empty() && t.evaluate != Evaluate::Vertex) {
                d.ledger += "; N.L " + figureText(terms[0].NdotL) + ", R.V " +
                            figureText(terms[0].RdotV) + ", N.H " + figureText(terms[0].NdotH);
            }
        }
    }
    if (d.message.empty()) {
        std::vector<std::string> ok, wrong;
        auto say = [&](const char* name, TermVerdict verdict) {
            (verdict == TermVerdict::Ok ? ok : wrong).push_back(name);
        };
        say("ambient", d.ambient);
        say("diffuse", d.diffuse);
        if (t.specular) say("specular", d.specular);
        if (d.emission) say("emission", *d.emission);
        // "ambient", "ambient and diffuse", "ambient, diffuse and specular"
        auto list = [](const std::vector<std::string>& names) {
            return listText(names.data(), names.size());
        };
        d.termsMessage = true;
        const bool extraHighlight = !t.specular && d.specular == TermVerdict::Wrong;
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
            d.message = matches + doesNot + " match: " + where;
        }
    }
}

}  // namespace phonglab
