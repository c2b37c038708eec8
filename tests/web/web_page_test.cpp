// The web page in a real browser (headless Chromium, WebGL2 on SwiftShader): the reference
// table's scenes through URL parameters against the CPU reference with the GL tests'
// thresholds, controls and keys changing the image, bad parameters named on the page, the
// copied command reproducing the canvas with `phonglab render`, scene files both ways.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "exercise/battery.h"
#include "exercise/exercise.h"
#include "image/heat_map.h"
#include "image/png_io.h"
#include "io/scene_file.h"
#include "lab/panel_sections.h"
#include "lighting/mistake.h"
#include "lighting/term_view.h"
#include "reference/pixel_ledger.h"
#include "scene/demo_scene.h"
#include "scene/scene_flags.h"
#include "scene/scene_json.h"
#include "scene/scene_query.h"
#include "support/exercise_cases.h"
#include "support/lab_note_cases.h"
#include "support/reference_cases.h"
#include "support/reference_check.h"
#include "support/run_process.h"
#include "support/screen_angles.h"
#include "support/test_folder.h"
#include "support/view_gestures.h"
#include "web/chromium.h"
#include "web/static_server.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;
using test::compareWithReference;
using test::describe;
using test::withinSpine;

std::string base64Decode(const std::string& in) {
    // A table from byte to 6-bit value (-1: '=' and line breaks, skipped): a canvas is 400,000
    // characters, and a search of the alphabet for each took a third of a case's time.
    static const std::array<int, 256> value = [] {
        std::array<int, 256> t;
        t.fill(-1);
        const std::string chars =
            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        for (std::size_t i = 0; i < chars.size(); ++i) {
            t[static_cast<unsigned char>(chars[i])] = static_cast<int>(i);
        }
        return t;
    }();
    std::string out;
    out.reserve(in.size() / 4 * 3);
    unsigned bitsValue = 0;
    int bits = 0;
    for (const char c : in) {
        const int d = value[static_cast<unsigned char>(c)];
        if (d < 0) continue;
        bitsValue = (bitsValue << 6) | static_cast<unsigned>(d);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<char>((bitsValue >> bits) & 0xff));
        }
    }
    return out;
}

// One browser and one server for the whole web suite (a gtest environment, set up before the
// first case and torn down after the last): starting Chromium costs seconds, a navigation a
// fraction of one. Each case opens its own page, so no state but the browser's caches carries
// from one case to the next.
class WebSuite : public ::testing::Environment {
  public:
    void SetUp() override {
        const fs::path page = fs::path(PHONGLAB_WEB_DIR) / "phonglab.wasm";
        if (!fs::exists(page)) {
            failure = page.string() + " is missing: `make web` builds the page (`make test` does)";
            return;
        }
        try {
            server = std::make_unique<test::StaticServer>(PHONGLAB_WEB_DIR);
            browser = std::make_unique<test::Chromium>(1280, 800);
        } catch (const std::exception& e) {
            failure = e.what();
        }
    }
    void TearDown() override {
        browser.reset();
        server.reset();
    }
    static inline std::string failure;  // why there is no browser
    static inline std::unique_ptr<test::StaticServer> server;
    static inline std::unique_ptr<test::Chromium> browser;
};
[[maybe_unused]] const auto* const kWebSuite = ::testing::AddGlobalTestEnvironment(new WebSuite);

class WebPage : public ::testing::Test {
  protected:
    void SetUp() override {
        // Every case fails, each with the reason, when there is no page or no browser.
        if (!WebSuite::failure.empty()) GTEST_FAIL() << WebSuite::failure;
        ASSERT_TRUE(WebSuite::browser && WebSuite::server);
        browser_ = WebSuite::browser.get();
        server_ = WebSuite::server.get();
    }

    // Opens the page with `query` and waits until the lab has drawn.
    // Each case starts from a page with nothing stored of an earlier one's (the page keeps the
    // learner's shaders, exercise and scene across reloads).
    // (Cleared from a page of the origin without the lab, whose leaving stores nothing.)
    static void open(const std::string& query) {
        browser_->open(server_->url() + "lab.css", "true");
        browser_->evaluate("localStorage.clear()");
        reopen(query);
    }
    // The page loaded again, what it stored kept.
    static void reopen(const std::string& query) {
        browser_->open(server_->url() + "index.html" + (query.empty() ? "" : "?" + query),
                       "window.phonglab && phonglab.ready");
    }
    // The canvas as the page reads it back (a frame drawn, no time passing).
    static Image pixels() {
        const nlohmann::json s = browser_->evaluate("phonglab.status()");
        const std::string bytes =
            base64Decode(browser_->evaluate("phonglab.pixelsBase64()").get<std::string>());
        Image img(s["width"].get<int>(), s["height"].get<int>());
        EXPECT_EQ(bytes.size(), static_cast<std::size_t>(img.width() * img.height() * 4));
        std::copy_n(bytes.data(),
                    std::min<std::size_t>(bytes.size(), img.width() * img.height() * 4u),
                    reinterpret_cast<char*>(img.bytes()));
        return img;
    }
    static std::string pageErrors() {
        return browser_->evaluate("JSON.stringify(phonglab.errors())");
    }

    // The page's canvas for `scene` (through its query) against the CPU reference.
    // `coarseWeights`: the maps' sharp texel edges left out where the browser's sampler, whose
    // filter weights have fewer bits than llvmpipe's, may differ by more than the spine
    // (ReferenceImage's kWeightBoundBit).
    static void expectMatchesReference(const std::string& name, const Scene& scene,
                                       const std::string& extraQuery = {},
                                       bool coarseWeights = false) {
        const std::string query = queryFor(scene);
        ASSERT_FALSE(query.empty());
        open(query + "&hide-panel=1" + extraQuery);
        EXPECT_EQ(pageErrors(), "[]") << query;
        const Image actual = pixels();
        ASSERT_EQ(actual.width(), scene.width);
        ASSERT_EQ(actual.height(), scene.height);
        const ReferenceImage expected = renderReference(scene);
        const auto c = compareWithReference(actual, expected, coarseWeights);
        EXPECT_GT(c.object.pixels, 3000u) << describe(c);  // the lit cube is there
        if (!withinSpine(c)) {
            const std::string dir = test::writeArtifacts("web-" + name, actual, expected.color);
            ADD_FAILURE() << name << " (?" << query << "): " << describe(c) << " images in " << dir
                          << "\nconsole: " << browser_->console();
        }
    }

    static inline test::StaticServer* server_ = nullptr;
    static inline test::Chromium* browser_ = nullptr;
};

class WebReference : public WebPage, public ::testing::WithParamInterface<test::SceneCase> {};

