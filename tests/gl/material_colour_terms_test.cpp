// A material's ambient, diffuse and specular colours (the Materials chapter's Material struct)
// on a real GL driver: every material of the chapter's table matches the CPU reference on the
// cube and the sphere, in both spaces, for Phong, Blinn and Gouraud, under several lights; a
// scene without them draws the Basic Lighting chapter's own shader's image to the bit; each
// term's colour changes its term alone.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/trigonometric.hpp>

#include "gl/gl_fixture.h"
#include "gl/gl_reference.h"
#include "render/learner_program.h"
#include "render/render_image.h"
#include "scene/material_table.h"
#include "scene/scene_flags.h"
#include "support/reference_cases.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

using test::describe;

struct TableCase {
    std::string name;
    std::string mesh;  // "cube" or "sphere"
    LightingSpace space;
    std::string shading;  // a --shading shorthand
};
void PrintTo(const TableCase& c, std::ostream* os) {
    *os << c.name;
}

// The table's 24 materials side by side, a 6 x 4 grid of objects each with its own material;
// a point light with every term (1, 1, 1) (the chapter's exercise), a dim directional light of
// one colour and an attenuated spot light with a coloured diffuse term.
Scene tableScene(const TableCase& c) {
    Scene s = sceneFromArgs(
        {"--size", "360x240", "--camera", "0,0.6,7.2", "--target", "0,0,0", "--shading", c.shading,
         "--space", std::string(kLightingSpaceNames[static_cast<std::size_t>(c.space)]), "--light",
         "point:position=0.5,2,4:ambient=1,1,1:diffuse=1,1,1:specular=1,1,1", "--light",
         "directional:direction=-0.3,-1,-0.5:color=0.25,0.25,0.3", "--light",
         "spot:position=-3,2,3:direction=3,-2,-3:cutoff=20,30:attenuation=1,0.09,"
         "0.032:diffuse=0.2,0.6,1"});
    s.lightCubes = false;
    s.materials.clear();
    s.objects.clear();
    for (std::size_t i = 0; i < kMaterialTable.size(); ++i) {
        s.materials.push_back(withTableMaterial(MaterialSpec{}, kMaterialTable[i]));
        Object o;
        o.mesh = meshSpecOf(c.mesh);
        o.material = static_cast<int>(i);
        const float col = static_cast<float>(i % 6), row = static_cast<float>(i / 6);
        o.translate = {(col - 2.5f) * 1.25f, (1.5f - row) * 1.25f, 0.0f};
        o.rotate = {25.0f, {1.0f, 1.0f, 0.0f}};
        o.scale = glm::vec3(0.55f);
        s.objects.push_back(o);
    }
    return s;
}

class MaterialTable : public test::GlTestWithParam<TableCase> {};

TEST_P(MaterialTable, EveryMaterialMatchesTheReference) {
    const Scene scene = tableScene(GetParam());
    SceneRenderer renderer;
    const auto c = test::expectGlMatchesReference(renderer, scene, "table-" + GetParam().name);
    // All 24 objects are in the image (each is some 500 pixels and more).
    EXPECT_GT(c.object.pixels, 24u * 300u) << describe(c);
}

std::vector<TableCase> tableCases() {
    std::vector<TableCase> out;
    for (const char* mesh : {"cube", "sphere"}) {
        for (const LightingSpace space : {LightingSpace::World, LightingSpace::View}) {
            for (const char* shading : {"phong", "blinn", "gouraud"}) {
                out.push_back(
                    {std::string(mesh) + "_" +
                         std::string(kLightingSpaceNames[static_cast<std::size_t>(space)]) + "_" +
                         shading,
                     mesh, space, shading});
            }
        }
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Cases, MaterialTable, ::testing::ValuesIn(tableCases()),
                         [](const auto& p) { return p.param.name; });

class MaterialColourTerms : public test::GlTest {};

// A scene without a term colour draws with the Basic Lighting chapter's sum, (ambient + diffuse
// + specular) * objectColor: the chapter's own shaders, run as the learner's program at the
// chapter's constants, give the same image to the bit in world and view space. (Gouraud is not
// in this list: its interpolated sum differs from the chapter's by 1/255 here and there, as it
// did before term colours; the table above holds it to the reference.)
TEST_F(MaterialColourTerms, WithoutThemTheChaptersShaderGivesTheSameImageToTheBit) {
    const std::string data = std::string(PHONGLAB_SOURCE_DIR) + "/tests/data/exercises/";
    struct Case {
        const char* name;
        std::vector<std::string> flags;
        const char* vertex;
        const char* fragment;
    };
    const std::vector<Case> cases = {
        {"phong", {}, "phong.vert", "phong.frag"},
        {"view_space", {"--space", "view"}, "view_space.vert", "view_space.frag"},
    };
    SceneRenderer renderer;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        std::vector<std::string> flags = {"--size",           "320x240", "--ambient", "0.1",
                                          "--specular-guard", "off",     "--mesh",    "sphere"};
        flags.insert(flags.end(), c.flags.begin(), c.flags.end());
        const Scene scene = sceneFromArgs(flags);
        const LearnerProgram chapter = LearnerProgram::build({data + c.vertex, data + c.fragment});
        const Image theirs = renderImage(renderer, scene, DrawDescription{}.withProgram(chapter));
        const Image ours = renderImage(renderer, scene);
        const ImageDifference d = compareImages(theirs, ours);
        EXPECT_EQ(d.maxDiff, 0) << "at " << d.worstX << "," << d.worstY;
        // Not a blank pair: the sphere is lit.
        EXPECT_GT(compareImages(ours, Image(320, 240, ours.at(0, 0))).maxDiff, 100);
    }
}

