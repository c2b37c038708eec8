// The Lighting maps chapter's diffuse, specular and emission maps on a real GL driver, against
// the CPU reference that samples them itself (image/texture_sampler): on the cube, the sphere
// and an OBJ file's own texture coordinates, near (magnified), at the chapter's distance and far
// (minified over several mip levels), with each filter; each map alone, the maps' views, a grid
// of tinted copies, two materials with different maps in one frame, and the naive path.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "geometry/triangle_soup.h"
#include "gl/gl_fixture.h"
#include "gl/gl_reference.h"
#include "image/builtin_maps.h"
#include "image/image_compare.h"
#include "image/png_io.h"
#include "image/texture_sampler.h"
#include "io/mesh_library.h"
#include "render/render_image.h"
#include "scene/scene_flags.h"
#include "support/blob_obj.h"
#include "support/reference_check.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

using test::describe;

// The bumpy sphere with its own vt, written once a test process (ctest runs cases in parallel).
const std::filesystem::path& texturedObj() {
    struct File {
        std::filesystem::path dir;
        File() : dir(test::freshTestFolder("lighting_maps_" + std::to_string(::getpid()))) {
            test::writeBlobObj(dir / "blob.obj", 48, true, true);
        }
        ~File() {
            std::error_code ec;
            std::filesystem::remove_all(dir, ec);
        }
    };
    static const File file;
    static const std::filesystem::path path = file.dir / "blob.obj";
    return path;
}

struct Distance {
    const char* name;
    float away;  // the camera's distance from the object's centre
};
constexpr Distance kNear{"near", 0.95f}, kChapter{"chapter", 3.0f}, kFar{"far", 9.0f};

// The chapter's three maps (the built-in crate) on `mesh`, seen from `away`, a point light
// beside the camera so the specular map's steel shines.
Scene mapScene(const std::string& mesh, float away, TextureFilter filter,
               const std::vector<std::string>& extra = {}) {
    const glm::vec3 eye = glm::normalize(glm::vec3(0.7f, 0.5f, 1.0f)) * away;
    std::vector<std::string> args = {
        "--size",
        "240x180",
        "--mesh",
        mesh,
        "--camera",
        std::to_string(eye.x) + "," + std::to_string(eye.y) + "," + std::to_string(eye.z),
        "--target",
        "0,0,0",
        "--light",
        "point:position=0.6,1.2,2.4",
        "--ambient",
        "0.2",
        "--diffuse",
        "0.8",
        "--specular",
        "1",
        "--shininess",
        "64",
        "--diffuse-map",
        "builtin:crate",
        "--specular-map",
        "builtin:crate-specular",
        "--emission-map",
        "builtin:crate-emission",
        "--filter",
        std::string(kTextureFilterNames[static_cast<std::size_t>(filter)])};
    args.insert(args.end(), extra.begin(), extra.end());
    Scene s = sceneFromArgs(args);
    s.lightCubes = false;
    s.camera.nearPlane = 0.05f;
    return s;
}

// GL's image against the reference's, with OBJ files read (MeshLibrary) on both sides.
test::ReferenceComparison matches(const Scene& scene, const std::string& name,
                                  RendererOptions options = {}, Image* drawn = nullptr) {
    MeshLibrary meshes;
    SceneRenderer renderer(ShaderLibrary::fromEnvironment(), options, meshes.source());
    const Image actual = renderImage(renderer, scene);
    const ReferenceImage expected = renderReference(scene, meshes.source());
    const ReferenceComparison c = compareWithReference(actual, expected);
    if (!withinSpine(c)) {
        ADD_FAILURE() << name << ": " << describe(c) << " images in "
                      << test::writeArtifacts(name, actual, expected.color);
    }
    if (drawn != nullptr) *drawn = actual;
    return c;
}

// The levels of detail the reference sampled at, over the object's pixels: lowest and highest.
std::pair<float, float> lodRange(const Scene& scene) {
    MeshLibrary meshes;
    const ReferenceRenderer reference(scene, meshes.source());
    const MipChain chain(*builtinMap("crate"));
    float lo = 1e9f, hi = -1e9f;
    for (int y = 0; y < scene.height; y += 3) {
        for (int x = 0; x < scene.width; x += 3) {
            const auto hit = reference.trace(x, y);
            if (!hit || hit->maps == 0) continue;
            const float lod = levelOfDetail(chain, hit->uvDerivatives);
            lo = std::min(lo, lod);
            hi = std::max(hi, lod);
        }
    }
    return {lo, hi};
}

struct MapCase {
    std::string name;
    std::string mesh;
    Distance distance;
    TextureFilter filter;
};
void PrintTo(const MapCase& c, std::ostream* os) {
    *os << c.name;
}