TEST_P(WebReference, TheCanvasMatchesTheCpuReference) {
    expectMatchesReference(GetParam().name, test::makeScene(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Scenes, WebReference, ::testing::ValuesIn(test::referenceCases()),
                         [](const auto& p) { return p.param.name; });

// Every term view and every classic mistake through the URL, on a non-uniformly scaled sphere
// under a point and a directional light, against the CPU reference.
// Opened as a file (no server), the page either draws or says at its top, in one line, how to
// serve it: it had been blank, with a TypeError below the fold.
TEST_F(WebPage, OpenedAsAFileItDrawsOrSaysHowToServeItAtTheTop) {
    const std::string url = "file://" + (fs::path(PHONGLAB_WEB_DIR) / "index.html").string();
    browser_->open(
        url + "?size=64x48",
        "(window.phonglab && phonglab.ready) || !document.getElementById('fatal').hidden");
    if (browser_->evaluate("Boolean(window.phonglab && phonglab.ready)") == true) {
        EXPECT_EQ(browser_->evaluate("phonglab.status().width"), 64);
        return;
    }
    const std::string message =
        browser_->evaluate("document.getElementById('fatal').textContent").get<std::string>();
    EXPECT_NE(message.find("python3 -m http.server"), std::string::npos) << message;
    EXPECT_NE(message.find("make web-serve"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_LT(browser_->evaluate("document.getElementById('fatal').getBoundingClientRect().top")
                  .get<double>(),
              5.0)
        << "the message is not at the top";
}

TEST_F(WebPage, EveryTermViewAndMistakeMatchesTheCpuReference) {
    // The GL tests' scene for these (tests/gl/views_and_mistakes_test.cpp) less its second
    // object, which flags cannot say.
    const std::vector<std::string> base = {
        "--size",   "240x180",
        "--mesh",   "sphere",
        "--scale",  "0.6,1,0.8",
        "--rotate", "35,1,0.2,0.4",
        "--camera", "0.7,0.9,2.1",
        "--target", "0.45,0,0",
        "--light",  "point:position=1.7,0.5,0.3",
        "--light",  "directional:direction=-0.4,-0.6,-1:color=0.3,0.3,0.35"};
    std::vector<std::vector<std::string>> cases;
    for (const std::string_view v : kTermViewNames) cases.push_back({"--view", std::string(v)});
    for (const std::string_view m : kMistakeNames) cases.push_back({"--mistake", std::string(m)});
    for (const auto& extra : cases) {
        std::vector<std::string> args = base;
        args.insert(args.end(), extra.begin(), extra.end());
        SCOPED_TRACE(extra[0] + " " + extra[1]);
        if (extra[1] == "clip" || extra[1] == "unnormalized" || extra[1] == "uv") {
            // Measured on SwiftShader (and not on llvmpipe, desktop or ES, which hold these to
            // the spine: tests/gl/es_context_test.cpp): the clip view is a threshold at 1.0,
            // where one pixel of 3,745 flips (172/255); without normalize() the specular term
            // of a few scattered pixels differs by up to 8/255 (15 pixels over 3/255), within
            // GLSL ES's precision for pow and reflect; the uv view near the sphere's pole, where
            // u changes by 17/255 a pixel, differs by 7/255 at one pixel (the browser's
            // interpolation of it). These are held to the spine's mean and to a handful of
            // pixels over its max, not to its max; the note says so.
            const Scene scene = sceneFromArgs(args);
            open(queryFor(scene) + "&hide-panel=1");
            const Image actual = pixels();
            const ReferenceImage expected = renderReference(scene);
            const auto mask = test::interiorMask(expected, SurfaceKind::Object);
            const ImageDifference d = compareImages(actual, expected.color, mask);
            EXPECT_GT(d.pixels, 3000u);
            EXPECT_LE(d.worstMean(), test::kObjectTolerance.meanDiff);
            EXPECT_LE(pixelsOver(actual, expected.color, test::kObjectTolerance.maxDiff, mask), 20u)
                << test::writeArtifacts("web-view-" + extra[1], actual, expected.color, mask);
            continue;
        }
        expectMatchesReference("view-" + extra[1], sceneFromArgs(args));
    }
}

// A light's ambient, diffuse and specular colours on the page (the --light keys in the URL): the
// reference's image.
TEST_F(WebPage, ALightsTermColoursMatchTheReference) {
    Scene scene = test::sceneNamed("phong_world");
    scene.lights[0].ambient = glm::vec3(0.2f, 0.15f, 0.1f);
    scene.lights[0].diffuse = glm::vec3(0.5f, 0.6f, 0.9f);
    scene.lights[0].specular = glm::vec3(1.0f, 0.9f, 0.4f);
    scene.materials[0].ambient = 1.0f;
    expectMatchesReference("light-terms", scene);
}

// A material's term colours and the chapter's table on the page (WebGL2, GLSL ES): the URL's
// colours and table entry draw the reference's image; the panel's table box chooses an entry,
// shows it, and the command says the colours; a term's colour picker gives it its own colour.
TEST_F(WebPage, AMaterialsTermColoursAndTheTableMatchTheReference) {
    Scene colours = test::sceneNamed("sphere_blinn_low_shininess");
    colours.materials[0].ambientColor = glm::vec3(0.1f, 0.05f, 0.2f);
    colours.materials[0].specularColor = glm::vec3(0.9f, 0.8f, 0.1f);
    expectMatchesReference("material-terms", colours);

    const Scene start = test::sceneNamed("phong_world");
    open(queryFor(start) + "&material=ruby");
    Scene ruby = sceneFromArgs({"--material", "ruby"}, start);
    EXPECT_TRUE(withinSpine(compareWithReference(pixels(), renderReference(ruby))));
    EXPECT_EQ(
        browser_->evaluate("document.querySelector('.row[data-parameter=material] select').value"),
        "ruby");
    // The box, as a reader changes it.
    browser_->evaluate(
        "(() => { const s = document.querySelector('.row[data-parameter=material] select'); "
        "s.value = 'gold'; s.dispatchEvent(new Event('change')); })()");
    Scene gold = sceneFromArgs({"--material", "gold"}, start);
    const Image golden = pixels();
    EXPECT_TRUE(withinSpine(compareWithReference(golden, renderReference(gold))))
        << describe(compareWithReference(golden, renderReference(gold)));
    EXPECT_FALSE(withinSpine(compareWithReference(golden, renderReference(ruby))));
    EXPECT_EQ(browser_->evaluate("phonglab.command()").get<std::string>(),
              *renderCommandFor(gold, "phonglab.png"));
    // The ambient term's colour picker: pure red.
    browser_->evaluate(
        "(() => { const c = document.querySelector('.row[data-parameter=ambient] "
        "input[type=color]'); c.value = '#ff0000'; c.dispatchEvent(new Event('input')); })()");
    gold.materials[0].ambientColor = glm::vec3(1.0f, 0.0f, 0.0f);
    EXPECT_TRUE(withinSpine(compareWithReference(pixels(), renderReference(gold))));
    EXPECT_EQ(
        browser_->evaluate("document.querySelector('.row[data-parameter=material] select').value"),
        "");
}

// The Lighting maps chapter's crate on the page (WebGL2, GLSL ES, the browser's own sampler):
// its built-in maps from the URL draw the reference's image, trilinear (the default) at the
// demo's distance and nearest close up. Left out where the browser's sampler is its own:
// - pixels whose blended texels differ by more than kWeightBoundContrast: its filter weights
//   are coarser than llvmpipe's (7/255 measured where the emission lines meet the wood);
// - linear filtering: minified without mipmaps the map aliases and the browser's uv, a few
//   thousandths of a texel from llvmpipe's, lands on other texels of the thin lines (94/255 at
//   400x300); magnified, its bilinear weights still differ by 4/255 on the lines' soft edges.
//   The desktop GL tests hold linear to llvmpipe at every distance.
TEST_F(WebPage, TheBuiltInCrateMatchesTheReference) {
    for (const char* filter : {"mipmap", "nearest"}) {
        Scene crate = demoScene(demoSceneFor("lighting-maps"));
        crate.width = 400;
        crate.height = 300;
        crate.materials[0].maps[2] = "builtin:crate-emission";
        const std::string f = filter;
        crate.mapFilter = f == "mipmap" ? TextureFilter::Mipmap : TextureFilter::Nearest;
        if (f != "mipmap") {
            crate.camera.position = {0.25f, 0.2f, 0.95f};
            crate.camera.target = {0.15f, 0.1f, 0.5f};
            crate.camera.nearPlane = 0.05f;
        }
        expectMatchesReference("crate-" + f, crate, {}, true);
    }
}

// A steady frame of the page allocates nothing on the C++ side (the page's frame loop, as it
// runs: the frame drawn, its status read in place, the panel's time row and the status line),
// with the light moving on its path and in the split view; the counter counts (a call that
// builds JSON allocates).
TEST_F(WebPage, ASteadyFrameAllocatesNothing) {
    open("size=320x240&time=0");
    browser_->evaluate("phonglab.key(80, 0)");  // P: the light on its path, moving
    EXPECT_EQ(browser_->evaluate("phonglab.steadyAllocations(100)").get<double>(), 0.0);
    const double before = browser_->evaluate("phonglab.allocations()").get<double>();
    browser_->evaluate("phonglab.status()");
    EXPECT_GT(browser_->evaluate("phonglab.allocations()").get<double>(), before);
    browser_->evaluate("phonglab.split(true, 'gouraud')");
    EXPECT_EQ(browser_->evaluate("phonglab.steadyAllocations(100)").get<double>(), 0.0);
}

// Gouraud with a map, which render refuses, reached by the page's key 2: the status line says
// render refuses it and how the page draws it; phonglab's field for it is refused as a flag is.
TEST_F(WebPage, GouraudWithMapsReachedByAKeyIsNamed) {
    open("size=320x240&diffuse-map=builtin:crate");
    EXPECT_EQ(browser_->evaluate("phonglab.status().refused"), "");
    browser_->evaluate("phonglab.key(50, 0)");  // 2: gouraud
    const std::string refused = browser_->evaluate("phonglab.status().refused").get<std::string>();
    EXPECT_NE(refused.find("render refuses this scene: --evaluate: vertex (Gouraud)"),
              std::string::npos)
        << refused;
    EXPECT_NE(refused.find("without the maps"), std::string::npos) << refused;
    // The status line, rewritten twice a second by the page's frames, says it.
    std::string line;
    for (int i = 0; i < 40 && line.find("render refuses this scene") == std::string::npos; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        line =
            browser_->evaluate("document.getElementById('status').textContent").get<std::string>();
    }
    EXPECT_NE(line.find("render refuses this scene"), std::string::npos) << line;
    browser_->evaluate("phonglab.key(49, 0)");  // 1: phong
    EXPECT_EQ(browser_->evaluate("phonglab.status().refused"), "");
}

// A map file the reader opens on the page (the browser decodes it): drawn as the reference draws
// the same file read from disk; its name is the map's, in the copied command too. A file that is
// no image is named and changes nothing.
TEST_F(WebPage, AMapFileOpenedOnThePageMatchesTheReference) {
    // Not a power of two; smooth, so that the browser's own filter weights do not matter.
    Image map(45, 27);
    for (int y = 0; y < map.height(); ++y) {
        for (int x = 0; x < map.width(); ++x) {
            map.at(x, y) = {static_cast<std::uint8_t>(40 + 4 * x),
                            static_cast<std::uint8_t>(60 + 6 * y),
                            static_cast<std::uint8_t>(200 - 2 * x), 255};
        }
    }
    const fs::path dir = test::freshTestFolder("web-map-file");
    writePng(dir / "ramp.png", map);
    const std::vector<std::uint8_t> png = encodePng(map);
    std::string bytes = "new Uint8Array([";
    for (std::size_t i = 0; i < png.size(); ++i) bytes += (i ? "," : "") + std::to_string(png[i]);
    bytes += "])";

    Scene scene = demoScene(demoSceneFor("lighting-maps"));
    scene.width = 400;
    scene.height = 300;
    scene.materials[0].maps = {};
    open(queryFor(scene) + "&hide-panel=1");
    EXPECT_EQ(browser_->evaluate("phonglab.openMap(" + bytes + ", 'ramp.png')"), "");
    browser_->evaluate(
        "(() => { const t = document.querySelector('.row[data-parameter=diffuse-map] input.map'); "
        "t.value = 'ramp.png'; t.dispatchEvent(new Event('change')); })()");
    EXPECT_EQ(pageErrors(), "[]");
    Scene expected = scene;
    expected.materials[0].maps[0] = (dir / "ramp.png").string();
    const Image actual = pixels();
    const auto c = compareWithReference(actual, renderReference(expected));
    EXPECT_GT(c.object.pixels, 3000u);
    EXPECT_TRUE(withinSpine(c)) << describe(c) << " images in "
                                << test::writeArtifacts("web-map-file", actual,
                                                        renderReference(expected).color);
    EXPECT_NE(
        browser_->evaluate("phonglab.command()").get<std::string>().find("--diffuse-map ramp.png"),
        std::string::npos);
    // Bytes that are no image: named, and the map stays (the same image); a name never opened
    // is refused as the map's value, and the map stays too.
    const nlohmann::json bad =
        browser_->evaluate("phonglab.openMap(new Uint8Array([1, 2, 3]), 'notes.txt')");
    EXPECT_NE(bad.get<std::string>().find("notes.txt: not an image"), std::string::npos) << bad;
    EXPECT_EQ(compareImages(pixels(), actual).maxDiff, 0);
    browser_->evaluate(
        "(() => { const t = document.querySelector('.row[data-parameter=diffuse-map] input.map'); "
        "t.value = 'never-opened.png'; t.dispatchEvent(new Event('change')); })()");
    EXPECT_NE(pageErrors().find("diffuse-map"), std::string::npos) << pageErrors();
    EXPECT_EQ(compareImages(pixels(), actual).maxDiff, 0);
}

// The inspected pixel of the crate: the page's ledger has the maps' uv and texels, the CPU's
// the desktop reference's, the shader's within the browser's sampling of them (its filter
// weights are coarser than llvmpipe's: up to 7/255 measured on the crate's sharp edges).
TEST_F(WebPage, AnInspectedCratePixelHasTheMapsFigures) {
    Scene crate = demoScene(demoSceneFor("lighting-maps"));
    crate.width = 400;
    crate.height = 300;
    open(queryFor(crate));
    browser_->evaluate("phonglab.key(73, 0)");  // I: the inspect tool
    const int px = 190, py = 130;
    browser_->evaluate("phonglab.pick(" + std::to_string(px) + ", " + std::to_string(py) + ")");
    const nlohmann::json r = browser_->evaluate("phonglab.inspect()");
    ASSERT_TRUE(r.contains("cpu") && r["cpu"].contains("maps")) << r.dump();
    const PixelLedger cpu = referenceLedger(crate, px, py);
    ASSERT_TRUE(cpu.maps.has_value());
    for (int k = 0; k < 2; ++k) {
        EXPECT_NEAR(r["cpu"]["maps"]["uv"][k].get<double>(), cpu.maps->uv[k], 1e-5);
        EXPECT_NEAR(r["gl"]["maps"]["uv"][k].get<double>(), cpu.maps->uv[k], 1e-3);
    }
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(r["cpu"]["maps"]["diffuse texel"][k].get<double>(), cpu.maps->texels.diffuse[k],
                    1e-5);
        EXPECT_NEAR(r["gl"]["maps"]["diffuse texel"][k].get<double>(), cpu.maps->texels.diffuse[k],
                    8.0 / 255.0);
    }
    EXPECT_GT(cpu.maps->texels.diffuse.x, 0.2f);  // on the wood, not a ledger of zeros
}

// --gamma srgb on the page (WebGL2, GLSL ES): the sRGB-encoded image the reference encodes, from
// the URL and from the panel's gamma switch, and not the linear one.
TEST_F(WebPage, SrgbMatchesTheReferenceFromTheUrlAndThePanel) {
    Scene scene = test::sceneNamed("phong_world");
    scene.shading.gamma = Gamma::Srgb;
    expectMatchesReference("gamma-srgb", scene);
    Scene linear = scene;
    linear.shading.gamma = Gamma::Linear;
    open(queryFor(linear) + "&hide-panel=1");
    const Image before = pixels();
    // The panel's switch, as a click on its radio button.
    ASSERT_EQ(browser_->evaluate(R"((() => {
        const r = document.querySelector('input[type=radio][name="gamma"][value="srgb"]');
        if (!r) return false;
        r.click();
        return true;
    })())"),
              true)
        << "no gamma switch on the page's panel";
    const Image after = pixels();
    const ReferenceImage expected = renderReference(scene);
    const auto mask = test::interiorMask(expected, SurfaceKind::Object);
    const ImageDifference d = compareImages(after, expected.color, mask);
    EXPECT_GT(d.pixels, 3000u);
    EXPECT_LE(d.maxDiff, test::kObjectTolerance.maxDiff)
        << test::writeArtifacts("web-gamma-panel", after, expected.color, mask);
    EXPECT_GT(pixelsOver(after, before, 20), 10000u) << "the switch changed nothing";
}

TEST_F(WebPage, TheSplitViewDrawsTheOtherShadingRightOfTheDivider) {
    const Scene phong = test::sceneNamed("large_highlight_phong");
    Scene gouraud = phong;
    test::useShading(gouraud, "gouraud");
    open(queryFor(phong));
    ASSERT_EQ(browser_->evaluate("phonglab.split(true, 'gouraud', 0.5)"), "");
    const Image actual = pixels();
    const ReferenceImage left = renderReference(phong);
    const ReferenceImage right = renderReference(gouraud);
    // Each side against its own reference, a few pixels away from the divider.
    auto side = [&](const ReferenceImage& ref, bool leftSide) {
        std::vector<bool> mask = test::interiorMask(ref, SurfaceKind::Object);
        for (int y = 0; y < actual.height(); ++y) {
            for (int x = 0; x < actual.width(); ++x) {
                const bool inSide =
                    leftSide ? x < actual.width() / 2 - 2 : x > actual.width() / 2 + 2;
                if (!inSide) mask[static_cast<std::size_t>(y * actual.width() + x)] = false;
            }
        }
        return compareImages(actual, ref.color, mask);
    };
    const ImageDifference l = side(left, true), r = side(right, false);
    EXPECT_GT(l.pixels, 1000u);
    EXPECT_GT(r.pixels, 1000u);
    EXPECT_LE(l.maxDiff, test::kObjectTolerance.maxDiff);
    EXPECT_LE(r.maxDiff, test::kObjectTolerance.maxDiff);
    // And the right is not phong's: the check can tell the two apart.
    EXPECT_GT(side(left, false).maxDiff, 10);
}

// The split's difference, as the window draws it: right of the divider, the heat map of the
// page's own two images (phong, and gouraud drawn whole), amplified; left of it, phong as it was.
TEST_F(WebPage, TheSplitViewsDifferenceIsTheHeatMapOfTheTwoHalves) {
    const Scene phong = test::sceneNamed("large_highlight_phong");
    open(queryFor(phong));
    const Image left = pixels();
    ASSERT_EQ(browser_->evaluate("phonglab.split(true, 'gouraud', 0.0)"), "");
    const Image right = pixels();  // the divider at 0: gouraud over the whole view
    ASSERT_EQ(browser_->evaluate("phonglab.split(true, 'gouraud', 0.5)"), "");
    browser_->evaluate("phonglab.splitDifference(true, 8)");
    const nlohmann::json status = browser_->evaluate("phonglab.status()");
    EXPECT_EQ(status["split_difference"], true);
    EXPECT_EQ(status["split_amplify"], 8);
    const Image actual = pixels();
    const Image heat = heatMap(left, right, 8.0);
    const int divider = actual.width() / 2;
    int heatPixels = 0, wrong = 0;
    for (int y = 0; y < actual.height(); ++y) {
        for (int x = 0; x < actual.width(); ++x) {
            const Rgba8 want = x < divider ? left.at(x, y) : heat.at(x, y);
            const Rgba8 got = actual.at(x, y);
            wrong += got.r != want.r || got.g != want.g || got.b != want.b;
            const Rgba8 h = heat.at(x, y);
            heatPixels += x >= divider && (h.r | h.g | h.b) != 0;
        }
    }
    // The heat map is not black: phong and gouraud differ on the lit cube.
    EXPECT_GT(heatPixels, 500);
    if (wrong != 0) {
        Image expected = left;
        for (int y = 0; y < heat.height(); ++y) {
            for (int x = divider; x < heat.width(); ++x) expected.at(x, y) = heat.at(x, y);
        }
        test::writeArtifacts("web-split-difference", actual, expected);
    }
    EXPECT_EQ(wrong, 0) << "pixels unlike the window's heat map of the two halves";
}

TEST_F(WebPage, AnInspectClickGivesThePixelLedgerOfTheReferenceAndTheShader) {
    const Scene scene = test::sceneNamed("large_highlight_phong");
    open(queryFor(scene));
    const Image before = pixels();
    // I, then a left click on the canvas (at the page's top-left), as real input events.
    for (const char* type : {"keyDown", "keyUp"}) {
        browser_->command(
            "Input.dispatchKeyEvent",
            {{"type", type}, {"key", "i"}, {"code", "KeyI"}, {"windowsVirtualKeyCode", 73}});
    }
    const int px = 120, py = 150;  // on the lit cube's front face, below the light cube
    for (const char* type : {"mousePressed", "mouseReleased"}) {
        browser_->command("Input.dispatchMouseEvent",
                          {{"type", type},
                           {"x", px + 0.5},
                           {"y", py + 0.5},
                           {"button", "left"},
                           {"buttons", std::string(type) == "mousePressed" ? 1 : 0},
                           {"clickCount", 1}});
    }
    ASSERT_EQ(browser_->evaluate("phonglab.status().inspect_tool"), true);
    const nlohmann::json r = browser_->evaluate("phonglab.inspect()");
    ASSERT_TRUE(r.contains("cpu")) << r.dump() << "\nconsole:\n" << browser_->console();
    EXPECT_EQ(r["x"], px);
    EXPECT_EQ(r["y"], py);
    // The page's CPU figures are the desktop reference's at that pixel (the same C++, in wasm).
    Scene world = scene;
    world.shading.space = LightingSpace::World;
    const PixelLedger cpu = referenceLedger(world, px, py);
    ASSERT_EQ(cpu.hit, SurfaceKind::Object);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(r["cpu"]["position"][k].get<double>(), cpu.position[k], 1e-5);
        EXPECT_NEAR(r["cpu"]["N"][k].get<double>(), cpu.normal[k], 1e-5);
        EXPECT_NEAR(r["cpu"]["lights"][0]["specular"][k].get<double>(), cpu.lights[0].specular[k],
                    1e-5);
    }
    // The shader's figures beside them agree, as `phonglab explain`'s do on the desktop (there
    // within 1e-4 on llvmpipe; SwiftShader's interpolated position differs by 2.3e-4 here).
    EXPECT_LE(r["max_difference"].get<double>(), 1e-3) << r.dump();
    EXPECT_GT(r["gl"]["lights"][0]["diffuse"][0].get<double>(), 0.1);  // not a ledger of zeros
    // A light's figures in the lab panel's order, not sorted by name.
    std::string order;
    for (const std::string_view label : kLightLedgerShownOrder) {
        order += (order.empty() ? "" : ",") + std::string(label);
    }
    EXPECT_EQ(browser_->evaluate("Object.keys(phonglab.inspect().cpu.lights[0]).join(',')"), order);
    // Nothing of the ledger is cut off: each cell's text fits its cell (wrapped, not clipped), and
    // the table lies inside the panel's column. The section is opened first, so that the cells
    // are laid out (a closed one has no widths, and would pass for nothing).
    const nlohmann::json cut = browser_->evaluate(R"((() => {
        const t = document.getElementById('ledger');
        t.closest('details').open = true;
        const column = t.closest('details').getBoundingClientRect();
        const cells = [...t.querySelectorAll('td, th')];
        return {cells: cells.length, width: t.getBoundingClientRect().width,
                cut: cells.filter((c) => c.scrollWidth > c.clientWidth + 1 ||
                                         c.getBoundingClientRect().right > column.right + 1)
                          .map((c) => c.textContent)};
    })())");
    EXPECT_GE(cut["cells"].get<int>(), 3 * 10) << cut.dump();  // position, N, colour, 7 per light
    EXPECT_GT(cut["width"].get<double>(), 100.0) << cut.dump();
    EXPECT_TRUE(cut["cut"].empty()) << cut.dump();
    // And the arrows are drawn at the point: N's blue is on the canvas now.
    const Image after = pixels();
    EXPECT_GT(pixelsOver(after, before, 20), 20u);
    // And over the canvas as the desktop lab draws them: thick, each letter past its tip, in its
    // colour (the layer's pixel at N's letter box is drawn, and is N's blue or the box's dark).
    const nlohmann::json arrows = browser_->evaluate("phonglab.arrows()");
    ASSERT_EQ(arrows.size(), 5u) << arrows.dump();
    std::string letters;
    for (const auto& a : arrows) letters += a["label"].get<std::string>();
    EXPECT_EQ(letters, "NLVRH");
    EXPECT_EQ(arrows[0]["colour"], "#5078ff");
    const nlohmann::json at = arrows[0]["at"];
    const auto layerAlpha = [&](double x, double y) {
        return browser_
            ->evaluate(
                "document.getElementById('arrows').getContext('2d')"
                ".getImageData(" +
                std::to_string(static_cast<int>(x)) + ", " + std::to_string(static_cast<int>(y)) +
                ", 1, 1).data[3]")
            .get<int>();
    };
    // The layer is drawn with the page's frames: wait for one.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (layerAlpha(at[0].get<double>(), at[1].get<double>()) == 0 &&
           std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    EXPECT_GT(layerAlpha(at[0].get<double>(), at[1].get<double>()), 100);
    EXPECT_EQ(layerAlpha(2, 2), 0) << "the layer covers the canvas";
}

