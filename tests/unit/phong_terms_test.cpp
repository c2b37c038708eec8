// Each Phong term at angles whose answers are known, and the GLSL file mirrors the C++ names.
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "lighting/phong_terms.h"

namespace phonglab {
namespace {

constexpr float kPi = 3.14159265358979f;

glm::vec3 unitAt(float degreesFromZ) {
    const float a = degreesFromZ * kPi / 180.0f;
    return {std::sin(a), 0.0f, std::cos(a)};
}

TEST(PhongTerms, AmbientIsTheStrengthWhateverTheGeometry) {
    PhongParams p;
    p.ambientStrength = 0.37f;
    EXPECT_FLOAT_EQ(ambientFactor(p), 0.37f);
}

TEST(PhongTerms, DiffuseFollowsTheCosineAndStopsAtNinetyDegrees) {
    PhongParams p;
    p.diffuseStrength = 2.0f;
    const glm::vec3 n{0, 0, 1};
    EXPECT_NEAR(diffuseFactor(p, {n, unitAt(0), n}), 2.0f, 1e-6f);
    EXPECT_NEAR(diffuseFactor(p, {n, unitAt(60), n}), 1.0f, 1e-6f);  // cos 60 = 1/2
    EXPECT_NEAR(diffuseFactor(p, {n, unitAt(90), n}), 0.0f, 1e-6f);
    EXPECT_EQ(diffuseFactor(p, {n, unitAt(120), n}), 0.0f);  // behind: clamped, not negative
}

TEST(PhongTerms, ReflectMirrorsAboutTheNormalLikeGlsl) {
    const glm::vec3 n{0, 1, 0};
    const glm::vec3 r = reflectVector(glm::normalize(glm::vec3(1, -1, 0)), n);
    EXPECT_NEAR(r.x, std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(r.y, std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(r.z, 0.0f, 1e-6f);
    // A vector along the normal comes straight back.
    const glm::vec3 back = reflectVector({0, -1, 0}, n);
    EXPECT_NEAR(back.y, 1.0f, 1e-6f);
}

TEST(PhongTerms, PhongSpecularPeaksOnTheReflectionAndFallsAsCosinePower) {
    PhongParams p;
    p.specularStrength = 0.5f;
    p.shininess = 32.0f;
    const glm::vec3 n{0, 0, 1};
    const glm::vec3 l = unitAt(30);
    const glm::vec3 mirror = unitAt(-30);  // the reflection of -L about N
    EXPECT_NEAR(phongSpecularFactor(p, {n, l, mirror}), 0.5f, 1e-5f);
    // 10 degrees off the reflection: 0.5 * cos(10)^32.
    const float expected = 0.5f * std::pow(std::cos(10.0f * kPi / 180.0f), 32.0f);
    EXPECT_NEAR(phongSpecularFactor(p, {n, l, unitAt(-40)}), expected, 1e-5f);
    // Higher shininess: a smaller highlight at the same angle.
    p.shininess = 256.0f;
    EXPECT_LT(phongSpecularFactor(p, {n, l, unitAt(-40)}), expected * 0.5f);
}

TEST(PhongTerms, BlinnUsesTheHalfVector) {
    PhongParams p;
    p.specularStrength = 1.0f;
    p.shininess = 8.0f;
    const glm::vec3 n{0, 0, 1};
    // L and V symmetric about N: H = N, full strength.
    EXPECT_NEAR(blinnSpecularFactor(p, {n, unitAt(40), unitAt(-40)}), 1.0f, 1e-5f);
    // L at 40, V at 0: H at 20 degrees from N.
    const float expected = std::pow(std::cos(20.0f * kPi / 180.0f), 8.0f);
    EXPECT_NEAR(blinnSpecularFactor(p, {n, unitAt(40), unitAt(0)}), expected, 1e-5f);
}

TEST(PhongTerms, TheGuardRemovesHighlightsOnFacesTurnedAwayFromTheLight) {
    PhongParams p;
    const glm::vec3 n{0, 0, 1};
    // Light behind the surface (100 degrees from N), viewer near its reflection: the chapter's
    // formula still gives a highlight, because R.V ignores which side the light is on.
    const ShadingVectors phongCase{n, unitAt(100), unitAt(-80)};  // R is at -100 degrees
    const ShadingVectors blinnCase{n, unitAt(100), unitAt(-60)};  // H is at 20 degrees
    p.specularGuard = false;
    EXPECT_GT(phongSpecularFactor(p, phongCase), 0.01f);
    EXPECT_GT(blinnSpecularFactor(p, blinnCase), 0.01f);
    p.specularGuard = true;
    EXPECT_EQ(phongSpecularFactor(p, phongCase), 0.0f);
    EXPECT_EQ(blinnSpecularFactor(p, blinnCase), 0.0f);
}

TEST(PhongTerms, ContributionIsTheSumTimesTheLightColour) {
    PhongParams p;  // 0.5, 1.0, 0.5, 32
    const glm::vec3 n{0, 0, 1};
    // L = V = N: ambient 0.5, diffuse 1, specular 0.5 (R = N = V).
    const glm::vec3 c = lightContribution(p, {n, n, n}, {1.0f, 0.5f, 0.0f}, false);
    EXPECT_NEAR(c.x, 2.0f, 1e-5f);
    EXPECT_NEAR(c.y, 1.0f, 1e-5f);
    EXPECT_NEAR(c.z, 0.0f, 1e-6f);
}

TEST(PhongTerms, TheShaderDefinesEveryTermUnderTheSameName) {
    std::ifstream in(std::string(PHONGLAB_SOURCE_DIR) + "/shaders/lighting.glsl");
    ASSERT_TRUE(in) << "shaders/lighting.glsl not found";
    std::ostringstream s;
    s << in.rdbuf();
    const std::string glsl = s.str();
    for (const char* signature : {"float ambientFactor(PhongParams p)",
                                  "float diffuseFactor(PhongParams p, ShadingVectors v)",
                                  "vec3 reflectVector(vec3 incident, vec3 normal)",
                                  "float phongSpecularFactor(PhongParams p, ShadingVectors v)",
                                  "float blinnSpecularFactor(PhongParams p, ShadingVectors v)",
                                  "vec3 lightContribution(PhongParams p, ShadingVectors v, vec3 "
                                  "lightColor, bool useBlinn)"}) {
        EXPECT_NE(glsl.find(signature), std::string::npos) << signature;
    }
}

}  // namespace
}  // namespace phonglab
