// Each lighting term at points whose answers are known, and the GLSL mirrors the C++ names.
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "lighting/gamma.h"
#include "lighting/light_terms.h"
#include "render/embedded_shaders.h"

namespace phonglab {
namespace {

LightSource pointAt(const glm::vec3& p) {
    LightSource l;
    l.position = p;
    return l;
}

TEST(LightTerms, AmbientIsTheStrengthWhateverTheGeometry) {
    Material m;
    m.ambient = 0.37f;
    const LightTerms t = lightTerms(pointAt({0, 0, -5}), m, {0, 0, 0}, {0, 0, 1}, {0, 0, 3}, {});
    EXPECT_FLOAT_EQ(t.ambientFactor, 0.37f);
    EXPECT_EQ(t.diffuseFactor, 0.0f);   // the light is behind the surface
    EXPECT_EQ(t.specularFactor, 0.0f);  // and the guard keeps the highlight off
}

TEST(LightTerms, DiffuseFollowsTheCosine) {
    Material m;
    m.diffuse = 2.0f;
    // Light at 60 degrees from the normal: cos 60 = 1/2.
    const glm::vec3 dir(std::sin(1.0471976f), 0.0f, std::cos(1.0471976f));
    const LightTerms t = lightTerms(pointAt(dir * 4.0f), m, {0, 0, 0}, {0, 0, 1}, {0, 0, 3}, {});
    EXPECT_NEAR(t.NdotL, 0.5f, 1e-6f);
    EXPECT_NEAR(t.diffuseFactor, 1.0f, 1e-6f);
    EXPECT_NEAR(t.distance, 4.0f, 1e-6f);
}

TEST(LightTerms, PhongAndBlinnHighlightsPeakWhereTheirVectorsLineUp) {
    Material m;
    m.specular = 1.0f;
    // Light and eye mirrored about the normal: R = V and H = N.
    const LightTerms phong =
        lightTerms(pointAt({1, 0, 1}), m, {0, 0, 0}, {0, 0, 1}, {-1, 0, 1}, {false, true});
    EXPECT_NEAR(phong.RdotV, 1.0f, 1e-6f);
    EXPECT_NEAR(phong.specularFactor, 1.0f, 1e-5f);
    const LightTerms blinn =
        lightTerms(pointAt({1, 0, 1}), m, {0, 0, 0}, {0, 0, 1}, {-1, 0, 1}, {true, true});
    EXPECT_NEAR(blinn.NdotH, 1.0f, 1e-6f);
    EXPECT_NEAR(blinn.specularFactor, 1.0f, 1e-5f);
}

TEST(LightTerms, AttenuationIsOneOverConstantLinearQuadratic) {
    LightSource l = pointAt({0, 0, 2});
    l.attenuation = {1.0f, 0.09f, 0.032f};
    const LightTerms t = lightTerms(l, Material{}, {0, 0, 0}, {0, 0, 1}, {0, 0, 3}, {});
    EXPECT_NEAR(t.attenuation, 1.0f / (1.0f + 0.18f + 0.128f), 1e-6f);
    // It scales every contribution, ambient included.
    const glm::vec3 c = lightContribution(t, l.color);
    EXPECT_NEAR(c.x, (t.ambientFactor + t.diffuseFactor + t.specularFactor) * t.attenuation, 1e-6f);
    EXPECT_NEAR(t.ambient.x, Material{}.ambient * t.attenuation, 1e-6f);
}

TEST(LightTerms, ADirectionalLightHasNoDistanceAndNoAttenuation) {
    LightSource l;
    l.kind = LightKind::Directional;
    l.direction = {0, 0, -2};   // shining down -z onto a +z face
    l.attenuation = {5, 5, 5};  // ignored
    const LightTerms t = lightTerms(l, Material{}, {7, 8, 0}, {0, 0, 1}, {0, 0, 3}, {});
    EXPECT_EQ(t.L, glm::vec3(0, 0, 1));
    EXPECT_EQ(t.attenuation, 1.0f);
    EXPECT_EQ(t.distance, 0.0f);
    EXPECT_NEAR(t.NdotL, 1.0f, 1e-6f);
}

TEST(LightTerms, ASpotIsFullInsideTheInnerConeSoftBetweenAndDarkOutside) {
    LightSource l;
    l.kind = LightKind::Spot;
    l.position = {0, 0, 5};
    l.direction = {0, 0, -1};
    l.cosInner = std::cos(glm::radians(10.0f));
    l.cosOuter = std::cos(glm::radians(20.0f));
    auto at = [&](float degrees) {
        const float x = 5.0f * std::tan(glm::radians(degrees));
        return lightTerms(l, Material{}, {x, 0, 0}, {0, 0, 1}, {0, 0, 3}, {});
    };
    EXPECT_EQ(at(5).spotIntensity, 1.0f);
    EXPECT_EQ(at(25).spotIntensity, 0.0f);
    const float theta = std::cos(glm::radians(15.0f));
    EXPECT_NEAR(at(15).spotIntensity, (theta - l.cosOuter) / (l.cosInner - l.cosOuter), 1e-5f);
    // Ambient is not cut by the cone; diffuse and specular are.
    EXPECT_EQ(at(25).ambientFactor, Material{}.ambient);
    EXPECT_EQ(at(25).diffuseFactor, 0.0f);
}

// Light casters' three spots, each its chapter's formula, inside, on and outside the cone at
// several distances: 5.3's hard edge (theta > cutOff) with the ambient unattenuated, 5.4's soft
// edge with all three attenuated, Multiple lights' with the ambient coned too.
TEST(LightTerms, EachChaptersSpotIsItsFormula) {
    const float cutOff = std::cos(glm::radians(12.5f)), outer = std::cos(glm::radians(17.5f));
    const glm::vec3 lightColor(1.0f);
    for (const float distance : {1.0f, 3.0f, 7.0f}) {
        for (const float degrees : {5.0f, 12.4f, 12.6f, 15.0f, 20.0f}) {
            SCOPED_TRACE(std::to_string(distance) + " at " + std::to_string(degrees));
            LightSource l;
            l.kind = LightKind::Spot;
            l.position = {0, 0, distance};
            l.direction = {0, 0, -1};
            l.attenuation = {1.0f, 0.09f, 0.032f};
            const float x = distance * std::tan(glm::radians(degrees));
            const glm::vec3 p(x, 0, 0);
            const float d = glm::length(l.position - p);
            const float att = 1.0f / (1.0f + 0.09f * d + 0.032f * (d * d));
            const float theta = glm::dot(glm::normalize(l.position - p), glm::vec3(0, 0, 1));
            Material m;
            // 5.3: the two cut-offs the same; lit only where theta > cutOff, the ambient alone
            // and unattenuated outside.
            l.cosInner = l.cosOuter = cutOff;
            l.ambientFalloff = AmbientFalloff::None;
            LightTerms t = lightTerms(l, m, p, {0, 0, 1}, {0, 0, 3}, {});
            const float hard = theta > cutOff ? 1.0f : 0.0f;
            EXPECT_EQ(t.spotIntensity, hard);
            EXPECT_NEAR(t.ambient.x, m.ambient, 1e-6f);
            EXPECT_NEAR(t.diffuse.x, m.diffuse * t.NdotL * hard * att, 1e-5f);
            EXPECT_NEAR(lightContribution(t, lightColor).x,
                        t.ambient.x + t.diffuse.x + t.specular.x, 1e-5f);
            // 5.4: soft, the ambient attenuated but not coned.
            l.cosOuter = outer;
            l.ambientFalloff = AmbientFalloff::Attenuated;
            t = lightTerms(l, m, p, {0, 0, 1}, {0, 0, 3}, {});
            const float soft = std::clamp((theta - outer) / (cutOff - outer), 0.0f, 1.0f);
            EXPECT_NEAR(t.spotIntensity, soft, 1e-5f);
            EXPECT_NEAR(t.ambient.x, m.ambient * att, 1e-6f);
            EXPECT_NEAR(t.diffuse.x, m.diffuse * t.NdotL * soft * att, 1e-5f);
            // Multiple lights: the ambient attenuated and coned.
            l.ambientFalloff = AmbientFalloff::AttenuatedAndCone;
            t = lightTerms(l, m, p, {0, 0, 1}, {0, 0, 3}, {});
            EXPECT_NEAR(t.ambient.x, m.ambient * att * soft, 1e-6f);
            EXPECT_NEAR(lightContribution(t, lightColor).x,
                        t.ambient.x + t.diffuse.x + t.specular.x, 1e-5f);
        }
    }
}

TEST(LightTerms, TheGuardIsPerLightAndOffRestoresTheChaptersLeak) {
    Material m;
    m.shininess = 4.0f;
    // Light below the surface's plane, eye above: R.V > 0 but N.L < 0.
    const LightSource l = pointAt({2.0f, 0.0f, -0.3f});
    const glm::vec3 eye{-2.0f, 0.0f, 0.5f};
    EXPECT_EQ(lightTerms(l, m, {0, 0, 0}, {0, 0, 1}, eye, {false, true}).specularFactor, 0.0f);
    EXPECT_GT(lightTerms(l, m, {0, 0, 0}, {0, 0, 1}, eye, {false, false}).specularFactor, 0.0f);
}

// A shader file as the binary has it built in (what the renderer compiles); empty if none.
std::string embeddedText(std::string_view name) {
    for (const EmbeddedShader& s : embeddedShaders()) {
        if (s.name == name) return std::string(s.text);
    }
    return {};
}

TEST(LightTerms, TheShaderDefinesEveryStructAndFunctionUnderTheSameName) {
    // lighting.glsl and the types it includes (light_types.glsl).
    const std::string glsl = embeddedText("lighting.glsl") + embeddedText("light_types.glsl");
    for (const char* signature :
         {"struct Material {", "struct LightSource {", "struct ShadingRules {",
          "struct LightTerms {", "vec3 reflectVector(vec3 incident, vec3 normal)",
          "float attenuationFactor(vec3 attenuation, float distance)",
          "float spotIntensity(LightSource light, vec3 toLight)",
          "float specularPower(float cosine, float shininess)",
          "LightTerms lightTerms(LightSource light, Material m, vec3 fragPos, vec3 normal, vec3 "
          "viewPos,",
          "vec3 lightContribution(LightTerms t, vec3 lightColor)",
          "vec3 termValue(LightTerms t, vec3 lightColor, bool termColours, int term)"}) {
        EXPECT_NE(glsl.find(signature), std::string::npos) << signature;
    }
}

// One field of the C++ LightTerms: its type as GLSL spells it, its name, its size in C++.
struct CppField {
    std::string_view type;
    std::string_view name;
    std::size_t bytes;
};

template <typename T>
constexpr CppField cppField(T LightTerms::*, std::string_view name) {
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, glm::vec3>,
                  "a LightTerms field of a type this test cannot name in GLSL");
    return {std::is_same_v<T, float> ? "float" : "vec3", name, sizeof(T)};
}

// The member pointer makes a renamed or removed C++ field a compile error, with the name written
// once; the static_assert below makes an added one an error until it is listed here.
#define PHONGLAB_LIGHT_TERMS_FIELD(name) cppField(&LightTerms::name, #name)
constexpr std::array kLightTermsFields = {
    PHONGLAB_LIGHT_TERMS_FIELD(N),
    PHONGLAB_LIGHT_TERMS_FIELD(L),
    PHONGLAB_LIGHT_TERMS_FIELD(V),
    PHONGLAB_LIGHT_TERMS_FIELD(R),
    PHONGLAB_LIGHT_TERMS_FIELD(H),
    PHONGLAB_LIGHT_TERMS_FIELD(NdotL),
    PHONGLAB_LIGHT_TERMS_FIELD(RdotV),
    PHONGLAB_LIGHT_TERMS_FIELD(NdotH),
    PHONGLAB_LIGHT_TERMS_FIELD(distance),
    PHONGLAB_LIGHT_TERMS_FIELD(attenuation),
    PHONGLAB_LIGHT_TERMS_FIELD(spotIntensity),
    PHONGLAB_LIGHT_TERMS_FIELD(ambientAttenuation),
    PHONGLAB_LIGHT_TERMS_FIELD(ambientFactor),
    PHONGLAB_LIGHT_TERMS_FIELD(diffuseFactor),
    PHONGLAB_LIGHT_TERMS_FIELD(specularFactor),
    PHONGLAB_LIGHT_TERMS_FIELD(ambient),
    PHONGLAB_LIGHT_TERMS_FIELD(diffuse),
    PHONGLAB_LIGHT_TERMS_FIELD(specular),
};
#undef PHONGLAB_LIGHT_TERMS_FIELD

constexpr std::size_t listedBytes() {
    std::size_t n = 0;
    for (const CppField& f : kLightTermsFields) n += f.bytes;
    return n;
}
// Floats and vec3s only, all 4-byte aligned: no padding, so a field missing from the list leaves
// the struct larger than the list.
static_assert(listedBytes() == sizeof(LightTerms), "LightTerms has a field the list above lacks");

// The fields of `struct NAME { ... };` in GLSL text, as (type, name): one declaration a line,
// comments dropped. Anything else (two names in one declaration) comes out as it is and fails
// the comparison rather than being skipped.
std::vector<std::pair<std::string, std::string>> glslFields(const std::string& glsl,
                                                            const std::string& name) {
    const std::size_t open = glsl.find("struct " + name + " {");
    if (open == std::string::npos) return {};
    const std::size_t begin = glsl.find('{', open) + 1;
    const std::size_t end = glsl.find("};", begin);
    std::istringstream body(glsl.substr(begin, end - begin));
    std::vector<std::pair<std::string, std::string>> out;
    for (std::string line; std::getline(body, line);) {
        line = line.substr(0, line.find("//"));
        std::istringstream words(line);
        std::string type, field;
        if (!(words >> type)) continue;  // a blank or comment line
        words >> field;
        if (!field.empty() && field.back() == ';') field.pop_back();
        out.emplace_back(type, field);
    }
    return out;
}

TEST(LightTerms, TheShaderHasEveryFieldOfLightTermsAndNoOther) {
    std::vector<std::pair<std::string, std::string>> cpp;
    for (const CppField& f : kLightTermsFields) cpp.emplace_back(f.type, f.name);
    const auto glsl = glslFields(embeddedText("lighting.glsl"), "LightTerms");
    ASSERT_FALSE(glsl.empty()) << "no struct LightTerms in lighting.glsl";
    // The same fields with the same types, in the same order: a field on one side only, or of
    // another type, fails here.
    EXPECT_EQ(glsl, cpp);
}

// The sRGB curve (IEC 61966-2-1): its fixed points, the line near black, the power above, and
// values outside [0, 1] clamped as a framebuffer clamps them.
TEST(Srgb, TheCurveIsTheStandardsOne) {
    EXPECT_FLOAT_EQ(srgbEncode(0.0f), 0.0f);
    EXPECT_NEAR(srgbEncode(1.0f), 1.0f, 1e-6);
    EXPECT_NEAR(srgbEncode(0.002f), 12.92f * 0.002f, 1e-7);  // the line
    EXPECT_NEAR(srgbEncode(0.0031308f), 0.0404500f, 1e-6);   // where the two meet
    EXPECT_NEAR(srgbEncode(0.1f), 0.3491902f, 1e-6);
    EXPECT_NEAR(srgbEncode(0.5f), 0.7353570f, 1e-6);
    EXPECT_FLOAT_EQ(srgbEncode(-0.5f), 0.0f);
    EXPECT_NEAR(srgbEncode(3.0f), 1.0f, 1e-6);
    const glm::vec3 c{0.1f, 0.5f, 2.0f};
    EXPECT_EQ(encodeOutput(Gamma::Linear, c), c);
    EXPECT_NEAR(encodeOutput(Gamma::Srgb, c).y, 0.7353570f, 1e-6);
}

}  // namespace
}  // namespace phonglab