// Multiple lights' scene on the page: the lights' list names each line's light as the chapter's
// program does, as the desktop panel does, and the flashlight follows the camera there too (a
// camera turned moves the lit patch).
TEST_F(WebPage, TheMultipleLightsDemoNamesItsLightsAsTheChaptersStructs) {
    open("size=320x240");
    ASSERT_EQ(browser_->evaluate("phonglab.demo('multiple-lights')"), "");
    const std::string names =
        browser_->evaluate("document.querySelector('.light-names').textContent");
    EXPECT_NE(names.find("line 1: dirLight"), std::string::npos) << names;
    EXPECT_NE(names.find("line 2: pointLights[0]"), std::string::npos) << names;
    EXPECT_NE(names.find("line 5: pointLights[3]"), std::string::npos) << names;
    EXPECT_NE(names.find("line 6: spotLight"), std::string::npos) << names;
    const Image ahead = pixels();
    ASSERT_EQ(browser_->evaluate("phonglab.set('target', '0.4,0,2')"), "");
    const Image turned = pixels();
    EXPECT_GT(pixelsOver(ahead, turned, 3), 1000u) << "the view and its flashlight turn";
}

// O on the page, as in the lab: with a point inspected, the camera turns so that its N, L, V and
// R arrows point apart on the canvas (more than 20 degrees between any two) while the lighting
// still sees the point from the camera that was (its N.L and colour stay); the button brings
// that camera back, and the canvas is the image it was.
TEST_F(WebPage, TheSideViewSpreadsTheArrowsAndKeepsTheLighting) {
    const Scene scene = test::sceneNamed("large_highlight_phong");
    open(queryFor(scene));
    const auto key = [&](const char* k, const char* code, int vk) {
        for (const char* type : {"keyDown", "keyUp"}) {
            browser_->command(
                "Input.dispatchKeyEvent",
                {{"type", type}, {"key", k}, {"code", code}, {"windowsVirtualKeyCode", vk}});
        }
    };
    key("o", "KeyO", 79);  // nothing inspected yet: the note says what the side view needs
    EXPECT_EQ(browser_->evaluate("phonglab.status().side_view"), false);
    EXPECT_NE(browser_->evaluate("document.getElementById('inspect-note').textContent")
                  .get<std::string>()
                  .find("needs an inspected point"),
              std::string::npos);
    key("i", "KeyI", 73);
    for (const char* type : {"mousePressed", "mouseReleased"}) {
        browser_->command("Input.dispatchMouseEvent",
                          {{"type", type},
                           {"x", 120.5},
                           {"y", 150.5},
                           {"button", "left"},
                           {"buttons", std::string(type) == "mousePressed" ? 1 : 0},
                           {"clickCount", 1}});
    }
    const nlohmann::json before = browser_->evaluate("phonglab.inspect()");
    ASSERT_TRUE(before.contains("cpu")) << before.dump();
    const Image image = pixels();
    key("o", "KeyO", 79);
    ASSERT_EQ(browser_->evaluate("phonglab.status().side_view"), true);
    EXPECT_EQ(browser_->evaluate("document.getElementById('inspect-note').textContent")
                  .get<std::string>()
                  .rfind("side view", 0),
              0u);
    const nlohmann::json after = browser_->evaluate("phonglab.inspect()");
    ASSERT_TRUE(after.contains("cpu")) << after.dump();
    // The point is where the new camera's pixel falls on it (within a pixel's footprint), and
    // V still points at the camera that was: were the new eye the viewer, V would turn by as
    // much as the camera did (the arrows' spread below says tens of degrees).
    const auto vec = [](const nlohmann::json& j) {
        return glm::dvec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
    };
    EXPECT_LT(glm::length(vec(after["cpu"]["position"]) - vec(before["cpu"]["position"])), 0.01);
    const double turned = std::acos(std::clamp(glm::dot(vec(after["cpu"]["lights"][0]["V"]),
                                                        vec(before["cpu"]["lights"][0]["V"])),
                                               -1.0, 1.0)) *
                          180.0 / 3.14159265358979;
    EXPECT_LT(turned, 1.0) << "V turned with the camera: the viewer was not kept";
    std::map<std::string, double> angle;
    for (const auto& a : browser_->evaluate("phonglab.arrows()")) {
        const std::string letter = a["label"];
        if (letter == "H") continue;  // H lies between L and V by its definition
        angle[letter] = test::screenDegrees(a["from"][0].get<double>(), a["from"][1].get<double>(),
                                            a["tip"][0].get<double>(), a["tip"][1].get<double>());
    }
    ASSERT_EQ(angle.size(), 4u);
    test::expectPointApart(angle, 20.0);
    EXPECT_EQ(browser_->evaluate("document.getElementById('side-view').textContent"),
              "back to your view (O)");
    browser_->evaluate("document.getElementById('side-view').click(), 0");
    EXPECT_EQ(browser_->evaluate("phonglab.status().side_view"), false);
    EXPECT_EQ(browser_->evaluate("phonglab.status().note"), "back to your view");
    browser_->evaluate("phonglab.inspect(), 0");  // the arrows of the camera that is back
    const Image back = pixels();
    const ImageDifference d = compareImages(back, image);
    EXPECT_EQ(d.maxDiff, 0) << "the camera is not the one it was";
}

