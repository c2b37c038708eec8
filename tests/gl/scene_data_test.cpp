// The scene as data on a real GL driver: several lights of every kind and several objects
// against the CPU reference, and the terms in a float target against the C++ terms.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "gl/gl_reference.h"
#include "image/png_io.h"
#include "render/instance_data.h"
#include "render/offscreen_target.h"
#include "render/render_image.h"
#include "scene/scene_flags.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

using test::compareWithReference;
using test::describe;
using test::withinSpine;

// --- Several lights and objects against the CPU reference ----------------------------------------

struct LitCase {
    std::string name;
    std::vector<std::string> flags;
    std::function<void(Scene&)> extra = {};  // what flags cannot say: several objects
};

void PrintTo(const LitCase& c, std::ostream* os) {
    *os << c.name;
}

Scene threeObjects() {
    Scene s = sceneFromArgs({"--size", "320x240", "--camera", "0.5,2.5,6", "--target", "0.5,0,0",
                             "--light", "point:position=0,2,2:attenuation=1,0.09,0.032", "--light",
                             "directional:direction=-0.3,-1,-0.5:color=0.3,0.3,0.4"});
    // By name, so that a new member of MaterialSpec keeps its default here.
    auto material = [](glm::vec3 color, float ambient, float diffuse, float specular,
                       float shininess) {
        MaterialSpec m;
        m.color = color;
        m.ambient = ambient;
        m.diffuse = diffuse;
        m.specular = specular;
        m.shininess = shininess;
        return m;
    };
    s.materials = {MaterialSpec{}, material({0.2f, 0.6f, 0.9f}, 0.2f, 0.8f, 1.0f, 128.0f),
                   material({0.5f, 0.9f, 0.3f}, 0.1f, 1.2f, 0.3f, 8.0f)};
    s.objects = {Object{}, Object{}, Object{}};
    s.objects[0].translate = {-1.5f, 0.0f, 0.0f};
    s.objects[1] = {
        meshSpecOf("sphere"), 1, {0.5f, 0.0f, 0.5f}, {0.0f, {0, 1, 0}}, {1.4f, 1.4f, 1.4f}};
    s.objects[2] = {
        meshSpecOf("cube"), 2, {2.4f, 0.2f, -0.4f}, {35.0f, {1, 1, 0}}, {0.6f, 1.3f, 0.8f}};
    return s;
}

const std::vector<LitCase>& litCases() {
    static const std::vector<LitCase> table = {
        {"three_attenuated_point_lights",
         {"--size", "320x240", "--camera", "0.4,0.9,3.5", "--target", "0,0,0", "--light",
          "point:position=1.2,1,1.5:color=1,0.3,0.3:attenuation=1,0.09,0.032", "--light",
          "point:position=-1.5,0.5,1.5:color=0.3,1,0.4:attenuation=1,0.35,0.44", "--light",
          "point:position=0,-1.5,1.2:color=0.3,0.4,1:attenuation=1,0.7,1.8"}},
        {"two_point_lights_view_space",
         {"--size", "320x240", "--camera", "2.5,1.5,3", "--target", "0,0,0", "--space", "view",
          "--light", "point:position=1.5,1,1:color=1,0.8,0.5", "--light",
          "point:position=-1,2,0.5:color=0.2,0.3,1:attenuation=1,0.09,0.032"}},
        {"directional_light",
         {"--size", "320x240", "--camera", "2.5,1.8,3", "--target", "0,0,0", "--light",
          "directional:direction=-0.2,-1,-0.3:color=0.9,0.9,0.8"}},
        {"spot_edge_across_the_front_face",
         {"--size", "320x240", "--camera", "0.3,0.4,3.2", "--target", "0,0,0", "--ambient", "0.1",
          "--light", "spot:position=0.3,0.2,2.5:direction=-0.1,-0.05,-1:cutoff=6,14"}},
        {"spot_blinn_view_space",
         {"--size", "320x240", "--camera", "1.5,1,3", "--target", "0,0,0", "--ambient", "0.1",
          "--shading", "blinn", "--space", "view", "--light",
          "spot:position=0.5,0.5,2.5:direction=-0.2,-0.2,-1:cutoff=8,16:attenuation=1,0.09,0.032"}},
        {"gouraud_with_blinn_sphere",
         {"--size", "320x240", "--camera", "1.5,0.9,1.6", "--target", "0,0,0", "--mesh", "sphere",
          "--evaluate", "vertex", "--specular-model", "blinn", "--shininess", "6", "--light-pos",
          "0.3,0.7,1.1"}},
        {"gouraud_three_lights",
         {"--size", "320x240", "--camera", "0.4,0.9,3.5", "--target", "0,0,0", "--shading",
          "gouraud", "--light", "point:position=1.2,1,1.5:color=1,0.3,0.3", "--light",
          "directional:direction=0,-1,-1:color=0.3,0.3,0.3", "--light",
          "spot:position=0,0,3:direction=0,0,-1:cutoff=10,30"}},
        {"face_normals_vertex_evaluation_sphere",
         {"--size", "320x240", "--camera", "1.5,0.9,1.6", "--target", "0,0,0", "--mesh", "sphere",
          "--evaluate", "vertex", "--shading-normals", "face"}},
        {"guard_per_light",
         // Light 0 below the top face's plane (its highlight would leak there), light 1 above.
         {"--size", "320x240", "--camera", "-2.4,2.2,1", "--target", "0,0,0", "--shininess", "4",
          "--specular-guard", "off", "--light", "point:position=2,0.3,0.3", "--light",
          "point:position=-0.5,2,1.5:color=0.4,0.4,1"}},
        {"three_objects_three_materials", {}, [](Scene& s) { s = threeObjects(); }},
        {"eight_lights",
         {"--size",    "320x240",
          "--camera",  "0.4,0.9,3.5",
          "--target",  "0,0,0",
          "--ambient", "0.05",
          "--light",   "point:position=1,1,1.5:color=0.3,0.1,0.1",
          "--light",   "point:position=-1,1,1.5:color=0.1,0.3,0.1",
          "--light",   "point:position=1,-1,1.5:color=0.1,0.1,0.3",
          "--light",   "point:position=-1,-1,1.5:color=0.2,0.2,0.1",
          "--light",   "directional:direction=0,0,-1:color=0.1,0.1,0.1",
          "--light",   "directional:direction=-1,0,0:color=0.1,0.05,0",
          "--light",   "spot:position=0,0,2:direction=0,0,-1:cutoff=5,10:color=0.3,0.3,0.3",
          "--light",   "spot:position=2,0,0:direction=-1,0,0:cutoff=10,20:color=0.2,0.2,0.2"}},
    };
    return table;
}

