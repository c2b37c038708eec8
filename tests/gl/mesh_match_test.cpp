// Real meshes in GL against the CPU reference: an OBJ file of over 100,000 triangles in each
// normals mode and mirrored, the tessellated shapes, and every OBJ of the assimp test corpus.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <ostream>

#include <gtest/gtest.h>

#include "geometry/triangle_soup.h"
#include "gl/gl_fixture.h"
#include "io/mesh_library.h"
#include "render/render_image.h"
#include "support/blob_obj.h"
#include "support/reference_check.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

using test::compareWithReference;
using test::describe;
using test::withinSpine;

// 320 segments: 101,760 triangles.
constexpr int kBlobSegments = 320;

// Written once a test process, in a folder of its own: ctest runs the cases as separate
// processes in parallel, and one must not empty the folder while another reads the file.
const std::filesystem::path& blobFile() {
    struct Blob {
        std::filesystem::path dir;
        Blob() : dir(test::freshTestFolder("mesh_match_" + std::to_string(::getpid()))) {
            test::writeBlobObj(dir / "blob.obj", kBlobSegments, true);
        }
        ~Blob() {
            std::error_code ec;
            std::filesystem::remove_all(dir, ec);
        }
    };
    static const Blob blob;
    static const std::filesystem::path path = blob.dir / "blob.obj";
    return path;
}

struct MeshCase {
    std::string name;
    std::function<void(Scene&)> setup;
    // The interior pixels compared must be at least this many: a case whose surfaces are all
    // edges (a triangle a pixel, flat shaded) would otherwise pass on nothing.
    std::size_t minPixels = 5000;
};
void PrintTo(const MeshCase& c, std::ostream* os) {
    *os << c.name;
}

