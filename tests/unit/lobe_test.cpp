// The lobes: the curve's value at V is the specular power the lighting terms give, and each
// curve peaks where its formula says.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "lighting/light_terms.h"
#include "lighting/lobe.h"

namespace phonglab {
namespace {

struct PointTerms {
    LightTerms t;
    float shininess;
};

PointTerms pointTerms(bool blinn) {
    LightSource light;
    light.position = {1.5f, 2.0f, 1.0f};
    Material m;
    m.shininess = 8.0f;
    ShadingRules rules;
    rules.blinn = blinn;
    const glm::vec3 fragPos(0.1f, 0.2f, 0.5f);
    return {lightTerms(light, m, fragPos, {0.1f, 0.2f, 1.0f}, {-0.8f, 0.6f, 3.0f}, rules),
            m.shininess};
}

TEST(Lobe, ItsValueAtVIsTheSpecularPowerOfTheLightingTerms) {
    for (const bool blinn : {false, true}) {
        const PointTerms s = pointTerms(blinn);
        const Lobe lobe = lobeAt(s.t.N, s.t.L, s.t.V, s.shininess, blinn);
        const float base = blinn ? s.t.NdotH : s.t.RdotV;
        EXPECT_NEAR(lobe.specularAtView, specularPower(base, s.shininess), 1e-6f) << blinn;
    }
}

TEST(Lobe, PhongPeaksAtTheMirrorOfLAndTheDiffuseAtN) {
    const PointTerms s = pointTerms(false);
    const Lobe lobe = lobeAt(s.t.N, s.t.L, s.t.V, s.shininess, false);
    const auto peak = std::max_element(lobe.specular.begin(), lobe.specular.end());
    const float peakAngle =
        lobe.anglesRadians[static_cast<std::size_t>(peak - lobe.specular.begin())];
    // R is L mirrored about N: the same angle on the other side.
    EXPECT_NEAR(peakAngle, -lobe.lightAngle, 0.02f);
    EXPECT_NEAR(*peak, 1.0f, 1e-3f);
    const auto diffusePeak = std::max_element(lobe.diffuse.begin(), lobe.diffuse.end());
    EXPECT_NEAR(lobe.anglesRadians[static_cast<std::size_t>(diffusePeak - lobe.diffuse.begin())],
                0.0f, 0.02f);
    EXPECT_NEAR(std::acos(glm::dot(s.t.N, s.t.L)), std::abs(lobe.lightAngle), 1e-4f);
}

TEST(Lobe, AHigherShininessNarrowsIt) {
    const PointTerms s = pointTerms(false);
    auto width = [&](float shininess) {
        const Lobe lobe = lobeAt(s.t.N, s.t.L, s.t.V, shininess, false);
        return std::count_if(lobe.specular.begin(), lobe.specular.end(),
                             [](float v) { return v > 0.5f; });
    };
    EXPECT_GT(width(4.0f), width(64.0f));
    EXPECT_GT(width(64.0f), 0);
}

}  // namespace
}  // namespace phonglab
