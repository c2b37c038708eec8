// Reading the chapter's constants from a program's source.
#include "exercise/declared_constants.h"

#include <regex>

namespace phonglab {

namespace {

// The first `NAME = LITERAL` (or `NAME=LITERAL`) in the text, the literal as a float.
std::optional<float> literalOf(const std::string& text, const std::string& name) {
    const std::regex assignment("\\b" + name +
                                R"(\s*=\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*;)");
    std::smatch m;
    if (!std::regex_search(text, m, assignment)) return std::nullopt;
    return std::stof(m[1].str());
}

// The exponent of the first pow(..., LITERAL).
std::optional<float> exponentOf(const std::string& text) {
    static const std::regex power(R"(\bpow\s*\([^;]*,\s*([0-9]*\.?[0-9]+)\s*\))");
    std::smatch m;
    if (!std::regex_search(text, m, power)) return std::nullopt;
    return std::stof(m[1].str());
}

}  // namespace

std::optional<LearnerConstants> declaredConstants(const ExerciseTraits& t,
                                                  const std::string& vertex,
                                                  const std::string& fragment) {
    const std::string text = vertex + "\n" + fragment;
    LearnerConstants c = kChapterConstants;
    const std::optional<float> ambient = literalOf(text, "ambientStrength");
    if (!ambient) return std::nullopt;
    c.ambient = *ambient;
    if (t.specular) {
        const std::optional<float> specular = literalOf(text, "specularStrength");
        const std::optional<float> shininess = exponentOf(text);
        if (!specular || !shininess) return std::nullopt;
        c.specular = *specular;
        c.shininess = *shininess;
    }
    return c;
}

}  // namespace phonglab