class LightingMaps : public test::GlTestWithParam<MapCase> {};

TEST_P(LightingMaps, TheMappedObjectMatchesTheReference) {
    const MapCase& c = GetParam();
    const Scene scene = mapScene(c.mesh, c.distance.away, c.filter);
    Image drawn;
    const auto cmp = matches(scene, "maps-" + c.name, {}, &drawn);
    // The far object is a few hundred pixels; the others thousands.
    EXPECT_GT(cmp.object.pixels, c.distance.away > 5.0f ? 150u : 2500u) << describe(cmp);

    // On llvmpipe the reference models its 8-bit filter (fixed-point weights, each lerp
    // rounded): fewer than half the pixels a float filter's reference has off by a step are.
    if (samplerModel() == SamplerModel::Llvmpipe && c.filter != TextureFilter::Nearest) {
        MeshLibrary meshes;
        const ReferenceImage modelled = renderReference(scene, meshes.source());
        const std::vector<bool> mask = interiorMask(modelled, SurfaceKind::Object, false);
        setSamplerModel(SamplerModel::Float);
        const ReferenceImage floated = renderReference(scene, meshes.source());
        setSamplerModel(SamplerModel::Llvmpipe);
        const std::size_t off = pixelsOver(drawn, modelled.color, 0, mask);
        const std::size_t floats = pixelsOver(drawn, floated.color, 0, mask);
        EXPECT_LT(2 * off, floats) << off << " pixels off, " << floats << " with floats";
    }

    // The maps are really there: without them the image is another.
    Scene plain = scene;
    plain.materials[0].maps = {};
    MeshLibrary meshes;
    SceneRenderer other(ShaderLibrary::fromEnvironment(), {}, meshes.source());
    EXPECT_GT(compareImages(renderImage(other, plain), drawn).maxDiff, 60) << c.name;

    // Near, the map is magnified; far, minified by three levels and more: the mip levels are
    // really exercised, not only level 0.
    const auto [lo, hi] = lodRange(scene);
    if (c.distance.away < 2.0f) {
        EXPECT_LT(lo, 0.0f) << c.name;
    }
    if (c.distance.away > 5.0f) {
        EXPECT_GT(hi, 3.0f) << c.name;
    }
}

