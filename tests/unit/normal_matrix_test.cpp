// The normal matrix keeps normals perpendicular under non-uniform scale; mat3(model) does not.
#include <array>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry/cube.h"
#include "lighting/normal_matrix.h"
#include "scene/scene.h"

namespace phonglab {
namespace {

// A surface that is not aligned with the axes: its normal and two tangents spanning it.
struct Surface {
    glm::vec3 normal, tangentA, tangentB;
};
const std::array<Surface, 3> kSlanted = {{
    {glm::normalize(glm::vec3(1, 1, 0)), glm::normalize(glm::vec3(1, -1, 0)), {0, 0, 1}},
    {glm::normalize(glm::vec3(0, 1, 1)), glm::normalize(glm::vec3(0, 1, -1)), {1, 0, 0}},
    {glm::normalize(glm::vec3(1, 1, 1)), glm::normalize(glm::vec3(1, -1, 0)),
     glm::normalize(glm::vec3(1, 1, -2))},
}};

glm::mat4 seedNonUniform() {
    Object t;
    t.scale = {0.6f, 1.4f, 1.6f};  // the chapter's example
    t.rotate.degrees = 30.0f;
    t.rotate.axis = {1.0f, 0.3f, 0.5f};
    t.translate = {0.5f, -1.0f, 2.0f};
    return modelMatrix(t);
}

TEST(NormalMatrix, KeepsNormalsPerpendicularToTransformedSurfaces) {
    const glm::mat4 model = seedNonUniform();
    const glm::mat3 m(model);
    const glm::mat3 nm = normalMatrix(model);
    for (const Surface& s : kSlanted) {
        const glm::vec3 n = glm::normalize(nm * s.normal);
        EXPECT_NEAR(glm::dot(n, glm::normalize(m * s.tangentA)), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(n, glm::normalize(m * s.tangentB)), 0.0f, 1e-5f);
    }
}

TEST(NormalMatrix, ThePlainModelMatrixTiltsNormalsUnderNonUniformScale) {
    const glm::mat4 model = seedNonUniform();
    const glm::mat3 m(model);
    float worst = 0.0f;
    for (const Surface& s : kSlanted) {
        const glm::vec3 wrong = glm::normalize(m * s.normal);
        worst = std::max(worst, std::abs(glm::dot(wrong, glm::normalize(m * s.tangentA))));
    }
    EXPECT_GT(worst, 0.2f);  // about 12 degrees or more off perpendicular
}

TEST(NormalMatrix, EqualsTheModelRotationForRigidTransforms) {
    Object t;
    t.rotate.degrees = 73.0f;
    t.rotate.axis = {0.2f, 1.0f, -0.4f};
    t.translate = {3, 4, 5};
    const glm::mat4 model = modelMatrix(t);
    const glm::mat3 nm = normalMatrix(model);
    const glm::mat3 m(model);
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(nm[c][r], m[c][r], 1e-5f);
    }
}

TEST(NormalMatrix, AngleErrorFigure) {
    std::array<glm::vec3, 3> slanted{};
    for (std::size_t i = 0; i < kSlanted.size(); ++i) slanted[i] = kSlanted[i].normal;
    // Uniform scale and rotation: no error.
    Object uniform;
    uniform.scale = glm::vec3(2.5f);
    uniform.rotate.degrees = 40.0f;
    EXPECT_NEAR(maxNormalAngleErrorDegrees(modelMatrix(uniform), slanted), 0.0f, 1e-3f);
    // Scale (1, 2, 1) tilts the 45-degree normal (1,1,0): mat3 gives (1,2,0), the normal
    // matrix (1,1/2,0); atan(2) - atan(1/2) = 36.87 degrees.
    Object stretched;
    stretched.scale = {1.0f, 2.0f, 1.0f};
    const std::array<glm::vec3, 1> one = {glm::normalize(glm::vec3(1, 1, 0))};
    EXPECT_NEAR(maxNormalAngleErrorDegrees(modelMatrix(stretched), one), 36.8699f, 1e-3f);
    // The cube under translate * rotate * scale: its axis-aligned normals stay axis-aligned
    // under the scale, so leaving the normal matrix out changes only their length.
    EXPECT_NEAR(maxNormalAngleErrorDegrees(seedNonUniform(), cubeFaceNormals()), 0.0f, 1e-3f);
}

}  // namespace
}  // namespace phonglab
