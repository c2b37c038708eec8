// Live shaders and the custom lighting function: a saved edit rebuilds what uses the file, a
// broken one keeps the last good image and says where it broke, nothing leaks over many reloads,
// and a custom function equal to the chapter's draws the chapter's image exactly.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "gl/shader_program.h"
#include "gl_fixture.h"
#include "reference/pixel_ledger.h"
#include "render/embedded_shaders.h"
#include "render/gpu_ledger.h"
#include "render/render_image.h"
#include "render/scene_renderer.h"
#include "support/reference_check.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;

// The built-in shaders, copied as `phonglab shaders --export` does.
fs::path exportedShaders(const std::string& name) {
    const fs::path dir = test::freshTestFolder("live-" + name);
    for (const EmbeddedShader& s : embeddedShaders()) std::ofstream(dir / s.name) << s.text;
    return dir;
}

std::string builtIn(const std::string& name) {
    for (const EmbeddedShader& s : embeddedShaders()) {
        if (s.name == name) return std::string(s.text);
    }
    throw std::invalid_argument(name);
}

// lighting.glsl with its line `from` replaced by `to` (which must be there).
void editLighting(const fs::path& dir, const std::string& from, const std::string& to) {
    std::string text = builtIn("lighting.glsl");
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(dir / "lighting.glsl") << text;
}

const std::string kContribution =
    "return (t.ambientFactor + t.diffuseFactor + t.specularFactor) * (t.attenuation * lightColor);";
const std::string kHalfSpecular =
    "return (t.ambientFactor + t.diffuseFactor + 0.5 * t.specularFactor) * (t.attenuation * "
    "lightColor);";
const std::string kBroken = "return (t.ambientFactor + t.diffuseFactor) oops;";

Scene small() {
    Scene s;
    s.width = 160;
    s.height = 120;
    return s;
}

// GL names of each kind alive now: what the driver says exists, not what phonglab thinks.
std::size_t liveGlObjects() {
    std::size_t n = 0;
    for (GLuint id = 1; id < 20000; ++id) {
        n += (glIsProgram(id) || glIsShader(id) ? 1 : 0) + (glIsBuffer(id) ? 1 : 0) +
             (glIsVertexArray(id) ? 1 : 0) + (glIsTexture(id) ? 1 : 0) +
             (glIsFramebuffer(id) ? 1 : 0) + (glIsRenderbuffer(id) ? 1 : 0);
    }
    return n;
}

class LiveShaders : public test::GlTest {};

TEST_F(LiveShaders, ASavedEditIsDrawnAfterTheReload) {
    const fs::path dir = exportedShaders("edit");
    SceneRenderer renderer{ShaderLibrary(dir)};
    const Image before = renderImage(renderer, small());
    editLighting(dir, kContribution, kHalfSpecular);
    EXPECT_EQ(renderImage(renderer, small()), before) << "nothing changes until the reload";
    EXPECT_GT(renderer.reloadShaders({"lighting.glsl"}), 0u);
    EXPECT_EQ(renderer.shaderErrors(), "");
    const Image after = renderImage(renderer, small());
    const ImageDifference d = compareImages(before, after);
    EXPECT_GT(d.maxDiff, 10) << "the highlight is half as strong";
    // And it is what a renderer built from the edited files draws from the start.
    SceneRenderer fresh{ShaderLibrary(dir)};
    EXPECT_EQ(renderImage(fresh, small()), after);
}