// LearnOpenGL's light struct as the learner's program declares it (Light casters' members
// too): each member is light 0's, set from kLearnerLightMembers. A fragment shader writes the
// members out as colours, and each pixel reads back what the scene holds.
TEST_F(MaterialColourTerms, TheLightStructsMembersAreLightZerosFields) {
    const std::string vertex = R"(#version 330 core
layout (location = 0) in vec3 aPos;
uniform mat4 model, view, projection;
void main() { gl_Position = projection * view * model * vec4(aPos, 1.0); }
)";
    auto fragment = [](const std::string& colour) {
        return "#version 330 core\nout vec4 FragColor;\nstruct Light { vec3 position; vec3 "
               "direction; vec3 ambient; vec3 diffuse; vec3 specular; float constant; float "
               "linear; float quadratic; float cutOff; float outerCutOff; };\nuniform Light "
               "light;\nvoid main() { FragColor = vec4(" +
               colour + ", 1.0); }\n";
    };
    // The material's strengths at 1: a program without material colours gets them in the
    // light's terms (learner_scenes_test holds that), and here the members alone are read.
    const Scene scene = sceneFromArgs(
        {"--size", "64x48", "--camera", "0,0,3", "--target", "0,0,0", "--light-cubes", "off",
         "--ambient", "1", "--diffuse", "1", "--specular", "1", "--light",
         "spot:position=0.25,0.5,0.75:direction=0.5,0.25,-1:attenuation=0.5,0.25,0.75:"
         "cutoff=60,75:ambient=0.2,0.4,0.6:diffuse=0.6,0.4,0.2:specular=0.1,0.9,0.3"});
    struct Case {
        const char* colour;
        glm::vec3 want;
    };
    const float cosInner = std::cos(glm::radians(60.0f)), cosOuter = std::cos(glm::radians(75.0f));
    const std::vector<Case> cases = {
        {"light.position", {0.25f, 0.5f, 0.75f}},
        {"vec3(light.direction.xy, -light.direction.z)", {0.5f, 0.25f, 1.0f}},
        {"light.ambient", {0.2f, 0.4f, 0.6f}},
        {"light.diffuse", {0.6f, 0.4f, 0.2f}},
        {"light.specular", {0.1f, 0.9f, 0.3f}},
        {"vec3(light.constant, light.linear, light.quadratic)", {0.5f, 0.25f, 0.75f}},
        {"vec3(light.cutOff, light.outerCutOff, 0.0)", {cosInner, cosOuter, 0.0f}},
    };
    SceneRenderer renderer;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.colour);
        const LearnerProgram p =
            LearnerProgram::fromSource({"light.vert", "light.frag"}, vertex, fragment(c.colour));
        EXPECT_TRUE(p.warnings().empty()) << p.warnings().front();
        const Image img = renderImage(renderer, scene, DrawDescription{}.withProgram(p));
        const Rgba8 centre = img.at(32, 24);  // on the cube
        const glm::vec3 got = glm::vec3(centre.r, centre.g, centre.b) / 255.0f;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], c.want[k], 0.6f / 255.0f) << k;
    }
}

// Term colours that are what the strengths give (strength times the object colour) draw what
// the strengths draw, within the rounding of a different order of the same sum; the per-term
// path (MATERIAL_TERM_COLOURS) is not the chapter's single product.
TEST_F(MaterialColourTerms, ColoursThatAreTheStrengthsTimesTheColourDrawTheStrengthsImage) {
    SceneRenderer renderer;
    for (const char* base : {"phong_world", "gouraud_view", "sphere_blinn_low_shininess"}) {
        SCOPED_TRACE(base);
        const Scene strengths = test::sceneNamed(base);
        Scene colours = strengths;
        MaterialSpec& m = colours.materials[0];
        m.ambientColor = m.ambient * m.color;
        m.diffuseColor = m.diffuse * m.color;
        m.specularColor = m.specular * m.color;
        const ImageDifference d =
            compareImages(renderImage(renderer, strengths), renderImage(renderer, colours));
        EXPECT_LE(d.maxDiff, 1) << "at " << d.worstX << "," << d.worstY;
    }
}