void blob(Scene& s, MeshNormals normals) {
    s.objects[0].mesh = meshSpecOf(blobFile().string());
    s.objects[0].mesh.normals = normals;
    s.camera.position = {1.1f, 0.7f, 1.2f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.lights[0].position = {0.9f, 1.0f, 1.3f};
}

// Flat shading makes each of the 100,000 triangles a surface of its own: close enough that
// they are several pixels wide, so that their insides can be compared.
void closeUp(Scene& s) {
    s.camera.position = {0.42f, 0.25f, 0.45f};
    s.camera.target = {0.3f, 0.15f, 0.3f};
    s.camera.nearPlane = 0.01f;
}

void shape(Scene& s, const char* mesh, const char* shading) {
    s.objects[0].mesh = meshSpecOf(mesh);
    test::useShading(s, shading);
    s.camera.position = {1.2f, 0.9f, 1.4f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.lights[0].position = {0.5f, 1.0f, 1.2f};
}

const std::vector<MeshCase>& cases() {
    static const std::vector<MeshCase> table = {
        {"obj_file_normals_phong", [](Scene& s) { blob(s, MeshNormals::File); }},
        {"obj_smooth_phong", [](Scene& s) { blob(s, MeshNormals::Smooth); }},
        {"obj_smooth_gouraud",
         [](Scene& s) {
             blob(s, MeshNormals::Smooth);
             test::useShading(s, "gouraud");
         }},
        {"obj_flat_phong",
         [](Scene& s) {
             blob(s, MeshNormals::Flat);
             closeUp(s);
         },
         2000},
        {"obj_mirrored_smooth_view",
         [](Scene& s) {
             blob(s, MeshNormals::Smooth);
             s.objects[0].scale = {-1.0f, 1.0f, 1.0f};
             s.objects[0].rotate = {25.0f, {0.0f, 1.0f, 0.0f}};
             s.shading.space = LightingSpace::View;
         }},
        {"obj_mirrored_flat",
         [](Scene& s) {
             blob(s, MeshNormals::Flat);
             s.objects[0].scale = {1.0f, -1.0f, 1.0f};
             closeUp(s);
         },
         2000},
        {"obj_mirrored_twice_blinn",
         [](Scene& s) {
             blob(s, MeshNormals::File);
             s.objects[0].scale = {-1.0f, -1.0f, 1.0f};  // a rotation, not a mirror
             test::useShading(s, "blinn");
         }},
        {"sphere_64_gouraud", [](Scene& s) { shape(s, "sphere:64", "gouraud"); }},
        {"sphere_8_phong", [](Scene& s) { shape(s, "sphere:8", "phong"); }},
        {"torus_48_24_phong", [](Scene& s) { shape(s, "torus:48,24", "phong"); }},
        {"torus_mirrored_gouraud",
         [](Scene& s) {
             shape(s, "torus:32,16", "gouraud");
             s.objects[0].scale = {1.0f, 1.0f, -1.0f};
         }},
        {"plane_8_gouraud",
         [](Scene& s) {
             shape(s, "plane:8", "gouraud");
             s.objects[0].scale = {2.0f, 1.0f, 2.0f};
         }},
        {"cube_4_gouraud", [](Scene& s) { shape(s, "cube:4", "gouraud"); }},
        {"cube_4_rounded_phong",
         [](Scene& s) {
             shape(s, "cube:4", "phong");
             s.objects[0].mesh.normals = MeshNormals::Smooth;
             s.objects[0].mesh.creaseDegrees = 100.0f;
         }},
    };
    return table;
}

class MeshMatch : public test::GlTestWithParam<MeshCase> {};

TEST_P(MeshMatch, GlEqualsTheReference) {
    Scene scene;
    scene.width = 320;
    scene.height = 240;
    GetParam().setup(scene);
    MeshLibrary meshes;
    ASSERT_TRUE(meshes.load(scene).empty());
    SceneRenderer renderer(ShaderLibrary::fromEnvironment(), {}, meshes.source());
    const Image actual = renderImage(renderer, scene);
    const ReferenceImage expected = renderReference(scene, meshes.source());
    const auto c = compareWithReference(actual, expected);
    EXPECT_GE(c.object.pixels, GetParam().minPixels) << describe(c);
    if (!withinSpine(c)) {
        ADD_FAILURE() << GetParam().name << ": " << describe(c) << "\nimages in "
                      << test::writeArtifacts("mesh-" + GetParam().name, actual, expected.color,
                                              test::interiorMask(expected, SurfaceKind::Object));
    }
}

INSTANTIATE_TEST_SUITE_P(Meshes, MeshMatch, ::testing::ValuesIn(cases()),
                         [](const auto& p) { return p.param.name; });

TEST(MeshMatchFile, TheBlobIsOverOneHundredThousandTriangles) {
    MeshLibrary meshes;
    EXPECT_GE(meshes.get(meshSpecOf(blobFile().string()))->triangleCount(), 100000u);
}

// A mirrored model is lit from outside like the model itself: mirroring the blob in x and
// viewing it from the mirrored camera gives the mirrored image.
class MirroredObj : public test::GlTest {};

TEST_F(MirroredObj, LooksLikeTheModelSeenInAMirror) {
    Scene scene;
    scene.width = 320;
    scene.height = 240;
    blob(scene, MeshNormals::Smooth);
    scene.lightCubes = false;
    Scene mirrored = scene;
    mirrored.objects[0].scale.x = -1.0f;
    mirrored.camera.position.x = -scene.camera.position.x;
    mirrored.camera.target.x = -scene.camera.target.x;
    mirrored.lights[0].position.x = -scene.lights[0].position.x;
    MeshLibrary meshes;
    SceneRenderer renderer(ShaderLibrary::fromEnvironment(), {}, meshes.source());
    const Image a = renderImage(renderer, scene);
    const Image b = renderImage(renderer, mirrored);
    Image flipped(b.width(), b.height());
    for (int y = 0; y < b.height(); ++y) {
        for (int x = 0; x < b.width(); ++x) flipped.at(x, y) = b.at(b.width() - 1 - x, y);
    }
    const ReferenceImage ref = renderReference(scene, meshes.source());
    const auto d = compareImages(a, flipped, test::interiorMask(ref, SurfaceKind::Object));
    EXPECT_GT(d.pixels, 5000u);
    // Pixel centres do not mirror onto pixel centres exactly; the lit values agree closely.
    EXPECT_LE(d.maxDiff, 6) << "images in " << test::writeArtifacts("mirrored-blob", a, flipped);
    EXPECT_LE(d.worstMean(), 0.5);
}

// Every OBJ in Debian's assimp-testmodels either renders (GL matching the reference) or is
// refused with a one-line message; none crashes.
std::vector<std::string> corpus() {
    std::vector<std::string> files;
    const std::filesystem::path root = "/usr/share/assimp/models";
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(root, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        std::string ext = it->path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        if (ext == ".obj") files.push_back(it->path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

class Corpus : public test::GlTest {};

TEST_F(Corpus, EveryObjRendersAsTheReferenceOrIsRefusedWithAMessage) {
    const std::vector<std::string> files = corpus();
    ASSERT_GE(files.size(), 20u) << "install assimp-testmodels (scripts/install-deps.sh does)";
    int rendered = 0, refused = 0;
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        Scene scene;
        scene.width = 160;
        scene.height = 120;
        scene.objects[0].mesh = meshSpecOf(file);
        scene.camera.position = {0.9f, 0.7f, 1.3f};
        scene.camera.target = {0.0f, 0.0f, 0.0f};
        MeshLibrary meshes;
        try {
            (void)meshes.load(scene);
        } catch (const MeshError& e) {
            const std::string msg = e.what();
            EXPECT_EQ(msg.rfind(file, 0), 0u) << msg;  // names the file
            EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
            ++refused;
            continue;
        }
        SceneRenderer renderer(ShaderLibrary::fromEnvironment(), {}, meshes.source());
        const Image actual = renderImage(renderer, scene);
        const ReferenceImage expected = renderReference(scene, meshes.source());
        const auto c = compareWithReference(actual, expected);
        EXPECT_TRUE(withinSpine(c)) << describe(c);
        ++rendered;
    }
    // The corpus holds real models (a spider, a man) and files with no faces at all.
    EXPECT_GE(rendered, 15);
    EXPECT_GE(refused, 3);
    RecordProperty("rendered", rendered);
    RecordProperty("refused", refused);
}

}  // namespace
}  // namespace phonglab