Scene litScene(const LitCase& c) {
    Scene s = sceneFromArgs(c.flags);
    if (c.extra) c.extra(s);
    return s;
}

class SeveralLights : public test::GlTestWithParam<LitCase> {};

TEST_P(SeveralLights, InteriorPixelsMatchTheCpuReference) {
    SceneRenderer renderer;
    const auto c =
        test::expectGlMatchesReference(renderer, litScene(GetParam()), "lights-" + GetParam().name);
    EXPECT_GT(c.object.pixels, 3000u) << describe(c);
    EXPECT_GT(c.background.pixels, 10000u) << describe(c);
}

INSTANTIATE_TEST_SUITE_P(Scenes, SeveralLights, ::testing::ValuesIn(litCases()),
                         [](const auto& p) { return p.param.name; });

const LitCase& litCase(const std::string& name) {
    for (const LitCase& c : litCases()) {
        if (c.name == name) return c;
    }
    throw std::invalid_argument(name);
}

class SceneDataChecks : public test::GlTest {};

TEST_F(SceneDataChecks, TheSpotsSoftEdgeCrossesTheCubeInsideEdgeAndOutside) {
    const Scene scene = litScene(litCase("spot_edge_across_the_front_face"));
    const ReferenceRenderer ref(scene);
    int inside = 0, edge = 0, outside = 0;
    for (int y = 0; y < scene.height; y += 2) {
        for (int x = 0; x < scene.width; x += 2) {
            const auto hit = ref.trace(x, y);
            if (!hit || hit->surface.kind() != SurfaceKind::Object) continue;
            const float s = ref.termsAt(*hit)[0].spotIntensity;
            if (s >= 1.0f)
                ++inside;
            else if (s <= 0.0f)
                ++outside;
            else
                ++edge;
        }
    }
    EXPECT_GT(inside, 100);
    EXPECT_GT(edge, 100);
    EXPECT_GT(outside, 100);
}

TEST_F(SceneDataChecks, EachShorthandIsExactlyItsAxes) {
    SceneRenderer renderer;
    for (const ShadingShorthand& h : kShadingShorthands) {
        const std::vector<std::string> base = {"--size",   "160x120",     "--mesh",   "sphere",
                                               "--camera", "1.5,0.9,1.6", "--target", "0,0,0"};
        std::vector<std::string> a = base, b = base;
        a.insert(a.end(), {"--shading", std::string(h.name)});
        b.insert(b.end(),
                 {"--evaluate", std::string(kEvaluateNames[static_cast<std::size_t>(h.evaluate)]),
                  "--specular-model",
                  std::string(kSpecularModelNames[static_cast<std::size_t>(h.specular)]),
                  "--shading-normals",
                  std::string(kNormalSourceNames[static_cast<std::size_t>(h.normals)])});
        const auto d = compareImages(renderImage(renderer, sceneFromArgs(a)),
                                     renderImage(renderer, sceneFromArgs(b)));
        EXPECT_EQ(d.maxDiff, 0) << h.name;
    }
}

