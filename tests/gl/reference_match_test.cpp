// GL images of a table of scenes, through `render`'s code path, against the CPU reference.
#include <algorithm>
#include <cstdlib>
#include <functional>
#include <ostream>

#include <gtest/gtest.h>

#include "geometry/cube.h"
#include "gl/gl_fixture.h"
#include "render/render_image.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

using test::compareWithReference;
using test::describe;
using test::withinSpine;

struct SceneCase {
    std::string name;
    std::function<void(Scene&)> setup;
};

// Test names and failure messages show the case's name, not its bytes.
void PrintTo(const SceneCase& c, std::ostream* os) {
    *os << c.name;
}

Scene makeScene(const SceneCase& c) {
    Scene s;
    // Small enough to keep the suite quick, large enough for thousands of interior pixels.
    s.width = 320;
    s.height = 240;
    c.setup(s);
    return s;
}

std::function<void(Scene&)> model(ShadingModel m, LightingSpace sp) {
    return [m, sp](Scene& s) {
        s.shading = m;
        s.space = sp;
    };
}

// The sphere is smaller than the cube: come closer so that it fills a good part of the view.
void sphereClose(Scene& s) {
    s.mesh = MeshKind::Sphere;
    s.camera.position = {1.5f, 0.9f, 1.6f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.light.position = {0.3f, 0.7f, 1.1f};
}

const std::vector<SceneCase>& cases() {
    static const std::vector<SceneCase> table = {
        {"phong_world", model(ShadingModel::Phong, LightingSpace::World)},
        {"phong_view", model(ShadingModel::Phong, LightingSpace::View)},
        {"gouraud_world", model(ShadingModel::Gouraud, LightingSpace::World)},
        {"gouraud_view", model(ShadingModel::Gouraud, LightingSpace::View)},
        {"blinn_world", model(ShadingModel::Blinn, LightingSpace::World)},
        {"blinn_view", model(ShadingModel::Blinn, LightingSpace::View)},
        {"flat_world", model(ShadingModel::Flat, LightingSpace::World)},
        {"flat_view", model(ShadingModel::Flat, LightingSpace::View)},
        {"nonuniform_rotated_phong",
         [](Scene& s) {
             s.object.scale = {0.6f, 1.4f, 1.6f};
             s.object.rotateDegrees = 30.0f;
             s.object.rotateAxis = {1.0f, 0.3f, 0.5f};
         }},
        {"nonuniform_rotated_gouraud_view",
         [](Scene& s) {
             s.object.scale = {0.6f, 1.4f, 1.6f};
             s.object.rotateDegrees = -50.0f;
             s.object.rotateAxis = {0.0f, 1.0f, 0.2f};
             s.shading = ShadingModel::Gouraud;
             s.space = LightingSpace::View;
         }},
        {"large_highlight_phong",
         [](Scene& s) {
             // Light close in front of the +z face and low shininess: a highlight most of a face.
             s.camera.position = {0.4f, 0.9f, 3.0f};
             s.camera.target = {0.0f, 0.0f, 0.0f};
             s.light.position = {0.2f, 0.5f, 1.3f};
             s.phong.shininess = 4.0f;
             s.phong.specularStrength = 1.0f;
             s.objectColor = {0.5f, 0.3f, 0.2f};
         }},
        {"large_highlight_blinn_view",
         [](Scene& s) {
             s.camera.position = {0.4f, 0.9f, 3.0f};
             s.camera.target = {0.0f, 0.0f, 0.0f};
             s.light.position = {0.2f, 0.5f, 1.3f};
             s.phong.shininess = 6.0f;
             s.objectColor = {0.4f, 0.4f, 0.3f};
             s.shading = ShadingModel::Blinn;
             s.space = LightingSpace::View;
         }},
        {"grazing_light",
         [](Scene& s) {
             // Just above the top face's plane: N.L near 0 across the top.
             s.light.position = {3.0f, 0.56f, 0.2f};
             s.phong.ambientStrength = 0.1f;
         }},
        {"colours_and_strengths",
         [](Scene& s) {
             s.objectColor = {0.2f, 0.6f, 0.9f};
             s.light.color = {1.0f, 0.8f, 0.6f};
             s.background = {0.3f, 0.25f, 0.2f};
             s.phong.ambientStrength = 0.2f;
             s.phong.diffuseStrength = 0.7f;
             s.phong.specularStrength = 1.0f;
             s.phong.shininess = 128.0f;
         }},
        {"animated_light_blinn",
         [](Scene& s) {
             s.time = 2.0;
             s.shading = ShadingModel::Blinn;
         }},
        {"specular_guard_off",
         [](Scene& s) {
             // Light below the top face's plane but above the +x face: the chapter's formula
             // leaks a highlight onto the top face.
             s.light.position = {2.0f, 0.3f, 0.3f};
             s.camera.position = {-2.4f, 2.2f, 1.0f};
             s.camera.target = {0.0f, 0.0f, 0.0f};
             s.phong.specularGuard = false;
             s.phong.shininess = 4.0f;
         }},
        {"translated_wide_fov_no_light_cube",
         [](Scene& s) {
             s.object.translate = {0.9f, 0.3f, 0.8f};
             s.camera.fovDegrees = 60.0f;
             s.showLightCube = false;
         }},
        {"sphere_phong_nonuniform",
         [](Scene& s) {
             sphereClose(s);
             s.object.scale = {0.6f, 1.4f, 1.6f};
             s.object.rotateDegrees = 30.0f;
             s.object.rotateAxis = {1.0f, 1.0f, 0.0f};
         }},
        {"sphere_normal_matrix_off",
         [](Scene& s) {
             sphereClose(s);
             s.object.scale = {0.6f, 1.4f, 1.6f};
             s.object.rotateDegrees = 30.0f;
             s.object.rotateAxis = {1.0f, 1.0f, 0.0f};
             s.useNormalMatrix = false;  // the reference makes the same mistake on purpose
         }},
        {"sphere_gouraud_view",
         [](Scene& s) {
             sphereClose(s);
             s.shading = ShadingModel::Gouraud;
             s.space = LightingSpace::View;
         }},
        {"sphere_blinn_low_shininess",
         [](Scene& s) {
             sphereClose(s);
             s.shading = ShadingModel::Blinn;
             s.phong.shininess = 6.0f;
         }},
        {"sphere_flat",
         [](Scene& s) {
             sphereClose(s);
             s.shading = ShadingModel::Flat;
             s.object.scale = {1.2f, 0.8f, 1.0f};
         }},
        {"over_bright_light",
         [](Scene& s) {
             s.light.color = {3.0f, 2.0f, 0.5f};
             s.phong.ambientStrength = 0.05f;
             s.shading = ShadingModel::Gouraud;
         }},
    };
    return table;
}

Scene sceneNamed(const std::string& name) {
    for (const SceneCase& c : cases()) {
        if (c.name == name) return makeScene(c);
    }
    throw std::invalid_argument("no scene case " + name);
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
                    [](const SurfaceId& id) { return id.object == SurfaceObject::LightCube; });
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
    expectRejected("phong_world", [](Scene& s) { s.phong.ambientStrength = 0.52f; });
}

