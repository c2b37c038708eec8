// The report's lines.
#include "exercise/report_text.h"

#include <algorithm>
#include <cstdio>

#include "exercise/figure_text.h"
#include "reference/reference_check.h"

namespace phonglab {

std::string constantsText(Exercise e, const LearnerConstants& c) {
    if (e->traits.usesMaps()) {
        // What the images have of the maps and the uniforms: each 1 when used as set.
        return "light.ambient x diffuse map x" + figureText(c.ambient) +
               ", light.diffuse x diffuse map x" + figureText(c.diffuse) +
               ", light.specular x specular map x" + figureText(c.specular) +
               ", material.shininess x" + figureText(c.shininess) + ", " +
               (c.specularGuard ? "a guard (no highlight where N.L <= 0)" : "no guard");
    }
    if (e->traits.uniforms == ExerciseUniforms::Materials) {
        // What the images have of the uniforms: each 1 when they are used as set.
        return "material.ambient x" + figureText(c.ambient) + ", material.diffuse x" +
               figureText(c.diffuse) + ", material.specular x" + figureText(c.specular) +
               ", material.shininess x" + figureText(c.shininess) + ", " +
               (c.specularGuard ? "a guard (no highlight where N.L <= 0)" : "no guard");
    }
    std::string s = "ambient " + figureText(c.ambient) + ", diffuse " + figureText(c.diffuse);
    if (e->traits.specular) {
        s += ", specular " + figureText(c.specular) + ", shininess " + figureText(c.shininess) +
             ", " + (c.specularGuard ? "a guard (no highlight where N.L <= 0)" : "no guard");
    }
    return s;
}

std::string verdictText(const CheckReport& r) {
    const auto passed = std::count_if(r.scenes.begin(), r.scenes.end(),
                                      [](const SceneVerdict& v) { return v.matched; });
    char tolerance[64];
    std::snprintf(tolerance, sizeof tolerance, "(max %d/255, mean %s/255)",
                  kObjectTolerance.maxDiff,
                  figureText(static_cast<float>(kObjectTolerance.meanDiff)).c_str());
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

}  // namespace phonglab