TEST_F(LiveShaders, ABrokenEditKeepsTheLastGoodImageAndSaysWhereUntilTheFix) {
    const fs::path dir = exportedShaders("broken");
    SceneRenderer renderer{ShaderLibrary(dir)};
    Scene gouraud = small();
    gouraud.shading.evaluate = Evaluate::Vertex;
    const Image good = renderImage(renderer, small());
    const Image goodGouraud = renderImage(renderer, gouraud);

    editLighting(dir, kContribution, kBroken);
    renderer.reloadShaders({"lighting.glsl"});
    const std::string errors = renderer.shaderErrors();
    // file:line:column, then the line itself.
    std::istringstream text(builtIn("lighting.glsl"));
    int line = 0;
    for (std::string l; std::getline(text, l);) {
        ++line;
        if (l.find(kContribution) != std::string::npos) break;
    }
    EXPECT_NE(errors.find("lighting.glsl:" + std::to_string(line) + ":"), std::string::npos)
        << errors;
    EXPECT_NE(errors.find("  |     " + kBroken), std::string::npos) << errors;
    EXPECT_EQ(renderImage(renderer, small()), good);
    EXPECT_EQ(renderImage(renderer, gouraud), goodGouraud) << "a variant built before, kept too";
    // A variant never built before has no last good build: its error is the caller's.
    Scene mistaken = small();
    mistaken.shading.mistake = Mistake::NoClamp;
    EXPECT_THROW((void)renderImage(renderer, mistaken), gl::ShaderCompileError);

    editLighting(dir, kContribution, kHalfSpecular);
    renderer.reloadShaders({"lighting.glsl"});
    EXPECT_EQ(renderer.shaderErrors(), "");
    EXPECT_NE(renderImage(renderer, small()), good);
    SceneRenderer fresh{ShaderLibrary(dir)};
    EXPECT_EQ(renderImage(renderer, gouraud), renderImage(fresh, gouraud));
}

// A draw that throws mid-ledger (its variant does not build) leaves the renderer as it was: the
// next ordinary draw is exactly the ordinary image. The ledger used to set the renderer's options
// and restore them after its passes; a throw skipped the restore, and the lab went on drawing
// one pixel of a ledger page from then on.
TEST_F(LiveShaders, ALedgerThatThrowsLeavesTheNextDrawTheOrdinaryImage) {
    const fs::path dir = exportedShaders("ledger-throws");
    std::string frag = builtIn("object.frag");
    const std::string from =
        "    // The figures src/render/gpu_ledger.cpp reads back, in its order.\n";
    const auto at = frag.find(from);
    ASSERT_NE(at, std::string::npos);
    frag.insert(at + from.size(), "    oops;\n");  // only the LEDGER variant reads it
    std::ofstream(dir / "object.frag") << frag;
    SceneRenderer renderer{ShaderLibrary(dir)};
    const Scene scene = small();
    const Image ordinary = renderImage(renderer, scene);
    const PixelLedger cpu = referenceLedger(scene, 46, 84);  // the cube's front face
    ASSERT_EQ(cpu.hit, SurfaceKind::Object);
    EXPECT_THROW((void)gpuLedger(renderer, scene, 46, 84, cpu), gl::ShaderCompileError);
    EXPECT_EQ(renderImage(renderer, scene), ordinary);
}

TEST_F(LiveShaders, AFileNoProgramReadsChangesNothingButWhileBrokenAnyChangeIsTried) {
    const fs::path dir = exportedShaders("unused");
    SceneRenderer renderer{ShaderLibrary(dir)};
    const Image good = renderImage(renderer, small());
    EXPECT_EQ(renderer.reloadShaders({".lighting.glsl.swp", "notes.txt"}), 0u);
    EXPECT_EQ(renderer.shaderErrors(), "");
    editLighting(dir, kContribution, kBroken);
    renderer.reloadShaders({"lighting.glsl"});
    const std::string errors = renderer.shaderErrors();
    ASSERT_FALSE(errors.empty());
    // While something is broken, a change of any file may be the fix: tried, and the same
    // errors again when it was not.
    EXPECT_GT(renderer.reloadShaders({"notes.txt"}), 0u);
    EXPECT_EQ(renderer.shaderErrors(), errors);
    EXPECT_EQ(renderImage(renderer, small()), good);
}

TEST_F(LiveShaders, AFileIsKnownHoweverItsPathIsWritten) {
    const fs::path dir = exportedShaders("names");
    const fs::path cwd = fs::current_path();
    fs::current_path(dir.parent_path());
    const std::string folder = dir.filename().string();
    for (const std::string& spelling : {folder, folder + "/", "./" + folder, dir.string()}) {
        const ShaderLibrary library{fs::path(spelling)};
        EXPECT_EQ(library.nameOf(dir / "lighting.glsl"), "lighting.glsl") << spelling;
        EXPECT_EQ(library.nameOf(fs::path(folder) / "lighting.glsl"), "lighting.glsl") << spelling;
        EXPECT_EQ(library.nameOf(dir.parent_path() / "lighting.glsl"), std::nullopt) << spelling;
    }
    // A custom file given relative, reported by a watcher of its folder made absolute.
    ShaderLibrary custom;
    custom.setFile("custom_light.glsl", fs::path(folder) / "custom_light.glsl");
    EXPECT_EQ(custom.nameOf(dir / "custom_light.glsl"),
              (fs::path(folder) / "custom_light.glsl").string());
    EXPECT_EQ(custom.nameOf(dir / "lighting.glsl"), std::nullopt);
    // The folder "." itself.
    fs::current_path(dir);
    EXPECT_EQ(ShaderLibrary(fs::path(".")).nameOf(dir / "object.frag"), "object.frag");
    fs::current_path(cwd);
}