// The page reads no files: an OBJ mesh is refused by name, from the URL and from the panel, and
// the built-in cube is drawn.
// Your own chapter code on the page: the editors' program builds and draws, a compile error
// names its line (and marks it in the editor's gutter), and the page's check gives the CLI's
// verdict on the same files: the solution passes at the constants the CLI finds, a mutant
// fails with the mistake the CLI names.
TEST_F(WebPage, ThePagesCheckGivesTheCommandLinesVerdict) {
    const fs::path data = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/exercises";
    const auto read = test::fileText;
    const std::string vert = read(data / "phong.vert"), right = read(data / "phong.frag");
    std::string wrong = right;
    const std::string term = "reflect(-lightDir, norm)";
    wrong.replace(wrong.find(term), term.size(), "reflect(lightDir, norm)");
    const fs::path dir = test::freshTestFolder("web-check");
    std::ofstream(dir / "wrong.frag") << wrong;

    open("size=320x240");
    auto program = [&](const std::string& v, const std::string& f) {
        return browser_->evaluate("phonglab.program(" + nlohmann::json(v).dump() + ", " +
                                  nlohmann::json(f).dump() + ")");
    };
    // A compile error: the line named, and marked in the gutter.
    std::string broken = right;
    broken.replace(broken.find("float ambientStrength = 0.1;"), 28, "float ambientStrength = 0.1");
    const std::string error = program(vert, broken).get<std::string>();
    EXPECT_NE(error.find("fragment shader:16:"), std::string::npos) << error;
    // The line quoted is the learner's 16th, not the rewritten source's (one line longer).
    EXPECT_NE(error.find("| " + std::string("    vec3 ambient = ambientStrength * lightColor;")),
              std::string::npos)
        << error;
    EXPECT_EQ(browser_->evaluate("document.querySelector('#fragment-gutter span.error')"
                                 "?.textContent"),
              "16");

    for (const auto& [frag, file] :
         {std::pair(right, data / "phong.frag"), std::pair(wrong, dir / "wrong.frag")}) {
        ASSERT_EQ(program(vert, frag), "");
        const nlohmann::json page = nlohmann::json::parse(
            browser_->evaluate("JSON.stringify(phonglab.check('specular'))").get<std::string>());
        const test::ProcessResult r =
            test::runPhonglab({"check", "specular", "--vertex", (data / "phong.vert").string(),
                               "--fragment", file.string(), "--json"});
        const nlohmann::json cli = nlohmann::json::parse(r.out);
        EXPECT_EQ(page["passed"], cli["passed"]) << page.dump(1) << browser_->console();
        EXPECT_EQ(page["diagnosis"].is_null(), cli["diagnosis"].is_null());
        if (!cli["diagnosis"].is_null()) {
            EXPECT_EQ(page["diagnosis"]["mistake"], cli["diagnosis"]["mistake"]);
            EXPECT_EQ(page["diagnosis"]["mistake"], "reflect-sign");
            // The first wrong line, field by field (the file is the editor's name there),
            // the values to 3 significant digits.
            const nlohmann::json& pl = page["diagnosis"]["line"];
            const nlohmann::json& cl = cli["diagnosis"]["line"];
            ASSERT_TRUE(pl.is_object()) << page["diagnosis"].dump(1);
            EXPECT_EQ(pl["file"], "fragment shader");
            for (const char* k : {"line", "code", "variable", "relation"}) {
                EXPECT_EQ(pl[k], cl[k])
                    << k << page["diagnosis"].dump(1) << cli["diagnosis"].dump(1);
            }
            EXPECT_EQ(pl["line"], 25);
            // At the same pixel, the same values (the page's images may have their largest
            // difference elsewhere: its rasterizer is not llvmpipe).
            const bool samePixel =
                page["diagnosis"]["pixel"]["scene"] == cli["diagnosis"]["pixel"]["scene"] &&
                page["diagnosis"]["pixel"]["x"] == cli["diagnosis"]["pixel"]["x"] &&
                page["diagnosis"]["pixel"]["y"] == cli["diagnosis"]["pixel"]["y"];
            for (const char* k : {"yours", "expected"}) {
                if (!samePixel) continue;
                ASSERT_EQ(pl[k].size(), cl[k].size()) << k;
                for (std::size_t i = 0; i < cl[k].size(); ++i) {
                    const double c = cl[k][i].get<double>();
                    EXPECT_NEAR(pl[k][i].get<double>(), c, 5e-3 * std::max(1.0, std::fabs(c))) << k;
                }
            }
            EXPECT_EQ(browser_->evaluate("document.querySelector('#fragment-gutter span.wrong')"
                                         "?.textContent"),
                      "25");
        }
        for (const char* k : {"ambient", "diffuse", "specular", "shininess"}) {
            EXPECT_NEAR(page["found"][k].get<double>(), cli["found"][k].get<double>(), 0.011) << k;
        }
        EXPECT_NE(browser_->evaluate("document.getElementById('exercise-verdict').textContent")
                      .get<std::string>()
                      .find(cli["passed"].get<bool>() ? "PASSED" : "FAILED"),
                  std::string::npos);
    }
    // The chapter's own line `pow(max(dot(viewDir, reflectDir), 0.0), 32)`, an int where GLSL
    // ES has no conversion to float: printed from glslang's tree, it builds and passes.
    std::string chapters = right;
    chapters.replace(chapters.find("0.0), 32.0)"), 11, "0.0), 32)");
    ASSERT_EQ(program(vert, chapters), "");
    const nlohmann::json passed = nlohmann::json::parse(
        browser_->evaluate("JSON.stringify(phonglab.check('specular'))").get<std::string>());
    EXPECT_EQ(passed["passed"], true) << passed.dump(1);
    // The shortcuts learners take (a #define in pow, a macro that assigns, a ternary, an
    // assignment in a for header, int literals where floats are due): the
    // page's GLSL ES from the tree builds them, and they pass as on the command line.
    const std::string shortcuts = read(data / "shortcuts.frag");
    ASSERT_EQ(program(vert, shortcuts), "");
    const nlohmann::json shortcut = nlohmann::json::parse(
        browser_->evaluate("JSON.stringify(phonglab.check('specular'))").get<std::string>());
    EXPECT_EQ(shortcut["passed"], true) << shortcut.dump(1);
    // The starters are the command line's too.
    const fs::path started = dir / "started";
    ASSERT_EQ(test::runPhonglab({"exercise", "start", "gouraud", started.string()}).exitCode, 0);
    EXPECT_EQ(browser_->evaluate("phonglab.starter('gouraud').vertex"),
              read(started / "gouraud.vert"));
}