TEST_F(SceneDataChecks, TheReferenceRejectsAWrongAttenuationAndAMissingLight) {
    SceneRenderer renderer;
    const Scene drawn = litScene(litCase("three_attenuated_point_lights"));
    const Image actual = renderImage(renderer, drawn);
    Scene wrong = drawn;
    wrong.lights[0].attenuation = {1.0f, 0.14f, 0.07f};
    EXPECT_FALSE(withinSpine(compareWithReference(actual, renderReference(wrong))));
    Scene fewer = drawn;
    fewer.lights.pop_back();
    EXPECT_FALSE(withinSpine(compareWithReference(actual, renderReference(fewer))));
    Scene guarded = litScene(litCase("guard_per_light"));
    const Image leak = renderImage(renderer, guarded);
    guarded.shading.specularGuard = true;
    EXPECT_FALSE(withinSpine(compareWithReference(leak, renderReference(guarded))));
}

TEST_F(SceneDataChecks, ObjectsAreToldApartInTheSurfaceIds) {
    const Scene scene = threeObjects();
    const ReferenceImage ref = renderReference(scene);
    std::set<std::uint32_t> objects;
    for (const SurfaceId id : ref.surfaces) {
        if (id.kind() == SurfaceKind::Object) objects.insert(id.index());
    }
    EXPECT_EQ(objects, (std::set<std::uint32_t>{0, 1, 2}));
}

// --- The terms in a float target --------------------------------------------------------------

// |gl - cpu| relative to the value's size, a vector's by its length; values near zero are
// compared against 1e-2 so that a term that is 0 on the CPU may be 1e-7 on the GPU.
double relativeError(const glm::vec3& gl, const glm::vec3& cpu, bool vector) {
    if (vector) return glm::length(gl - cpu) / std::max(1e-2f, glm::length(cpu));
    return std::abs(gl.x - cpu.x) / std::max(1e-2f, std::abs(cpu.x));
}

TEST_F(SceneDataChecks, EveryTermOfEveryLightMatchesTheCppTermsInAFloatTarget) {
    Scene scene = sceneFromArgs(
        {"--size", "128x96", "--camera", "1.2,0.9,2.6", "--target", "0,0,0", "--shininess", "16",
         "--light", "point:position=1.2,1,1.5:color=1,0.5,0.3:attenuation=1,0.09,0.032", "--light",
         "directional:direction=-0.2,-1,-0.3:color=0.4,0.4,0.5", "--light",
         "spot:position=0.3,0.3,2.5:direction=-0.1,-0.1,-1:cutoff=8,20:ambient=0.1,0.2,0.3:"
         "specular=1,0.6,0.2"});
    // The spot's terms have colours of their own: its contribution is their sum.
    scene.lightCubes = false;
    const ReferenceRenderer ref(scene);
    // Interior object pixels, a few hundred of them.
    const ReferenceImage image = ref.render();
    const auto mask = test::interiorMask(image, SurfaceKind::Object);
    std::vector<std::pair<int, int>> samples;
    for (int y = 0; y < scene.height; y += 2) {
        for (int x = 0; x < scene.width; x += 2) {
            if (mask[static_cast<std::size_t>(y) * scene.width + x]) samples.emplace_back(x, y);
        }
    }
    ASSERT_GT(samples.size(), 150u);

    OffscreenTarget target(scene.width, scene.height, TargetFormat::Rgba32F);
    double worst = 0.0;
    std::string worstWhere;
    SceneRenderer renderer;  // one renderer: the term output picks the program
    for (int light = 0; light < 3; ++light) {
        for (std::size_t k = 0; k < kTermNames.size(); ++k) {
            const Term term = static_cast<Term>(k);
            target.bind();
            renderer.draw(scene, DrawDescription{}.withTerm({term, light}));
            const std::vector<float> gl = target.readbackFloats();
            const bool vector = k <= static_cast<std::size_t>(Term::H) ||
                                k >= static_cast<std::size_t>(Term::Ambient);
            for (const auto& [x, y] : samples) {
                const auto hit = ref.trace(x, y);
                ASSERT_TRUE(hit);
                const LightTerms t = ref.termsAt(*hit)[static_cast<std::size_t>(light)];
                const LightSource& l = ref.frame().lights[static_cast<std::size_t>(light)];
                const glm::vec3 cpu = termValue(t, l.color, l.termColours, term);
                const std::size_t i = (static_cast<std::size_t>(y) * scene.width + x) * 4;
                const glm::vec3 g(gl[i], gl[i + 1], gl[i + 2]);
                const double e = relativeError(g, cpu, vector);
                if (e > worst) {
                    worst = e;
                    worstWhere = "light " + std::to_string(light) + " " +
                                 std::string(kTermNames[k]) + " at " + std::to_string(x) + "," +
                                 std::to_string(y);
                }
            }
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    RecordProperty("worst_relative_error", std::to_string(worst));
    EXPECT_LE(worst, 1e-4) << worstWhere;
}

}  // namespace
}  // namespace phonglab
