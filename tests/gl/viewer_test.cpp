// The scene's viewer (where V points when not the camera): GL and the CPU reference agree in
// both lighting spaces, and a viewer at the camera is no viewer at all.
#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "image/image_compare.h"
#include "render/render_image.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

Scene seenFromElsewhere(LightingSpace space) {
    Scene s;
    s.width = 320;
    s.height = 240;
    s.shading.space = space;
    s.viewer = glm::vec3(2.5f, 1.5f, 3.0f);  // the highlight as seen from there
    return s;
}

class Viewer : public test::GlTestWithParam<LightingSpace> {};

TEST_P(Viewer, MatchesTheReferenceAndMovesTheHighlight) {
    SceneRenderer renderer;
    const Scene s = seenFromElsewhere(GetParam());
    const Image img = renderImage(renderer, s);
    const ReferenceImage ref = renderReference(s);
    const auto c = test::compareWithReference(img, ref);
    EXPECT_TRUE(test::withinSpine(c)) << test::describe(c);
    if (!test::withinSpine(c)) test::writeArtifacts("viewer", img, ref.color);
    // The same scene lit from the camera differs: the viewer is used, in either space.
    Scene camera = s;
    camera.viewer.reset();
    EXPECT_GT(compareImages(img, renderImage(renderer, camera)).maxDiff, 20);
}

TEST_P(Viewer, AViewerAtTheCameraIsTheCamera) {
    SceneRenderer renderer;
    Scene s = seenFromElsewhere(GetParam());
    s.viewer = s.camera.position;
    Scene none = s;
    none.viewer.reset();
    // View space carries the viewer through the view matrix (the camera lands on the origin up
    // to float rounding): at most a step.
    EXPECT_LE(compareImages(renderImage(renderer, s), renderImage(renderer, none)).maxDiff, 1);
}

INSTANTIATE_TEST_SUITE_P(Spaces, Viewer,
                         ::testing::Values(LightingSpace::World, LightingSpace::View));

}  // namespace
}  // namespace phonglab