TEST_F(LiveShaders, AnIncludeOfAFileNotThereYetIsRetriedWhenItIsMade) {
    const fs::path dir = exportedShaders("include");
    SceneRenderer renderer{ShaderLibrary(dir)};
    const Image good = renderImage(renderer, small());
    std::string text = builtIn("lighting.glsl");
    text.replace(text.find(kContribution), kContribution.size(),
                 "return halfSpecular(t) * (t.attenuation * lightColor);");
    const auto at = text.find("vec3 lightContribution");
    text.insert(at, "#include \"extra.glsl\"\n");
    std::ofstream(dir / "lighting.glsl") << text;
    renderer.reloadShaders({"lighting.glsl"});
    EXPECT_NE(renderer.shaderErrors().find("extra.glsl"), std::string::npos)
        << renderer.shaderErrors();
    EXPECT_EQ(renderImage(renderer, small()), good);
    // A variant never built: an error, and not compiled again on every draw.
    Scene mistaken = small();
    mistaken.shading.mistake = Mistake::NoClamp;
    EXPECT_THROW((void)renderImage(renderer, mistaken), gl::ShaderCompileError);
    const std::size_t programs = renderer.programCount();
    EXPECT_THROW((void)renderImage(renderer, mistaken), gl::ShaderCompileError);
    EXPECT_EQ(renderer.programCount(), programs);

    // The file appears: no program read it before, but it may be the fix, so it is tried.
    std::ofstream(dir / "extra.glsl")
        << "float halfSpecular(LightTerms t) {\n"
           "    return t.ambientFactor + t.diffuseFactor + 0.5 * t.specularFactor;\n"
           "}\n";
    EXPECT_GT(renderer.reloadShaders({"extra.glsl"}), 0u);
    EXPECT_EQ(renderer.shaderErrors(), "");
    EXPECT_NE(renderImage(renderer, small()), good);
    EXPECT_NO_THROW((void)renderImage(renderer, mistaken));
    EXPECT_TRUE(renderer.usesShaderFile("extra.glsl"));
}

TEST_F(LiveShaders, TwoHundredReloadsLeakNoGlObject) {
    const fs::path dir = exportedShaders("leak");
    SceneRenderer renderer{ShaderLibrary(dir)};
    Scene scene = small();
    scene.lightPath = true;  // the line program too
    renderer.compileAll(scene);
    (void)renderImage(renderer, scene);
    std::size_t after10 = 0, programs10 = 0;
    for (int i = 1; i <= 200; ++i) {
        // Good and broken saves in turn, of the file every program includes.
        if (i % 2 == 0) {
            editLighting(dir, kContribution, i % 4 == 0 ? kHalfSpecular : kContribution);
        } else {
            editLighting(dir, kContribution, kBroken);
        }
        renderer.reloadShaders({"lighting.glsl", "blocks.glsl"});
        (void)renderImage(renderer, scene);
        if (i == 10) {
            after10 = liveGlObjects();
            programs10 = renderer.programCount();
        }
    }
    EXPECT_GT(after10, 10u);
    EXPECT_EQ(liveGlObjects(), after10);
    EXPECT_EQ(renderer.programCount(), programs10);
}

// The custom function: lightTerms' inputs, what the light adds before the surface colour.
const char* kChapterAsCustom = R"(// The chapter's model, written out by hand.
vec3 customLight(LightSource light, Material m, vec3 fragPos, vec3 normal, vec3 viewPos,
                 ShadingRules rules) {
    LightTerms t = lightTerms(light, m, fragPos, normal, viewPos, rules);
    return (t.ambientFactor + t.diffuseFactor + t.specularFactor) * (t.attenuation * light.color);
}
)";