// Your program line by line on the page: a click of the inspect tool on the learner's drawing
// gives, under the editors, the table `explain --json` gives for the same scene and pixel
// (field by field, the values to the browser's rasterizer's precision), the vertex stage at the
// triangle's corners, and the first wrong line marked in the gutter.
TEST_F(WebPage, ThePagesLineTableIsExplainsTable) {
    const fs::path data = fs::path(PHONGLAB_SOURCE_DIR) / "tests/data/exercises";
    std::string wrong = test::fileText(data / "phong.frag");
    const std::string term = "normalize(lightPos - FragPos)";
    wrong.replace(wrong.find(term), term.size(), "normalize(FragPos - lightPos)");
    const fs::path dir = test::freshTestFolder("web-lines");
    std::ofstream(dir / "reversed.frag") << wrong;

    open("size=320x240");
    ASSERT_EQ(browser_->evaluate("phonglab.program(" +
                                 nlohmann::json(test::fileText(data / "phong.vert")).dump() + ", " +
                                 nlohmann::json(wrong).dump() + ")"),
              "");
    // I, then a left click on the cube, as real input events.
    for (const char* type : {"keyDown", "keyUp"}) {
        browser_->command(
            "Input.dispatchKeyEvent",
            {{"type", type}, {"key", "i"}, {"code", "KeyI"}, {"windowsVirtualKeyCode", 73}});
    }
    const int px = 100, py = 150;
    for (const char* type : {"mousePressed", "mouseReleased"}) {
        browser_->command("Input.dispatchMouseEvent",
                          {{"type", type},
                           {"x", px + 0.5},
                           {"y", py + 0.5},
                           {"button", "left"},
                           {"buttons", std::string(type) == "mousePressed" ? 1 : 0},
                           {"clickCount", 1}});
    }
    // The table is made just after the click (the page paints "following..." first).
    int rows = 0;
    for (int i = 0; i < 200 && rows == 0; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        rows = browser_->evaluate("document.querySelectorAll('#exercise-lines tr.first').length")
                   .get<int>();
    }
    ASSERT_EQ(rows, 1) << browser_->evaluate(
                              "document.getElementById('exercise-lines-head')"
                              ".textContent")
                       << browser_->console();
    const nlohmann::json page = nlohmann::json::parse(
        browser_->evaluate("JSON.stringify(phonglab.lines())").get<std::string>());
    ASSERT_FALSE(page.contains("error")) << page.dump(1);
    const std::string pixel =
        std::to_string(page["x"].get<int>()) + "," + std::to_string(page["y"].get<int>());
    const test::ProcessResult r = test::runPhonglab(
        {"explain", "--json", "--size", "320x240", "--pixel", pixel, "--vertex",
         (data / "phong.vert").string(), "--fragment", (dir / "reversed.frag").string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json cli = nlohmann::json::parse(r.out);
    EXPECT_EQ(page["images_pass"], cli["images_pass"]);
    EXPECT_EQ(page["first_wrong_line"]["line"], 19) << page["first_wrong_line"];
    EXPECT_EQ(page["first_wrong_line"]["line"], cli["first_wrong_line"]["line"]);
    EXPECT_EQ(page["first_wrong_line"]["file"], "fragment shader");
    const nlohmann::json& pv = page["variables"];
    const nlohmann::json& cv = cli["variables"];
    ASSERT_EQ(pv.size(), cv.size()) << pv.dump(1) << cv.dump(1);
    auto near = [](const nlohmann::json& a, const nlohmann::json& b, const std::string& what) {
        ASSERT_EQ(a.size(), b.size()) << what;
        for (std::size_t i = 0; i < b.size(); ++i) {
            const double c = b[i].get<double>();
            EXPECT_NEAR(a[i].get<double>(), c, 5e-3 * std::max(1.0, std::fabs(c))) << what;
        }
    };
    int corners = 0;
    for (std::size_t i = 0; i < cv.size(); ++i) {
        const std::string what =
            cv[i]["stage"].get<std::string>() + " " + cv[i]["variable"].get<std::string>();
        for (const char* k : {"stage", "line", "code", "variable", "quantity", "status",
                              "first_wrong", "follows_from", "part", "occurrence"}) {
            EXPECT_EQ(pv[i][k], cv[i][k]) << k << " of " << what;
        }
        near(pv[i]["yours"], cv[i]["yours"], what + " yours");
        near(pv[i]["expected"], cv[i]["expected"], what + " expected");
        ASSERT_EQ(pv[i]["corners"].size(), cv[i]["corners"].size()) << what;
        for (std::size_t k = 0; k < cv[i]["corners"].size(); ++k) {
            near(pv[i]["corners"][k]["yours"], cv[i]["corners"][k]["yours"], what + " corner");
            ++corners;
        }
    }
    EXPECT_GE(corners, 15);  // aPos, aNormal, FragPos, Normal, gl_Position at 3 corners
    // The table under the editors: the first wrong line's row, the corners' rows, the gutter.
    EXPECT_NE(browser_->evaluate("document.querySelector('#exercise-lines tr.first').textContent")
                  .get<std::string>()
                  .find("lightDir"),
              std::string::npos);
    EXPECT_GE(browser_->evaluate("document.querySelectorAll('#exercise-lines tr.corners').length")
                  .get<int>(),
              5);
    EXPECT_EQ(browser_->evaluate("document.querySelector('#fragment-gutter span.wrong')"
                                 "?.textContent"),
              "19");
}

// Every exercise on the page as on the command line: listed in the same order, the same battery
// (the scenes' names); each solution passes and each slip file fails with its slip named, as
// `check` gives them (tests/cli's CheckSolutions and CheckMapsSlip hold the command line to the
// same table, tests/support/exercise_cases.h). The browser's texture filter is not modelled
// (its arithmetic is its own), so the page's figures are printed, not held to the command
// line's margin.
TEST_F(WebPage, EverySolutionAndSlipHasTheCommandLinesVerdict) {
    const auto read = test::fileText;
    open("size=320x240");
    const nlohmann::json listed = nlohmann::json::parse(
        browser_
            ->evaluate("JSON.stringify([...document.getElementById('exercise-name').options]"
                       ".map((o) => o.value))")
            .get<std::string>());
    ASSERT_EQ(listed.size(), exerciseRows().size());
    for (std::size_t i = 0; i < exerciseRows().size(); ++i) {
        EXPECT_EQ(listed[i], std::string(exerciseRows()[i].name));
    }
    std::vector<test::ExerciseFiles> cases = test::exerciseSolutions();
    for (const test::ExerciseFiles& c : test::exerciseSlips()) cases.push_back(c);
    int worst = 0;
    double worstMean = 0.0;
    for (const test::ExerciseFiles& c : cases) {
        SCOPED_TRACE(std::string(c.name) + " (" + c.exercise + ")");
        const std::string built =
            browser_
                ->evaluate("phonglab.program(" + nlohmann::json(read(c.vert)).dump() + ", " +
                           nlohmann::json(read(c.frag)).dump() + ")")
                .get<std::string>();
        ASSERT_EQ(built, "");
        const nlohmann::json page =
            nlohmann::json::parse(browser_
                                      ->evaluate("JSON.stringify(phonglab.check(" +
                                                 nlohmann::json(c.exercise).dump() + "))")
                                      .get<std::string>());
        ASSERT_FALSE(page.contains("error")) << page.dump(1);
        const std::vector<BatteryScene> battery = exerciseBattery(exercise(c.exercise));
        ASSERT_EQ(page["scenes"].size(), battery.size());
        for (std::size_t i = 0; i < battery.size(); ++i) {
            EXPECT_EQ(page["scenes"][i]["name"], battery[i].name);
        }
        EXPECT_EQ(page["passed"].get<bool>(), c.named == nullptr) << page.dump(1);
        if (c.named == nullptr) {
            for (const nlohmann::json& scene : page["scenes"]) {
                worst = std::max(worst, scene["max"].get<int>());
                worstMean = std::max(worstMean, scene["mean"].get<double>());
            }
        } else if (*c.named != '\0' && std::string(c.name) != "materials_shininess") {
            EXPECT_NE(page["diagnosis"]["message"].get<std::string>().find(c.named),
                      std::string::npos)
                << page.dump(1);
        } else if (*c.named != '\0') {
            // pow(x, 0.6) near x = 0, where the browser's pow and the reference's part: the
            // slip's images are not the browser's there, so the page names the line (spec to the
            // power 0.218 where the shininess is 27.9) and not the slip.
            EXPECT_NE(page["diagnosis"]["message"].get<std::string>().find("material.shininess"),
                      std::string::npos)
                << page.dump(1);
        }
    }
    std::printf("the page's solutions: largest difference %d of 3, largest mean %.3f of 0.5\n",
                worst, worstMean);
}

// A reload never loses typed code: the two editors, the exercise, whether the program draws and
// the scene come back from the browser's storage; "Starter" is the way back to the starters.
TEST_F(WebPage, AReloadKeepsYourShadersExerciseAndScene) {
    open("size=320x240");
    const std::string vertex = test::fileText(test::kMapsVertex);
    std::string fragment = test::fileText(test::kExerciseData / "emission.frag");
    fragment += "// typed just now\n";
    browser_->evaluate(
        "(() => { const s = document.getElementById('exercise-name'); s.value = 'emission'; "
        "s.dispatchEvent(new Event('change')); })()");
    ASSERT_EQ(browser_
                  ->evaluate("phonglab.program(" + nlohmann::json(vertex).dump() + ", " +
                             nlohmann::json(fragment).dump() + ")")
                  .get<std::string>(),
              "");
    ASSERT_EQ(browser_->evaluate("phonglab.set('shininess', '8')"), "");
    const Image drawn = pixels();
    // Typed without Run: kept at the keystroke.
    browser_->evaluate(
        "(() => { const t = document.getElementById('fragment-source'); t.value += '// and this'; "
        "t.dispatchEvent(new Event('input')); })()");
    reopen("");
    const auto text = [&](int i) {
        return browser_
            ->evaluate(std::string("document.getElementById('") + (i == 0 ? "vertex" : "fragment") +
                       "-source').value")
            .get<std::string>();
    };
    EXPECT_EQ(text(0), vertex);
    EXPECT_EQ(text(1), fragment + "// and this");
    EXPECT_EQ(browser_->evaluate("document.getElementById('exercise-name').value"), "emission");
    EXPECT_NE(browser_->evaluate("phonglab.query()").get<std::string>().find("shininess=8"),
              std::string::npos)
        << browser_->evaluate("phonglab.query()");
    // The program draws again, as before the reload.
    EXPECT_LE(compareImages(pixels(), drawn).maxDiff, 1);
    // Back to the starters.
    browser_->evaluate("document.getElementById('exercise-starter').click()");
    const nlohmann::json starter = browser_->evaluate("phonglab.starter('emission')");
    EXPECT_EQ(text(0), starter["vertex"].get<std::string>());
    EXPECT_EQ(text(1), starter["fragment"].get<std::string>());
    reopen("");
    EXPECT_EQ(text(1), starter["fragment"].get<std::string>());
}

TEST_F(WebPage, AnObjMeshIsRefusedAndTheCubeDrawn) {
    open(
        "size=320x240&mesh=docs/models/blob.obj&ambient=0.2&camera=3.4,1.8,3.2&target=0.3,0.3,0.5");
    const nlohmann::json errors = nlohmann::json::parse(pageErrors());
    ASSERT_EQ(errors.size(), 1u) << errors.dump();
    EXPECT_EQ(errors[0]["parameter"], "mesh");
    EXPECT_NE(errors[0]["message"].get<std::string>().find("OBJ files are not read"),
              std::string::npos);
    const Scene cube = sceneFromArgs({"--size", "320x240", "--ambient", "0.2", "--camera",
                                      "3.4,1.8,3.2", "--target", "0.3,0.3,0.5"});
    EXPECT_TRUE(withinSpine(compareWithReference(pixels(), renderReference(cube))));
    const std::string refused = browser_->evaluate("phonglab.set('mesh', 'other.obj')");
    EXPECT_NE(refused.find("--mesh \"other.obj\""), std::string::npos) << refused;
    EXPECT_EQ(browser_->evaluate("phonglab.set('mesh', 'sphere:48')"), "");
}

// Holding W flies the camera forward, as in the desktop lab: the copied command's camera moves
// towards the target, and by no more than the time held allows.
TEST_F(WebPage, HoldingWFliesTheCamera) {
    open("size=320x240&camera=0,0,3&target=0,0,0");
    const auto key = [&](const char* type) {
        browser_->command(
            "Input.dispatchKeyEvent",
            {{"type", type}, {"key", "w"}, {"code", "KeyW"}, {"windowsVirtualKeyCode", 87}});
    };
    const double t0 = browser_->evaluate("performance.now()");
    key("keyDown");
    browser_->evaluate("new Promise((r) => setTimeout(r, 400))");
    key("keyUp");
    const double held = (browser_->evaluate("performance.now()").get<double>() - t0) / 1000.0;
    const Scene moved =
        sceneFromQuery(browser_->evaluate("phonglab.query()").get<std::string>()).scene;
    EXPECT_NEAR(moved.camera.position.x, 0.0f, 1e-4f);
    EXPECT_NEAR(moved.camera.position.y, 0.0f, 1e-4f);
    // 2.5 units a second (CameraController::kSpeed) while held: 0.4 s at least, less the last
    // frame's share (a frame's step is at most 0.25 s); at most the time between the events and
    // one frame that began before them. (On a loaded machine the events are a second apart.)
    const double movedBy = 3.0 - moved.camera.position.z;
    EXPECT_GE(movedBy, 2.5 * (0.4 - 0.25));
    EXPECT_LE(movedBy, 2.5 * (held + 0.25)) << "held " << held << " s";
}

// The Screenshot and Save scene buttons download what they say: the canvas as a PNG, and the
// scene file `render --scene` reads.
TEST_F(WebPage, TheButtonsDownloadTheCanvasAndTheSceneFile) {
    const Scene scene = test::sceneNamed("blinn_view");
    open(queryFor(scene));
    const fs::path dir = test::freshTestFolder("web-downloads");
    browser_->command("Browser.setDownloadBehavior",
                      {{"behavior", "allow"}, {"downloadPath", dir.string()}});
    browser_->evaluate("document.getElementById('screenshot').click()");
    browser_->evaluate("document.getElementById('save-scene').click()");
    auto find = [&](const std::string& ext) -> fs::path {
        for (int i = 0; i < 100; ++i) {
            for (const auto& e : fs::directory_iterator(dir)) {
                if (e.path().extension() == ext) return e.path();
            }
            browser_->evaluate("new Promise((r) => setTimeout(r, 50))");
        }
        return {};
    };
    const fs::path png = find(".png");
    const fs::path json = find(".json");
    ASSERT_FALSE(png.empty()) << "no PNG downloaded into " << dir;
    ASSERT_FALSE(json.empty()) << "no scene file downloaded into " << dir;
    EXPECT_EQ(png.filename().string().rfind("phonglab-", 0), 0u) << png;
    const Image shot = readPng(png);
    const ImageDifference d = compareImages(shot, pixels());
    EXPECT_EQ(d.maxDiff, 0) << test::writeArtifacts("web-download", shot, pixels());
    EXPECT_EQ(flagsFor(loadSceneFile(json)), flagsFor(scene));
}

// Once loaded, the page works without its server (the service worker's copies).
TEST_F(WebPage, ThePageWorksOfflineOnceLoaded) {
    auto own = std::make_unique<test::StaticServer>(PHONGLAB_WEB_DIR);
    const std::string url = own->url() + "index.html?size=320x240&shading=gouraud";
    browser_->open(url, "window.phonglab && phonglab.ready");
    // The worker has cached the page's files and controls it.
    browser_->evaluate(
        "navigator.serviceWorker.ready.then(() => new Promise((r) => {"
        " if (navigator.serviceWorker.controller) r(); else"
        " navigator.serviceWorker.addEventListener('controllerchange', r); }))");
    const Image online = pixels();
    own.reset();  // the server is gone
    browser_->open(url, "window.phonglab && phonglab.ready");
    EXPECT_EQ(compareImages(pixels(), online).maxDiff, 0);
    EXPECT_EQ(browser_->evaluate("phonglab.status().shading").get<std::string>(),
              describe(sceneFromArgs({"--shading", "gouraud"}).shading));
}

// Where the browser has EXT_disjoint_timer_query_webgl2 the page shows the draw's GPU time.
TEST_F(WebPage, GpuTimesComeFromTheTimerExtensionWhereThereIsOne) {
    open("size=320x240");
    const bool has = browser_->evaluate(
        "document.createElement('canvas').getContext('webgl2')"
        ".getExtension('EXT_disjoint_timer_query_webgl2') !== null");
    browser_->evaluate("new Promise((r) => setTimeout(r, 500))");  // frames, and their queries
    const double gpu = browser_->evaluate("phonglab.status().gpu_ms");
    if (has) {
        EXPECT_GT(gpu, 0.0);
    } else {
        EXPECT_LT(gpu, 0.0);  // "not known", never a made-up figure
    }
}

TEST_F(WebPage, ABadParameterIsNamedOnThePageAndTheRestApply) {
    open("size=320x240&shininess=-3&ambient=0.3&shinyness=4&camera=3.4,1.8,3.2&target=0.3,0.3,0.5");
    const nlohmann::json errors = nlohmann::json::parse(pageErrors());
    ASSERT_EQ(errors.size(), 2u) << errors.dump();
    EXPECT_EQ(errors[0]["parameter"], "shininess");
    EXPECT_NE(errors[0]["message"].get<std::string>().find("expected a number in (0, 4096]"),
              std::string::npos);
    EXPECT_NE(errors[1]["message"].get<std::string>().find("did you mean shininess?"),
              std::string::npos);
    // Shown to the reader, each naming its parameter.
    EXPECT_EQ(browser_->evaluate("document.querySelectorAll('#errors li').length"), 2);
    EXPECT_EQ(browser_->evaluate("document.querySelector('#errors li').dataset.parameter"),
              "shininess");
    // The page still works with the rest: the image is the reference's with ambient 0.3.
    const Image actual = pixels();
    Scene expected = sceneFromArgs({"--size", "320x240", "--ambient", "0.3", "--camera",
                                    "3.4,1.8,3.2", "--target", "0.3,0.3,0.5"});
    EXPECT_TRUE(withinSpine(compareWithReference(actual, renderReference(expected))));
    Scene wrong = expected;
    wrong.materials[0].ambient = 0.5f;  // the default: a page that dropped every parameter
    EXPECT_FALSE(withinSpine(compareWithReference(actual, renderReference(wrong))));
}

// A name or value that is not UTF-8 once decoded (%FF) is a bad parameter like any other:
// named on the page, the rest applied, the page alive (it died with "Uncaught (in promise)"
// and a black canvas when the message was turned into JSON).
TEST_F(WebPage, BytesThatAreNotUtf8AreNamedAndThePageLives) {
    const Scene expected = sceneFromArgs({"--size", "320x240", "--ambient", "0.3", "--camera",
                                          "3.4,1.8,3.2", "--target", "0.3,0.3,0.5"});
    open("size=320x240&shininess=%FF&ambient=0.3&camera=3.4,1.8,3.2&target=0.3,0.3,0.5");
    nlohmann::json errors = nlohmann::json::parse(pageErrors());
    ASSERT_EQ(errors.size(), 1u) << errors.dump();
    EXPECT_EQ(errors[0]["parameter"], "shininess");
    // The byte is shown as what it is, \xFF.
    EXPECT_NE(errors[0]["message"].get<std::string>().find("--shininess \"\\xFF\""),
              std::string::npos)
        << errors.dump();
    EXPECT_TRUE(withinSpine(compareWithReference(pixels(), renderReference(expected))));

    // A parameter name of that byte: refused by name, the rest applied.
    open("size=320x240&%FF=1&ambient=0.3&camera=3.4,1.8,3.2&target=0.3,0.3,0.5");
    errors = nlohmann::json::parse(pageErrors());
    ASSERT_EQ(errors.size(), 1u) << errors.dump();
    EXPECT_EQ(errors[0]["parameter"], "\xEF\xBF\xBD");
    EXPECT_TRUE(withinSpine(compareWithReference(pixels(), renderReference(expected))));

    // The page's own key with that value: the canvas alone, drawn (it was a blank page).
    open("size=320x240&hide-panel=%FF&ambient=0.3&camera=3.4,1.8,3.2&target=0.3,0.3,0.5");
    EXPECT_EQ(pageErrors(), "[]");
    EXPECT_EQ(browser_->evaluate("getComputedStyle(document.getElementById('panel')).display"),
              "none");
    EXPECT_TRUE(withinSpine(compareWithReference(pixels(), renderReference(expected))));
}

// A NUL in a value had cut the message short (--shininess "3); a 100 KB value had been echoed
// whole. Both are bad parameters, named, shown whole or cut with their length, the rest applied.
TEST_F(WebPage, ANulOrAHugeValueIsShownEscapedOrCut) {
    const Scene expected = sceneFromArgs({"--size", "320x240", "--ambient", "0.3", "--camera",
                                          "3.4,1.8,3.2", "--target", "0.3,0.3,0.5"});
    open("size=320x240&shininess=3%00abc&ambient=0.3&camera=3.4,1.8,3.2&target=0.3,0.3,0.5");
    nlohmann::json errors = nlohmann::json::parse(pageErrors());
    ASSERT_EQ(errors.size(), 1u) << errors.dump();
    EXPECT_EQ(errors[0]["parameter"], "shininess");
    EXPECT_NE(errors[0]["message"].get<std::string>().find("--shininess \"3\\x00abc\": expected"),
              std::string::npos)
        << errors.dump();
    EXPECT_TRUE(withinSpine(compareWithReference(pixels(), renderReference(expected))));

    open("size=320x240&shininess=" + std::string(100000, '7') +
         "&ambient=0.3&camera=3.4,1.8,3.2&target=0.3,0.3,0.5");
    errors = nlohmann::json::parse(pageErrors());
    ASSERT_EQ(errors.size(), 1u) << errors.dump().substr(0, 500);
    const std::string message = errors[0]["message"];
    EXPECT_LT(message.size(), 500u) << message.substr(0, 500);
    EXPECT_NE(message.find("(100000 bytes in all)"), std::string::npos) << message.substr(0, 500);
    EXPECT_TRUE(withinSpine(compareWithReference(pixels(), renderReference(expected))));
}

// The page prints numbers as the lab does (the far plane "100", once "1e+02"), and exercise 1's
// row has the lab's play/pause and time slider (it had a field reading "none" and no way to play).
TEST_F(WebPage, NumbersAndExerciseOnesClockAreTheLabs) {
    open("size=320x240");
    EXPECT_EQ(browser_->evaluate("document.querySelector('.row[data-parameter=far] input').value"),
              "100");
    EXPECT_EQ(browser_->evaluate("document.querySelector('.row[data-parameter=fov] "
                                 "input[type=text]').value"),
              "45");
    EXPECT_EQ(browser_->evaluate("phonglab.status().animating"), false);
    browser_->evaluate("document.querySelector('.row[data-parameter=time] button.play').click()");
    EXPECT_EQ(browser_->evaluate("phonglab.status().animating"), true);
    EXPECT_EQ(browser_->evaluate("document.querySelector('.row[data-parameter=time] "
                                 "button.play').textContent"),
              "pause");
    // The clock runs with the page's frames: the time grows, its field and slider follow.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    double t = 0.0;
    while (std::chrono::steady_clock::now() < deadline && t <= 0.2) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        t = browser_->evaluate("phonglab.status().time").get<double>();
    }
    EXPECT_GT(t, 0.2) << "the light's clock did not run";
    const std::string field =
        browser_
            ->evaluate(
                "document.querySelector('.row[data-parameter=time] input[type=text]')"
                ".value")
            .get<std::string>();
    EXPECT_NE(field, "none");
    EXPECT_GT(std::stod(field), 0.0) << field;
    EXPECT_GT(std::stod(browser_
                            ->evaluate("document.querySelector('.row[data-parameter=time] "
                                       "input[type=range]').value")
                            .get<std::string>()),
              0.0);
    browser_->evaluate("document.querySelector('.row[data-parameter=time] button.play').click()");
    EXPECT_EQ(browser_->evaluate("phonglab.status().animating"), false);
}

TEST_F(WebPage, APanelControlChangesTheImage) {
    const Scene start = test::sceneNamed("large_highlight_phong");
    open(queryFor(start));
    // The panel's radio button, clicked as a reader would: the page's own event handlers.
    browser_->evaluate(
        "document.querySelector('.row[data-parameter=shading] input[value=gouraud]').click()");
    Scene gouraud = start;
    test::useShading(gouraud, "gouraud");
    const Image after = pixels();
    EXPECT_TRUE(withinSpine(compareWithReference(after, renderReference(gouraud))));
    EXPECT_FALSE(withinSpine(compareWithReference(after, renderReference(start))));
    // A slider: the ambient strength, through its input event.
    browser_->evaluate(
        "(() => { const r = document.querySelector('.row[data-parameter=ambient] "
        "input[type=range]'); r.value = 0.1; r.dispatchEvent(new Event('input')); })()");
    gouraud.materials[0].ambient = 0.1f;
    EXPECT_TRUE(withinSpine(compareWithReference(pixels(), renderReference(gouraud))));
    EXPECT_EQ(browser_->evaluate("phonglab.command()").get<std::string>(),
              *renderCommandFor(gouraud, "phonglab.png"));
}

TEST_F(WebPage, TheLabsKeysWorkThroughRealKeyEvents) {
    const Scene start = test::sceneNamed("phong_world");
    open(queryFor(start));
    // "2": gouraud; "V": view space; as the browser delivers key presses.
    for (const auto& [key, code, vk] : {std::tuple{"2", "Digit2", 50}, {"v", "KeyV", 86}}) {
        for (const char* type : {"keyDown", "keyUp"}) {
            browser_->command(
                "Input.dispatchKeyEvent",
                {{"type", type}, {"key", key}, {"code", code}, {"windowsVirtualKeyCode", vk}});
        }
    }
    Scene expected = start;
    test::useShading(expected, "gouraud");
    expected.shading.space = LightingSpace::View;
    EXPECT_EQ(browser_->evaluate("phonglab.status().shading").get<std::string>(),
              describe(expected.shading));
    EXPECT_TRUE(withinSpine(compareWithReference(pixels(), renderReference(expected))));
}

TEST_F(WebPage, TheCopiedCommandReproducesTheCanvasWithRender) {
    const Scene scene = test::sceneNamed("sphere_blinn_low_shininess");
    open(queryFor(scene));
    browser_->evaluate("document.getElementById('copy-command').click()");
    const std::string shown = browser_->evaluate("document.getElementById('command').textContent");
    const std::string command = browser_->evaluate("phonglab.command()");
    EXPECT_EQ(shown.rfind(command, 0), 0u) << shown;
    ASSERT_EQ(command.rfind("phonglab render -o phonglab.png ", 0), 0u) << command;
    // Run it, with the output in a test folder.
    std::vector<std::string> args;
    std::istringstream words(command.substr(std::string("phonglab ").size()));
    for (std::string w; words >> w;) args.push_back(w);
    const fs::path out = test::freshTestFolder("web-copied-command") / "phonglab.png";
    args[2] = out.string();
    const auto r = test::runPhonglab(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Image rendered = readPng(out);
    const Image canvas = pixels();
    ASSERT_EQ(rendered.width(), canvas.width());
    ASSERT_EQ(rendered.height(), canvas.height());
    // Two drivers (llvmpipe, SwiftShader) draw the same math: inside the surfaces they agree
    // within the reference thresholds, as each does with the reference.
    const ReferenceImage ref = renderReference(scene);
    const auto mask = interiorMask(ref, SurfaceKind::Object);
    const ImageDifference d = compareImages(canvas, rendered, mask);
    EXPECT_GT(d.pixels, 3000u);
    if (d.maxDiff > test::kObjectTolerance.maxDiff ||
        d.worstMean() > test::kObjectTolerance.meanDiff) {
        ADD_FAILURE() << "canvas vs render: max " << d.maxDiff << " mean " << d.worstMean()
                      << " images in "
                      << test::writeArtifacts("web-copied-command", canvas, rendered, mask);
    }
    // Everywhere, edges included, nearly every pixel agrees.
    EXPECT_LT(pixelsOver(canvas, rendered, 3), static_cast<std::size_t>(canvas.width()) * 2);
}

TEST_F(WebPage, ScenesSaveAndOpenAsTheSameFiles) {
    const Scene scene = test::sceneNamed("colours_and_strengths");
    open(queryFor(scene));
    // What "Save scene" downloads is the scene file render --scene reads.
    const std::string saved = browser_->evaluate("phonglab.sceneJson()");
    EXPECT_EQ(flagsFor(parseSceneText(saved, "saved.json")), flagsFor(scene));
    // Opening one: a good file replaces the scene, a bad one says where and keeps it.
    Scene other = scene;
    other.materials[0].shininess = 7.0f;
    const nlohmann::json text = sceneJsonText(other);
    EXPECT_EQ(browser_->evaluate("phonglab.loadScene(" + text.dump() + ", 'other.json')"), "");
    EXPECT_EQ(browser_->evaluate("phonglab.command()").get<std::string>(),
              *renderCommandFor(other, "phonglab.png"));
    std::string broken = sceneJsonText(other);
    const std::size_t at = broken.find("\"shininess\": 7");
    ASSERT_NE(at, std::string::npos) << broken;
    broken.replace(at, std::string("\"shininess\": 7").size(), "\"shininess\": -1");
    const std::string bad =
        browser_->evaluate("phonglab.loadScene(" + nlohmann::json(broken).dump() + ", 'bad.json')");
    EXPECT_NE(bad.find("bad.json"), std::string::npos) << bad;
    EXPECT_NE(bad.find("shininess"), std::string::npos) << bad;
    EXPECT_EQ(browser_->evaluate("phonglab.command()").get<std::string>(),
              *renderCommandFor(other, "phonglab.png"));
}

TEST_F(WebPage, WithTheHiddenPanelAScreenshotOfThePageIsTheRender) {
    const Scene scene = test::sceneNamed("phong_world");
    open(queryFor(scene) + "&hide-panel=1");
    const Image canvas = pixels();
    // The page's top-left corner, the scene's size, in CSS pixels: the browser's own capture.
    const nlohmann::json shot = browser_->command(
        "Page.captureScreenshot",
        {{"format", "png"},
         {"clip",
          {{"x", 0}, {"y", 0}, {"width", scene.width}, {"height", scene.height}, {"scale", 1}}}});
    const fs::path file = test::freshTestFolder("web-screenshot") / "page.png";
    {
        std::ofstream f(file, std::ios::binary);
        f << base64Decode(shot["data"].get<std::string>());
    }
    const Image page = readPng(file);
    ASSERT_EQ(page.width(), scene.width);
    ASSERT_EQ(page.height(), scene.height);
    const ImageDifference d = compareImages(page, canvas);
    EXPECT_LE(d.maxDiff, 1) << test::writeArtifacts("web-screenshot", page, canvas);
    EXPECT_EQ(browser_->evaluate("getComputedStyle(document.getElementById('panel')).display"),
              "none");
}

// The view's gestures as the window's test runs them (tests/support/view_gestures.h), with real
// pointer events: a click picks on its release, a press moved 3 pixels still picks, a drag
// The panel's headings in the lab model's order and words (lab/panel_sections.h), as the
// window's sections are (tests/e2e); the inspect and exercise sections are the page's boxes
// above the form, its stats the status line.
TEST_F(WebPage, ThePanelsHeadingsAreTheLabModelsSections) {
    open("size=400x300");
    const nlohmann::json shown = browser_->evaluate(
        "[...document.querySelectorAll('#controls h2[data-section]')].map(h => "
        "[h.dataset.section, h.textContent])");
    std::vector<std::pair<std::string, std::string>> want;
    for (const PanelSectionRow& row : kPanelSections) {
        if (row.section == PanelSection::Inspect || row.section == PanelSection::Exercise ||
            row.section == PanelSection::Stats) {
            continue;
        }
        want.emplace_back(std::string(row.name), std::string(row.title));
    }
    ASSERT_EQ(shown.size(), want.size()) << shown.dump();
    for (std::size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(shown[i][0], want[i].first);
        EXPECT_EQ(shown[i][1], want[i].second);
    }
    // Each scene parameter's row is under its section's heading: the grid's in Objects.
    const nlohmann::json gridSection = browser_->evaluate(
        "(() => { let h = document.querySelector('[data-parameter=\"grid\"]'); "
        "while (h && !(h.tagName === 'H2' && h.dataset.section)) h = h.previousElementSibling; "
        "return h ? h.dataset.section : ''; })()");
    EXPECT_EQ(gridSection, "objects");
}

// The keys and the notes they give, as the window's test runs them (tests/support/
// lab_note_cases.h), with real DevTools key events; then a map the page cannot read, as the
// window's panel refuses one.
TEST_F(WebPage, TheKeysAndNotesSayWhatTheWindowsSay) {
    auto key = [&](const std::string& k) {
        const bool digit = k[0] >= '0' && k[0] <= '9';
        const std::string code =
            digit ? "Digit" + k : "Key" + std::string(1, static_cast<char>(std::toupper(k[0])));
        const int vk = std::toupper(k[0]);
        for (const char* type : {"keyDown", "keyUp"}) {
            browser_->command(
                "Input.dispatchKeyEvent",
                {{"type", type}, {"key", k}, {"code", code}, {"windowsVirtualKeyCode", vk}});
        }
    };
    std::string scene = "(none)";
    for (const test::KeyNoteCase& c : test::keyNoteCases()) {
        SCOPED_TRACE(c.name);
        if (scene != c.scene) {
            open("size=400x300");
            const std::string demo = c.scene;
            if (!demo.empty()) {
                // The window's --scene demo:NAME: the page opens the demo in place.
                ASSERT_EQ(demo.rfind("demo:", 0), 0u);
                EXPECT_EQ(browser_->evaluate("phonglab.demo('" + demo.substr(5) + "')"), "");
            }
            scene = c.scene;
        } else {
            key("r");
        }
        for (const char* k : c.keys) key(k);
        const nlohmann::json status = browser_->evaluate("phonglab.status()");
        EXPECT_EQ(status["shading"], c.shading);
        const std::string note = status["note"];
        if (c.noteHas.empty()) {
            EXPECT_EQ(note, "");
        }
        for (const char* has : c.noteHas) EXPECT_NE(note.find(has), std::string::npos) << note;
        if (*c.noteHasNot != '\0') {
            EXPECT_EQ(note.find(c.noteHasNot), std::string::npos) << note;
        }
    }
    open("size=400x300");
    const nlohmann::json taken = browser_->evaluate(std::string("phonglab.set('specular-map', '") +
                                                    test::kUnreadableMap + "')");
    const nlohmann::json status = browser_->evaluate("phonglab.status()");
    const std::string error = status["map_error"];
    for (const std::string& has : test::unreadableMapErrorHas()) {
        EXPECT_NE(error.find(has), std::string::npos) << error;
    }
    EXPECT_NE(taken.get<std::string>(), "") << "the set is refused with the map's problem";
    const nlohmann::json values = browser_->evaluate("phonglab.sceneJson()");
    EXPECT_EQ(values.get<std::string>().find(test::kUnreadableMap), std::string::npos)
        << "the slot keeps what it had";
}

// orbits (the inspect tool's too) and picks nothing, a drag of the divider moves it alone.
TEST_F(WebPage, TheViewsGesturesDoWhatTheWindowsDo) {
    open("size=400x300");
    auto key = [&](const char* k, const char* code, int vk) {
        for (const char* type : {"keyDown", "keyUp"}) {
            browser_->command(
                "Input.dispatchKeyEvent",
                {{"type", type}, {"key", k}, {"code", code}, {"windowsVirtualKeyCode", vk}});
        }
    };
    auto frames = [&] {
        browser_->evaluate(
            "new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))");
    };
    key("c", "KeyC", 67);  // orbit: the left button turns the camera
    bool inspectTool = false, split = false;
    for (const test::ViewGestureCase& c : test::viewGestureCases()) {
        SCOPED_TRACE(c.name);
        key("r", "KeyR", 82);  // the chapter's camera, nothing inspected
        if (c.inspectTool != inspectTool) key("i", "KeyI", 73);
        if (c.split != split) key("b", "KeyB", 66);
        inspectTool = c.inspectTool;
        split = c.split;
        frames();
        const nlohmann::json before = browser_->evaluate("phonglab.status()");
        ASSERT_EQ(before["inspect_tool"], c.inspectTool);
        ASSERT_EQ(before["split"], c.split);
        const int divider = static_cast<int>(
            std::lround(before["split_divider"].get<double>() * before["width"].get<double>()));
        auto at = [&](const test::GesturePoint& p) {
            return std::pair(p.x + (p.fromDivider ? divider : 0) + 0.5, p.y + 0.5);
        };
        for (std::size_t i = 0; i < c.path.size(); ++i) {
            const auto [x, y] = at(c.path[i]);
            const bool last = i + 1 == c.path.size();
            const char* type = i == 0 ? "mousePressed" : "mouseMoved";
            browser_->command("Input.dispatchMouseEvent", {{"type", type},
                                                           {"x", x},
                                                           {"y", y},
                                                           {"button", "left"},
                                                           {"buttons", 1},
                                                           {"clickCount", 1}});
            frames();
            if (last) {
                browser_->command("Input.dispatchMouseEvent", {{"type", "mouseReleased"},
                                                               {"x", x},
                                                               {"y", y},
                                                               {"button", "left"},
                                                               {"buttons", 0},
                                                               {"clickCount", 1}});
                frames();
            }
        }
        const nlohmann::json after = browser_->evaluate("phonglab.status()");
        const nlohmann::json inspected = browser_->evaluate("phonglab.inspect()");
        EXPECT_EQ(inspected.contains("cpu"), c.picks) << inspected.dump();
        if (c.picks && inspected.contains("cpu")) {
            EXPECT_EQ(inspected["x"], c.path[0].x);
            EXPECT_EQ(inspected["y"], c.path[0].y);
        }
        EXPECT_EQ(after["camera"] != before["camera"], c.orbits)
            << before["camera"] << " then " << after["camera"];
        const int moved = static_cast<int>(
            std::lround(after["split_divider"].get<double>() * after["width"].get<double>()));
        if (c.movesDivider) {
            EXPECT_NEAR(moved, static_cast<int>(at(c.path.back()).first), 1);
        } else {
            EXPECT_EQ(moved, divider);
        }
    }
}

}  // namespace
}  // namespace phonglab