std::vector<MapCase> mapCases() {
    std::vector<MapCase> out;
    const std::pair<std::string, std::string> meshes[] = {
        {"cube", "cube"}, {"sphere", "sphere"}, {"obj", texturedObj().string()}};
    for (const auto& [name, mesh] : meshes) {
        for (const Distance& d : {kNear, kChapter, kFar}) {
            for (std::size_t f = 0; f < kTextureFilterNames.size(); ++f) {
                out.push_back({name + "_" + d.name + "_" + std::string(kTextureFilterNames[f]),
                               mesh, d, static_cast<TextureFilter>(f)});
            }
        }
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Cases, LightingMaps, ::testing::ValuesIn(mapCases()),
                         [](const auto& p) { return p.param.name; });

class LightingMapsScene : public test::GlTest {};

// Each map alone, so that one sampled on the wrong unit or a texel in the wrong term shows:
// the three images differ from one another and each matches the reference.
TEST_F(LightingMapsScene, EachMapAloneMatchesTheReference) {
    std::vector<Image> images;
    for (std::size_t slot = 0; slot < kMapSlotNames.size(); ++slot) {
        Scene s = mapScene("sphere", kChapter.away, TextureFilter::Mipmap);
        for (std::size_t other = 0; other < kMapSlotNames.size(); ++other) {
            if (other != slot) s.materials[0].maps[other].clear();
        }
        Image drawn;
        (void)matches(s, "maps-alone-" + std::string(kMapSlotNames[slot]), {}, &drawn);
        images.push_back(drawn);
    }
    for (std::size_t a = 0; a < images.size(); ++a) {
        for (std::size_t b = a + 1; b < images.size(); ++b) {
            EXPECT_GT(compareImages(images[a], images[b]).maxDiff, 40)
                << kMapSlotNames[a] << " and " << kMapSlotNames[b];
        }
    }
}

// The maps' views show what the shading read: the uv, each map's texel and the emission.
TEST_F(LightingMapsScene, TheMapsViewsMatchTheReference) {
    for (const char* view : {"uv", "diffuse-map", "specular-map", "emission"}) {
        const Scene s = mapScene("sphere", kChapter.away, TextureFilter::Mipmap, {"--view", view});
        const auto c = matches(s, std::string("maps-view-") + view);
        EXPECT_GT(c.object.pixels, 2500u) << view;
    }
}

// A grid's copies tint the maps' texels as they tint colours; a second material with other maps
// in the same frame is drawn with its own textures (the runs are split by material); the naive
// path binds them per object.
TEST_F(LightingMapsScene, TintedCopiesTwoMaterialsAndTheNaivePathMatchTheReference) {
    Scene grid = mapScene("cube", 6.0f, TextureFilter::Mipmap, {"--grid", "3,2,1"});
    const auto g = matches(grid, "maps-grid");
    EXPECT_GT(g.object.pixels, 6u * 200u) << describe(g);

    Scene two = mapScene("cube", 4.0f, TextureFilter::Linear);
    two.objects[0].translate = {-0.8f, 0.0f, 0.0f};
    MaterialSpec second = two.materials[0];
    second.maps = {"builtin:crate-specular", "", ""};  // the specular map as a diffuse map
    two.materials.push_back(second);
    Object o = two.objects[0];
    o.translate = {0.8f, 0.0f, 0.0f};
    o.material = 1;
    two.objects.push_back(o);
    for (const RenderPath path : {RenderPath::Instanced, RenderPath::Naive}) {
        RendererOptions options;
        options.path = path;
        SceneRenderer renderer(ShaderLibrary::fromEnvironment(), options);
        const auto c = test::expectGlMatchesReference(
            renderer, two,
            std::string("maps-two-") + (path == RenderPath::Naive ? "naive" : "inst"));
        EXPECT_GT(c.object.pixels, 3000u) << describe(c);
    }
}

// Without maps nothing of them is compiled in: the program has no sampler at all.
TEST_F(LightingMapsScene, AProgramWithoutMapsHasNoSampler) {
    SceneRenderer renderer;
    const Scene plain;
    (void)renderImage(renderer, plain);
    PipelineKey key = pipelineKey(plain.shading, lightingFrame(plain), std::nullopt);
    EXPECT_TRUE(renderer.objectProgram(key).looseUniformNames().empty());
    key.materialTermColours = true;
    key.maps = mapBit(MapSlot::Diffuse) | mapBit(MapSlot::Emission);
    const std::vector<std::string> names = renderer.objectProgram(key).looseUniformNames();
    EXPECT_EQ(names, (std::vector<std::string>{"diffuseMap", "emissionMap"}));
}

// A map file whose sides are not powers of two (fine in GL 3.3): its odd levels (45 to 22 to
// 11 ...) as phonglab makes and uploads them, repeated across the sphere four times, near and
// far, with each filter.
TEST_F(LightingMapsScene, ANonPowerOfTwoFileMatchesTheReference) {
    Image map(45, 27);
    for (int y = 0; y < map.height(); ++y) {
        for (int x = 0; x < map.width(); ++x) {
            const bool check = ((x / 5) + (y / 3)) % 2 == 0;
            map.at(x, y) = {static_cast<std::uint8_t>(30 + 5 * x),
                            static_cast<std::uint8_t>(check ? 210 : 40),
                            static_cast<std::uint8_t>(220 - 8 * y), 255};
        }
    }
    const std::filesystem::path dir = test::freshTestFolder("maps-npot");
    writePng(dir / "odd.png", map);
    for (const Distance& d : {kChapter, kFar}) {
        for (std::size_t f = 0; f < kTextureFilterNames.size(); ++f) {
            Scene s = mapScene("torus", d.away, static_cast<TextureFilter>(f));
            s.materials[0].maps = {(dir / "odd.png").string(), "", ""};
            const std::string name =
                std::string("maps-npot-") + d.name + "-" + std::string(kTextureFilterNames[f]);
            const auto c = matches(s, name);
            // Nearest leaves out the texels' edges: fewer pixels compared, still a thousand.
            EXPECT_GT(c.object.pixels, d.away > 5.0f ? 100u : 1000u) << name << describe(c);
        }
    }
}

// A mesh without texture coordinates cannot take maps: named, on both sides.
TEST_F(LightingMapsScene, AMeshWithoutTexCoordsIsRefusedByName) {
    const std::filesystem::path dir = test::freshTestFolder("maps-no-vt");
    test::writeBlobObj(dir / "plain.obj", 16, true, false);
    const Scene s = mapScene((dir / "plain.obj").string(), kChapter.away, TextureFilter::Mipmap);
    MeshLibrary meshes;
    SceneRenderer renderer(ShaderLibrary::fromEnvironment(), {}, meshes.source());
    try {
        (void)renderImage(renderer, s);
        ADD_FAILURE() << "GL drew maps on a mesh without texture coordinates";
    } catch (const MeshError& e) {
        EXPECT_NE(std::string(e.what()).find("plain.obj: has no texture coordinates"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW((void)renderReference(s, meshes.source()), MeshError);
}

}  // namespace
}  // namespace phonglab
