// The lab's normal matrix figure: zero where mat3(model) keeps the normals, large where a
// non-uniform scale tilts them.
#include "scene/normal_matrix_error.h"

#include <gtest/gtest.h>

#include "geometry/shapes.h"

namespace phonglab {
namespace {

TEST(NormalMatrixErrorFigure, ZeroOnTheCubesFacesNonZeroOnTheSphere) {
    Scene s;
    NormalMatrixErrorFigure figure;
    EXPECT_NEAR(figure(s, builtInMesh(s.objects[0].mesh)).allDirectionsDegrees, 0.0f, 1e-3f);
    s.objects[0].scale = {0.6f, 1.4f, 1.6f};
    const NormalMatrixError e = figure(s, builtInMesh(s.objects[0].mesh));
    // Axis-aligned face normals survive a scale applied before the rotation (T * R * S) ...
    EXPECT_NEAR(e.drawnMeshDegrees, 0.0f, 1e-3f);
    // ... but a corner direction (1,1,1) is tilted: mat3 gives (0.6,1.4,1.6), the normal
    // matrix (1/0.6,1/1.4,1/1.6); their angle is about 45 degrees.
    EXPECT_GT(e.allDirectionsDegrees, 30.0f);
    EXPECT_LT(e.allDirectionsDegrees, 60.0f);
    // The sphere has such directions among its own normals.
    s.objects[0].mesh = meshSpecOf("sphere");
    EXPECT_GT(figure(s, builtInMesh(s.objects[0].mesh)).drawnMeshDegrees, 30.0f);
    EXPECT_LE(figure(s, builtInMesh(s.objects[0].mesh)).drawnMeshDegrees,
              figure(s, builtInMesh(s.objects[0].mesh)).allDirectionsDegrees + 5.0f);
}

}  // namespace
}  // namespace phonglab
