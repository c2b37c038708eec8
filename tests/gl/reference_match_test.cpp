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
    // The view these cases were made for: the chapter's, the default before it changed.
    s.camera.position = {3.4f, 1.8f, 3.2f};
    s.camera.target = {0.3f, 0.3f, 0.5f};
    c.setup(s);
    return s;
}

std::function<void(Scene&)> model(ShadingModel m, LightingSpace sp) {
    return [m, sp](Scene& s) {
        test::useShading(s, m);
        s.shading.space = sp;
    };
}

// The sphere is smaller than the cube: come closer so that it fills a good part of the view.
void sphereClose(Scene& s) {
    s.objects[0].mesh = meshSpecOf("sphere");
    s.camera.position = {1.5f, 0.9f, 1.6f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.lights[0].position = {0.3f, 0.7f, 1.1f};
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
             s.objects[0].scale = {0.6f, 1.4f, 1.6f};
             s.objects[0].rotate.degrees = 30.0f;
             s.objects[0].rotate.axis = {1.0f, 0.3f, 0.5f};
         }},
        {"nonuniform_rotated_gouraud_view",
         [](Scene& s) {
             s.objects[0].scale = {0.6f, 1.4f, 1.6f};
             s.objects[0].rotate.degrees = -50.0f;
             s.objects[0].rotate.axis = {0.0f, 1.0f, 0.2f};
             test::useShading(s, "gouraud");
             s.shading.space = LightingSpace::View;
         }},
        {"large_highlight_phong",
         [](Scene& s) {
             // Light close in front of the +z face and low shininess: a highlight most of a face.
             s.camera.position = {0.4f, 0.9f, 3.0f};
             s.camera.target = {0.0f, 0.0f, 0.0f};
             s.lights[0].position = {0.2f, 0.5f, 1.3f};
             s.materials[0].shininess = 4.0f;
             s.materials[0].specular = 1.0f;
             s.materials[0].color = {0.5f, 0.3f, 0.2f};
         }},
        {"large_highlight_blinn_view",
         [](Scene& s) {
             s.camera.position = {0.4f, 0.9f, 3.0f};
             s.camera.target = {0.0f, 0.0f, 0.0f};
             s.lights[0].position = {0.2f, 0.5f, 1.3f};
             s.materials[0].shininess = 6.0f;
             s.materials[0].color = {0.4f, 0.4f, 0.3f};
             test::useShading(s, "blinn");
             s.shading.space = LightingSpace::View;
         }},
        {"grazing_light",
         [](Scene& s) {
             // Just above the top face's plane: N.L near 0 across the top.
             s.lights[0].position = {3.0f, 0.56f, 0.2f};
             s.materials[0].ambient = 0.1f;
         }},
        {"colours_and_strengths",
         [](Scene& s) {
             s.materials[0].color = {0.2f, 0.6f, 0.9f};
             s.lights[0].color = {1.0f, 0.8f, 0.6f};
             s.background = {0.3f, 0.25f, 0.2f};
             s.materials[0].ambient = 0.2f;
             s.materials[0].diffuse = 0.7f;
             s.materials[0].specular = 1.0f;
             s.materials[0].shininess = 128.0f;
         }},
        {"animated_light_blinn",
         [](Scene& s) {
             s.time = 2.0;
             test::useShading(s, "blinn");
         }},
        {"specular_guard_off",
         [](Scene& s) {
             // Light below the top face's plane but above the +x face: the chapter's formula
             // leaks a highlight onto the top face.
             s.lights[0].position = {2.0f, 0.3f, 0.3f};
             s.camera.position = {-2.4f, 2.2f, 1.0f};
             s.camera.target = {0.0f, 0.0f, 0.0f};
             s.shading.specularGuard = false;
             s.materials[0].shininess = 4.0f;
         }},
        {"translated_wide_fov_no_light_cube",
         [](Scene& s) {
             s.objects[0].translate = {0.9f, 0.3f, 0.8f};
             s.camera.fovDegrees = 60.0f;
             s.lightCubes = false;
         }},
        {"sphere_phong_nonuniform",
         [](Scene& s) {
             sphereClose(s);
             s.objects[0].scale = {0.6f, 1.4f, 1.6f};
             s.objects[0].rotate.degrees = 30.0f;
             s.objects[0].rotate.axis = {1.0f, 1.0f, 0.0f};
         }},
        {"sphere_normal_matrix_off",
         [](Scene& s) {
             sphereClose(s);
             s.objects[0].scale = {0.6f, 1.4f, 1.6f};
             s.objects[0].rotate.degrees = 30.0f;
             s.objects[0].rotate.axis = {1.0f, 1.0f, 0.0f};
             s.shading.normalMatrix = false;  // the reference makes the same mistake on purpose
         }},
        {"sphere_gouraud_view",
         [](Scene& s) {
             sphereClose(s);
             test::useShading(s, "gouraud");
             s.shading.space = LightingSpace::View;
         }},
        {"sphere_blinn_low_shininess",
         [](Scene& s) {
             sphereClose(s);
             test::useShading(s, "blinn");
             s.materials[0].shininess = 6.0f;
         }},
        {"sphere_flat",
         [](Scene& s) {
             sphereClose(s);
             test::useShading(s, "flat");
             s.objects[0].scale = {1.2f, 0.8f, 1.0f};
         }},
        {"over_bright_light",
         [](Scene& s) {
             s.lights[0].color = {3.0f, 2.0f, 0.5f};
             s.materials[0].ambient = 0.05f;
             test::useShading(s, "gouraud");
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
