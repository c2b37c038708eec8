// Each lighting term at points whose answers are known, and the GLSL mirrors the C++ names.
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "lighting/light_terms.h"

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

TEST(LightTerms, TheGuardIsPerLightAndOffRestoresTheChaptersLeak) {
    Material m;
    m.shininess = 4.0f;
    // Light below the surface's plane, eye above: R.V > 0 but N.L < 0.
    const LightSource l = pointAt({2.0f, 0.0f, -0.3f});
    const glm::vec3 eye{-2.0f, 0.0f, 0.5f};
    EXPECT_EQ(lightTerms(l, m, {0, 0, 0}, {0, 0, 1}, eye, {false, true}).specularFactor, 0.0f);
    EXPECT_GT(lightTerms(l, m, {0, 0, 0}, {0, 0, 1}, eye, {false, false}).specularFactor, 0.0f);
}

TEST(LightTerms, TheShaderDefinesEveryStructAndFunctionUnderTheSameName) {
    // lighting.glsl and the types it includes (light_types.glsl).
    std::string glsl;
    for (const char* file : {"/shaders/lighting.glsl", "/shaders/light_types.glsl"}) {
        std::ifstream in(std::string(PHONGLAB_SOURCE_DIR) + file);
        ASSERT_TRUE(in) << file << " not found";
        std::ostringstream s;
        s << in.rdbuf();
        glsl += s.str();
    }
    for (const char* signature :
         {"struct Material {", "struct LightSource {", "struct ShadingRules {",
          "struct LightTerms {", "vec3 reflectVector(vec3 incident, vec3 normal)",
          "float attenuationFactor(vec3 attenuation, float distance)",
          "float spotIntensity(LightSource light, vec3 toLight)",
          "float specularPower(float cosine, float shininess)",
          "LightTerms lightTerms(LightSource light, Material m, vec3 fragPos, vec3 normal, vec3 "
          "viewPos,",
          "vec3 lightContribution(LightTerms t, vec3 lightColor)",
          "vec3 termValue(LightTerms t, vec3 lightColor, int term)"}) {
        EXPECT_NE(glsl.find(signature), std::string::npos) << signature;
    }
    // Every field of LightTerms, in both.
    for (const char* field : {"NdotL", "RdotV", "NdotH", "distance", "attenuation", "spotIntensity",
                              "ambientFactor", "diffuseFactor", "specularFactor"}) {
        EXPECT_NE(glsl.find(std::string("float ") + field + ";"), std::string::npos) << field;
    }
}

}  // namespace
}  // namespace phonglab