const char* kToon = R"(// Two bands of diffuse light and a hard highlight.
vec3 customLight(LightSource light, Material m, vec3 fragPos, vec3 normal, vec3 viewPos,
                 ShadingRules rules) {
    LightTerms t = lightTerms(light, m, fragPos, normal, viewPos, rules);
    float bands = t.NdotL > 0.5 ? 1.0 : (t.NdotL > 0.0 ? 0.5 : 0.0);
    float spot = t.specularFactor > 0.3 ? 1.0 : 0.0;
    return (m.ambient + m.diffuse * bands + spot) * (t.attenuation * light.color);
}
)";

class CustomLighting : public test::GlTest {};

TEST_F(CustomLighting, AFunctionEqualToTheChaptersDrawsItsImageExactly) {
    const fs::path dir = test::freshTestFolder("custom-equal");
    std::ofstream(dir / "mine.glsl") << kChapterAsCustom;
    ShaderLibrary library;
    library.setFile("custom_light.glsl", dir / "mine.glsl");
    SceneRenderer renderer{library};
    std::vector<Scene> scenes(3, small());
    scenes[1].shading.evaluate = Evaluate::Vertex;
    scenes[2].lights.push_back(scenes[2].lights[0]);
    scenes[2].lights[1].kind = LightKind::Spot;
    scenes[2].lights[1].position = {-1.0f, 1.0f, 2.0f};
    scenes[2].lights[1].direction = {1.0f, -0.5f, -2.0f};
    for (Scene chapter : scenes) {
        Scene custom = chapter;
        custom.shading.model = LightingModel::Custom;
        const Image a = renderImage(renderer, chapter);
        const Image b = renderImage(renderer, custom);
        EXPECT_EQ(a, b) << describe(custom.shading);
    }
}

TEST_F(CustomLighting, AToonFunctionIsDrawnAndReloadedWhenSaved) {
    const fs::path dir = test::freshTestFolder("custom-toon");
    std::ofstream(dir / "toon.glsl") << kToon;
    ShaderLibrary library;
    library.setFile("custom_light.glsl", dir / "toon.glsl");
    SceneRenderer renderer{library};
    Scene custom = small();
    custom.shading.model = LightingModel::Custom;
    const Image phong = renderImage(renderer, small());
    const Image toon = renderImage(renderer, custom);
    EXPECT_GT(compareImages(phong, toon).maxDiff, 20);
    // Few colours on the lit face: bands, not a gradient.
    std::set<std::tuple<int, int, int>> colours;
    for (int y = 0; y < toon.height(); ++y) {
        for (int x = 0; x < toon.width(); ++x) {
            const Rgba8 p = toon.at(x, y);
            colours.insert({p.r, p.g, p.b});
        }
    }
    EXPECT_LT(colours.size(), 12u);

    // The file is known to the watcher by its path; saving it rebuilds the custom programs.
    const auto name = renderer.shaders().nameOf(dir / "toon.glsl");
    ASSERT_TRUE(name.has_value());
    EXPECT_TRUE(renderer.usesShaderFile(*name));
    std::ofstream(dir / "toon.glsl") << kChapterAsCustom;
    EXPECT_GT(renderer.reloadShaders({*name}), 0u);
    EXPECT_EQ(renderImage(renderer, custom), phong);

    // A broken custom function says where, by the file's own path.
    std::ofstream(dir / "toon.glsl") << "vec3 customLight(LightSource light) { return 1; }\n";
    renderer.reloadShaders({*name});
    EXPECT_NE(renderer.shaderErrors().find((dir / "toon.glsl").string() + ":"), std::string::npos)
        << renderer.shaderErrors();
    EXPECT_EQ(renderImage(renderer, custom), phong) << "the last good one";
}

TEST_F(CustomLighting, TheBuiltInCustomFunctionIsTheChaptersAndMatchesTheReference) {
    SceneRenderer renderer;
    Scene custom = small();
    custom.width = 320;
    custom.height = 240;
    custom.shading.model = LightingModel::Custom;
    const Image img = renderImage(renderer, custom);
    Scene chapter = custom;
    chapter.shading.model = LightingModel::Chapter;
    EXPECT_EQ(img, renderImage(renderer, chapter));
    EXPECT_TRUE(test::withinSpine(test::compareWithReference(img, renderReference(chapter))));
}

}  // namespace
}  // namespace phonglab
