// GL images of a table of scenes, through `render`'s code path, against the CPU reference.
#include <algorithm>
#include <cstdlib>
#include <functional>
#include <ostream>

#include <gtest/gtest.h>

#include "geometry/cube.h"
#include "gl/gl_fixture.h"
#include "render/render_image.h"
#include "support/reference_cases.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

using test::compareWithReference;
using test::describe;
using test::withinSpine;

using test::makeScene;
using test::SceneCase;
using test::sceneNamed;

const std::vector<SceneCase>& cases() {
    return test::referenceCases();
}

class ReferenceMatch : public test::GlTestWithParam<SceneCase> {};

TEST_P(ReferenceMatch, InteriorPixelsMatchTheCpuReference) {
    const Scene scene = makeScene(GetParam());
    SceneRenderer renderer;
    const Image actual = renderImage(renderer, scene);
    const ReferenceImage expected = renderReference(scene);
    const auto c = compareWithReference(actual, expected);

    // Guard against a vacuous pass: the scene must show plenty of the lit cube, and the light
    // cube when it is drawn and in view.
    EXPECT_GT(c.object.pixels, 3000u) << describe(c);
    const bool lightCubeInView =
        std::any_of(expected.surfaces.begin(), expected.surfaces.end(),
                    [](const SurfaceId& id) { return id.kind() == SurfaceKind::LightCube; });
    if (lightCubeInView) {
        EXPECT_GT(c.lightCube.pixels, 100u) << describe(c);
    }
    EXPECT_GT(c.background.pixels, 10000u) << describe(c);

    const bool ok = withinSpine(c);
    if (std::getenv("PHONGLAB_KEEP_IMAGES") != nullptr) {  // to look at passing cases too
        test::writeArtifacts("reference-" + GetParam().name, actual, expected.color);
    }
    if (!ok) {
        const std::string dir =
            test::writeArtifacts("reference-" + GetParam().name, actual, expected.color);
        ADD_FAILURE() << GetParam().name << ": " << describe(c) << " images in " << dir;
    }
    RecordProperty("object_max", c.object.maxDiff);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReferenceMatch, ::testing::ValuesIn(cases()),
                         [](const auto& p) { return p.param.name; });

// The checks above must be able to fail: each of these draws one scene with GL and compares it
// with the reference of a scene that differs in one way, which must be rejected.
class ReferenceCheckRejects : public test::GlTest {
  protected:
    static void expectRejected(const Scene& drawn, const Scene& referenced) {
        SceneRenderer renderer;
        const Image actual = renderImage(renderer, drawn);
        const auto c = compareWithReference(actual, renderReference(referenced));
        EXPECT_FALSE(withinSpine(c)) << describe(c);
    }
    template <typename Change>
    static void expectRejected(const std::string& name, Change change) {
        const Scene drawn = sceneNamed(name);
        Scene referenced = drawn;
        change(referenced);
        expectRejected(drawn, referenced);
    }
};

TEST_F(ReferenceCheckRejects, AReferenceWithTheWrongAmbient) {
    // A 4% error in one term.
    expectRejected("phong_world", [](Scene& s) { s.materials[0].ambient = 0.52f; });
}

TEST_F(ReferenceCheckRejects, GouraudAgainstAPhongReference) {
    Scene gouraud = sceneNamed("large_highlight_phong");
    test::useShading(gouraud, "gouraud");
    expectRejected(gouraud, sceneNamed("large_highlight_phong"));
}

TEST_F(ReferenceCheckRejects, PhongAgainstABlinnReference) {
    expectRejected("large_highlight_phong", [](Scene& s) { test::useShading(s, "blinn"); });
}

TEST_F(ReferenceCheckRejects, TheChaptersFormulaAgainstAGuardedReference) {
    ASSERT_FALSE(sceneNamed("specular_guard_off").shading.specularGuard);
    expectRejected("specular_guard_off", [](Scene& s) { s.shading.specularGuard = true; });
}

TEST_F(ReferenceCheckRejects, AnObjectLitWithoutTheNormalMatrix) {
    // The chapter's warning, made a test: on a non-uniformly scaled sphere, normals transformed
    // by mat3(model) light it visibly wrong, and the check sees it.
    ASSERT_FALSE(sceneNamed("sphere_normal_matrix_off").shading.normalMatrix);
    expectRejected("sphere_normal_matrix_off", [](Scene& s) { s.shading.normalMatrix = true; });
}

TEST_F(ReferenceCheckRejects, FlatAgainstAPhongReferenceOnTheSphere) {
    expectRejected("sphere_flat", [](Scene& s) { test::useShading(s, "phong"); });
}

TEST_F(ReferenceCheckRejects, TheCubeAgainstASphereReference) {
    Scene cube = sceneNamed("sphere_gouraud_view");
    cube.objects[0].mesh = meshSpecOf("cube");
    expectRejected(cube, sceneNamed("sphere_gouraud_view"));
}

TEST_F(ReferenceCheckRejects, AnImageUpsideDown) {
    const Scene scene = sceneNamed("phong_world");
    SceneRenderer renderer;
    Image actual = renderImage(renderer, scene);
    actual.flipRows();
    const auto c = compareWithReference(actual, renderReference(scene));
    EXPECT_FALSE(withinSpine(c)) << describe(c);
}

TEST_F(ReferenceCheckRejects, ABlankImage) {
    const Scene scene = sceneNamed("phong_world");
    Image blank(scene.width, scene.height, {26, 26, 26, 255});  // the background colour only
    const auto c = compareWithReference(blank, renderReference(scene));
    EXPECT_FALSE(withinSpine(c)) << describe(c);
}

}  // namespace
}  // namespace phonglab