TEST_F(ReferenceCheckRejects, GouraudAgainstAPhongReference) {
    Scene gouraud = sceneNamed("large_highlight_phong");
    gouraud.shading = ShadingModel::Gouraud;
    expectRejected(gouraud, sceneNamed("large_highlight_phong"));
}

TEST_F(ReferenceCheckRejects, PhongAgainstABlinnReference) {
    expectRejected("large_highlight_phong", [](Scene& s) { s.shading = ShadingModel::Blinn; });
}

TEST_F(ReferenceCheckRejects, TheChaptersFormulaAgainstAGuardedReference) {
    ASSERT_FALSE(sceneNamed("specular_guard_off").phong.specularGuard);
    expectRejected("specular_guard_off", [](Scene& s) { s.phong.specularGuard = true; });
}

TEST_F(ReferenceCheckRejects, AnObjectLitWithoutTheNormalMatrix) {
    // The chapter's warning, made a test: on a non-uniformly scaled sphere, normals transformed
    // by mat3(model) light it visibly wrong, and the check sees it.
    ASSERT_FALSE(sceneNamed("sphere_normal_matrix_off").useNormalMatrix);
    expectRejected("sphere_normal_matrix_off", [](Scene& s) { s.useNormalMatrix = true; });
}

TEST_F(ReferenceCheckRejects, FlatAgainstAPhongReferenceOnTheSphere) {
    expectRejected("sphere_flat", [](Scene& s) { s.shading = ShadingModel::Phong; });
}

TEST_F(ReferenceCheckRejects, TheCubeAgainstASphereReference) {
    Scene cube = sceneNamed("sphere_gouraud_view");
    cube.mesh = MeshKind::Cube;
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
