// Object programs keyed by PipelineKey: what the key says of the lights, that every field of the
// key makes a program of its own, and that one renderer going from scene to scene draws each
// as a fresh one does.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl/gl_fixture.h"
#include "render/pipeline_key.h"
#include "render/render_image.h"
#include "render/scene_renderer.h"
#include "scene/scene_flags.h"
#include "support/reference_check.h"

namespace phonglab {
namespace {

// --- Programs keyed by the lights' shapes --------------------------------------------------

LightingFrame frameWithLights(const std::vector<std::string>& lightFlags) {
    std::vector<std::string> args;
    for (const std::string& l : lightFlags) {
        args.push_back("--light");
        args.push_back(l);
    }
    return lightingFrame(sceneFromArgs(args));
}

TEST(PipelineKeys, SayEachLightsKindAndWhetherItIsAttenuated) {
    const LightingFrame f = frameWithLights(
        {"point", "point:attenuation=1,0.09,0.032", "directional", "spot:attenuation=2,0,0"});
    const PipelineKey key = pipelineKey(Shading{}, f, std::nullopt);
    ASSERT_EQ(key.lightCount, 4);
    EXPECT_EQ(key.lights[0], (LightShape{LightKind::Point, false}));
    EXPECT_EQ(key.lights[1], (LightShape{LightKind::Point, true}));
    EXPECT_EQ(key.lights[2], (LightShape{LightKind::Directional, false}));
    // A constant term other than 1 is an attenuation too: it dims the light.
    EXPECT_EQ(key.lights[3], (LightShape{LightKind::Spot, true}));
    const std::vector<std::string> d = shaderDefines(key);
    EXPECT_NE(std::find(d.begin(), d.end(), "LIGHT_KINDS 0, 0, 1, 2"), d.end());
    EXPECT_NE(std::find(d.begin(), d.end(), "LIGHT_ATTENUATED false, true, false, true"), d.end());
}

TEST(PipelineKeys, DifferWhereTheProgramMustDiffer) {
    const PipelineKey one = pipelineKey(Shading{}, frameWithLights({"point"}), std::nullopt);
    EXPECT_NE(one, pipelineKey(Shading{}, frameWithLights({"point", "point"}), std::nullopt));
    EXPECT_NE(one, pipelineKey(Shading{}, frameWithLights({"spot"}), std::nullopt));
    EXPECT_NE(one,
              pipelineKey(Shading{}, frameWithLights({"point:attenuation=1,0,0.1"}), std::nullopt));
    // Where a point light is or what colour it has is a uniform's business, not the key's.
    EXPECT_EQ(one, pipelineKey(Shading{}, frameWithLights({"point:position=3,2,1:color=1,0,0"}),
                               std::nullopt));
    Shading blinn;
    blinn.specular = SpecularModel::Blinn;
    EXPECT_NE(one, pipelineKey(blinn, lightingFrame(sceneFromArgs({"--shading", "blinn"})),
                               std::nullopt));
}

class ProgramCache : public test::GlTest {};

// Each field of the key, changed alone, makes a different key (under == and under <, which
// the program map uses) and a program of its own: a field missing from the comparison would make
// two variants share one program.
TEST_F(ProgramCache, EachFieldOfTheKeyMakesAProgramOfItsOwn) {
    const PipelineKey base = pipelineKey(Shading{}, frameWithLights({"point"}), std::nullopt);
    std::vector<std::pair<std::string, PipelineKey>> changed;
    auto add = [&](const std::string& name, auto change) {
        PipelineKey k = base;
        change(k);
        changed.emplace_back(name, k);
    };
    add("evaluate", [](PipelineKey& k) { k.evaluate = Evaluate::Vertex; });
    add("normals", [](PipelineKey& k) { k.normals = NormalSource::Face; });
    add("space", [](PipelineKey& k) { k.space = LightingSpace::View; });
    add("model", [](PipelineKey& k) { k.model = LightingModel::Custom; });
    add("rules", [](PipelineKey& k) { k.rules.blinn = true; });
    add("view", [](PipelineKey& k) { k.view = TermView::Diffuse; });
    add("lightCount", [](PipelineKey& k) { k.lightCount = 2; });
    add("lights", [](PipelineKey& k) { k.lights[0].attenuated = true; });
    add("term", [](PipelineKey& k) { k.term = TermOutput{Term::Diffuse, 0}; });
    add("ledger", [](PipelineKey& k) { k.ledger = true; });
    add("naive", [](PipelineKey& k) { k.naive = true; });
    add("wireframe", [](PipelineKey& k) { k.wireframe = true; });
    add("gamma", [](PipelineKey& k) { k.gamma = Gamma::Srgb; });
    add("materialTermColours", [](PipelineKey& k) { k.materialTermColours = true; });
    add("maps", [](PipelineKey& k) { k.maps = mapBit(MapSlot::Specular); });
    // One change a field: fields() has fifteen, and a new one fails to compile until listed.
    ASSERT_EQ(changed.size(), std::tuple_size_v<decltype(base.fields())>);
    SceneRenderer renderer;
    const GLuint baseProgram = renderer.objectProgram(base).id();
    std::set<GLuint> programs{baseProgram};
    for (const auto& [name, key] : changed) {
        EXPECT_NE(key, base) << name;
        EXPECT_TRUE(key < base || base < key) << name << ": the map would take it for the base";
        const GLuint id = renderer.objectProgram(key).id();
        EXPECT_TRUE(programs.insert(id).second) << name << " shares a program";
    }
    EXPECT_EQ(renderer.programCount(), changed.size() + 1);
}

// One renderer going from scene to scene picks the program of each one's lights: every image is
// the one a fresh renderer makes of that scene, to the bit.
TEST_F(ProgramCache, GivesEachSceneTheImageAFreshRendererGives) {
    const std::vector<std::vector<std::string>> scenes = {
        {},
        {"--light", "point:attenuation=1,0.09,0.032"},
        {"--light", "point:color=1,0.2,0.2", "--light", "directional:color=0.2,0.2,1", "--light",
         "spot:position=0,0,3:direction=0,0,-1"},
        {"--shading", "blinn"},
        {}};
    SceneRenderer shared;
    std::optional<Image> previous;
    for (std::vector<std::string> flags : scenes) {
        std::string said;
        for (const std::string& f : flags) said.append(f).append(" ");
        flags.insert(flags.end(), {"--size", "160x120"});
        const Scene scene = sceneFromArgs(flags);
        const Image mine = renderImage(shared, scene);
        SceneRenderer fresh;
        const Image expected = renderImage(fresh, scene);
        const ImageDifference d = compareImages(mine, expected);
        EXPECT_EQ(d.maxDiff, 0) << said << "; images in "
                                << test::writeArtifacts("program-cache", mine, expected);
        // Each scene changes the image, so a stale program would show.
        if (previous) {
            EXPECT_GT(compareImages(mine, *previous).maxDiff, 8) << said;
        }
        previous = mine;
    }
}

}  // namespace
}  // namespace phonglab