// Each term's colour changes its own term's view and no other's; its view is that colour's
// channels (a red ambient colour leaves no green or blue in the ambient view).
TEST_F(MaterialColourTerms, EachTermsColourChangesItsTermAlone) {
    SceneRenderer renderer;
    // A broad highlight, so that the specular view has a term to colour.
    const Scene base = test::sceneNamed("sphere_blinn_low_shininess");
    struct Term {
        TermView view;
        std::optional<glm::vec3> MaterialSpec::*colour;
    };
    const Term terms[] = {{TermView::Ambient, &MaterialSpec::ambientColor},
                          {TermView::Diffuse, &MaterialSpec::diffuseColor},
                          {TermView::Specular, &MaterialSpec::specularColor}};
    for (const Term& changed : terms) {
        Scene red = base;
        red.materials[0].*changed.colour = glm::vec3(0.9f, 0.0f, 0.0f);
        for (const Term& shown : terms) {
            SCOPED_TRACE(static_cast<int>(shown.view));
            Scene a = base, b = red;
            a.shading.view = b.shading.view = shown.view;
            const Image before = renderImage(renderer, a), after = renderImage(renderer, b);
            const ImageDifference d = compareImages(before, after);
            if (shown.view != changed.view) {
                // The other terms keep their strength times the colour: the same figures.
                EXPECT_LE(d.maxDiff, 1);
                continue;
            }
            EXPECT_GT(d.maxDiff, 20);
            const ReferenceImage ref = renderReference(b);
            int lit = 0;
            for (int y = 0; y < after.height(); y += 5) {
                for (int x = 0; x < after.width(); x += 5) {
                    const auto k = ref.surfaces[static_cast<std::size_t>(y * after.width() + x)];
                    if (k.kind() != SurfaceKind::Object) continue;
                    EXPECT_EQ(after.at(x, y).g, 0) << x << "," << y;
                    EXPECT_EQ(after.at(x, y).b, 0) << x << "," << y;
                    lit += after.at(x, y).r > 10;
                }
            }
            EXPECT_GT(lit, 50);  // not a blank term
        }
    }
}

// Each classic mistake and each term view on a table material under lights with term colours:
// the reference's image (the mistakes change the terms; the colours multiply them as ever).
TEST_F(MaterialColourTerms, EveryMistakeAndViewMatchesTheReference) {
    SceneRenderer renderer;
    Scene base = sceneFromArgs(
        {"--size", "200x150", "--mesh", "sphere", "--scale", "1.3,0.8,1", "--rotate", "30,1,0,1",
         "--material", "brass", "--light",
         "point:position=1.2,1,2:ambient=0.2,0.2,0.25:diffuse=0.6,0.5,0.4:specular=1,1,1"});
    for (std::size_t k = 1; k < kMistakes.size(); ++k) {
        Scene s = base;
        s.shading.mistake = static_cast<Mistake>(k);
        test::expectGlMatchesReference(renderer, s,
                                       "material-mistake-" + std::string(kMistakes[k].name));
    }
    for (std::size_t v = 1; v < kTermViews.size(); ++v) {
        Scene s = base;
        s.shading.view = static_cast<TermView>(v);
        test::expectGlMatchesReference(renderer, s,
                                       "material-view-" + std::string(kTermViews[v].name));
    }
}

// The table's emerald as the chapter's shader computes it by hand at one pixel: ambient =
// light.ambient * material.ambient, diffuse = light.diffuse * (N.L * material.diffuse),
// specular = light.specular * (spec * material.specular), with every light term 1.
TEST_F(MaterialColourTerms, EmeraldIsTheChaptersSumAtAPixel) {
    // An odd size: the middle pixel's centre is on the camera's axis, so N.L and R.V are 1.
    Scene s = sceneFromArgs({"--size", "65x49", "--camera", "0,0,3", "--target", "0,0,0", "--light",
                             "point:position=0,0,3:ambient=1,1,1:diffuse=1,1,1:specular=1,1,1",
                             "--material", "emerald", "--no-light-cube"});
    SceneRenderer renderer;
    const Image img = renderImage(renderer, s);
    // The cube's front face at the centre, facing the light and the camera head on: N.L = 1 and
    // R.V = 1, so the sum is ambient + diffuse + specular of the table.
    const TableMaterial& e = *findTableMaterial("emerald");
    const glm::vec3 expected = glm::min(e.ambient + e.diffuse + e.specular, glm::vec3(1.0f));
    const Rgba8 p = img.at(32, 24);
    EXPECT_NEAR(p.r, expected.x * 255.0f, 1.0f);
    EXPECT_NEAR(p.g, expected.y * 255.0f, 1.0f);
    EXPECT_NEAR(p.b, expected.z * 255.0f, 1.0f);
}

}  // namespace
}  // namespace phonglab
