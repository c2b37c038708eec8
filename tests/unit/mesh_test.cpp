// Meshes: spec texts, the tessellated shapes, normals (flat, smooth with a crease), fitting and
// degenerate triangles.
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "geometry/cube.h"
#include "geometry/mesh.h"
#include "geometry/shapes.h"
#include "geometry/sphere.h"
#include "geometry/triangle_soup.h"
#include "io/mesh_library.h"
#include "io/obj_reader.h"
#include "support/blob_obj.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

TEST(MeshSpecText, EveryFormReadsBackToItself) {
    for (const char* text :
         {"cube", "cube:1", "cube:1024", "sphere", "sphere:3", "sphere:2048", "torus", "torus:3,3",
          "torus:64,2048", "plane", "plane:1", "plane:2048", "models/bunny.obj", "A.OBJ"}) {
        const auto s = parseMeshSpec(text);
        ASSERT_TRUE(s) << text;
        EXPECT_EQ(meshText(*s), text);
    }
    EXPECT_EQ(parseMeshSpec("models/bunny.obj")->shape, MeshShape::File);
    EXPECT_EQ(parseMeshSpec("torus:8,4")->minorSegments, 4);
}

TEST(MeshSpecText, RefusesWhatIsNoMesh) {
    for (const char* text : {"", "cubes", "cube:", "cube:0", "cube:1025", "sphere:2", "sphere:2049",
                             "torus:8", "torus:8,", "torus:2,8", "plane:0", "plane:-1", "cube:+2",
                             "cube: 2", "sphere:1e2", ".obj", "bunny.ply", "torus:8,4,2"}) {
        EXPECT_FALSE(parseMeshSpec(text)) << text;
    }
}

// Every edge is shared by exactly two triangles, in opposite directions: a closed surface
// with one orientation (no cracks at seams and poles, no flipped triangle).
void expectClosedAndOriented(const Mesh& m, const std::string& name) {
    // Positions by value: vertices with the same position but different normals are one point.
    std::map<std::tuple<float, float, float>, int> ids;
    auto id = [&](std::uint32_t v) {
        const glm::vec3 p = m.vertices[v].position;
        return ids.try_emplace({p.x, p.y, p.z}, static_cast<int>(ids.size())).first->second;
    };
    std::map<std::pair<int, int>, int> directed;
    for (std::size_t c = 0; c < m.indices.size(); c += 3) {
        for (int k = 0; k < 3; ++k) {
            ++directed[{id(m.indices[c + k]), id(m.indices[c + (k + 1) % 3])}];
        }
    }
    int bad = 0;
    for (const auto& [edge, count] : directed) {
        if (count != 1 || directed.count({edge.second, edge.first}) == 0) ++bad;
    }
    EXPECT_EQ(bad, 0) << name << ": " << bad << " edges not shared by exactly two triangles";
}

// Each triangle's winding agrees with its vertex normals: counter-clockwise from outside.
void expectOutwardWinding(const Mesh& m, const std::string& name) {
    int clockwise = 0;
    for (std::size_t c = 0; c < m.indices.size(); c += 3) {
        const Vertex& a = m.vertices[m.indices[c]];
        const Vertex& b = m.vertices[m.indices[c + 1]];
        const Vertex& d = m.vertices[m.indices[c + 2]];
        const glm::vec3 n = glm::cross(b.position - a.position, d.position - a.position);
        if (glm::dot(n, a.normal + b.normal + d.normal) <= 0.0f) ++clockwise;
    }
    EXPECT_EQ(clockwise, 0) << name;
}

TEST(Shapes, AreClosedOutwardAndInsideTheUnitCube) {
    for (const char* text : {"cube", "cube:1", "cube:5", "sphere", "sphere:3", "sphere:17",
                             "sphere:64", "torus", "torus:3,3", "torus:40,12"}) {
        const auto m = builtInMesh(meshSpecOf(text));
        expectClosedAndOriented(*m, text);
        expectOutwardWinding(*m, text);
        const Bounds b = boundsOf(m->vertices);
        EXPECT_GE(b.min.x, -0.5f) << text;
        EXPECT_LE(b.max.y, 0.5f) << text;
        EXPECT_EQ(m->triangleCount(), shapeTriangleCount(meshSpecOf(text))) << text;
        EXPECT_EQ(m->skippedTriangles, 0u) << text;
    }
}

TEST(Shapes, DensitiesMakeTheTrianglesTheyPromise) {
    EXPECT_EQ(builtInMesh(meshSpecOf("cube:4"))->triangleCount(), 6u * 4 * 4 * 2);
    EXPECT_EQ(builtInMesh(meshSpecOf("plane:8"))->triangleCount(), 8u * 8 * 2);
    EXPECT_EQ(builtInMesh(meshSpecOf("torus:12,6"))->triangleCount(), 12u * 6 * 2);
    // sphere:N: N around, N/2 stacks, the pole rows one triangle a slice.
    EXPECT_EQ(builtInMesh(meshSpecOf("sphere:20"))->triangleCount(), 2u * 20 * 9);
}

TEST(Shapes, ThePlaneFacesUpAndTheCubeKeepsTheChaptersNormals) {
    const auto mesh1 = builtInMesh(meshSpecOf("plane:3"));
    for (const Vertex& v : mesh1->vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
        EXPECT_EQ(v.position.y, 0.0f);
    }
    std::set<std::tuple<float, float, float>> normals;
    const auto mesh2 = builtInMesh(meshSpecOf("cube:3"));
    for (const Vertex& v : mesh2->vertices) {
        normals.insert({v.normal.x, v.normal.y, v.normal.z});
    }
    EXPECT_EQ(normals.size(), 6u);  // the six axis directions and nothing else
    expectOutwardWinding(*builtInMesh(meshSpecOf("plane:3")), "plane:3");
}

TEST(Shapes, TheDefaultCubeAndSphereAreExactlyWhatTheyWere) {
    const auto cube = builtInMesh(meshSpecOf("cube"));
    ASSERT_EQ(cube->vertices.size(), 36u);
    for (std::size_t i = 0; i < 36; ++i) {
        EXPECT_EQ(cube->vertices[i].position, cubeVertices()[i].position);
        EXPECT_EQ(cube->vertices[i].normal, cubeVertices()[i].normal);
        EXPECT_EQ(cube->indices[i], i);
    }
    const auto sphere = builtInMesh(meshSpecOf("sphere"));
    ASSERT_EQ(sphere->vertices.size(), sphereVertices().size());
    EXPECT_EQ(sphere->vertices[100].position, sphereVertices()[100].position);
}

TEST(MeshGroups, TheCubeHasSixFacesAndASmoothSphereOne) {
    auto groups = [](const Mesh& m) {
        return std::set<std::uint32_t>(m.groups.begin(), m.groups.end()).size();
    };
    EXPECT_EQ(groups(*builtInMesh(meshSpecOf("cube"))), 6u);
    EXPECT_EQ(groups(*builtInMesh(meshSpecOf("cube:3"))), 6u);
    EXPECT_EQ(groups(*builtInMesh(meshSpecOf("sphere"))), 1u);
    MeshSpec flat = meshSpecOf("sphere");
    flat.normals = MeshNormals::Flat;
    const auto faceted = builtInMesh(flat);
    // Nearly every triangle is a surface of its own; only coplanar neighbours (a quad's two
    // halves, bit for bit the same normal) share one, and rightly: nothing changes across them.
    EXPECT_GT(groups(*faceted), faceted->triangleCount() * 9 / 10);
    EXPECT_LT(groups(*faceted), faceted->triangleCount() + 1);
}

float maxAngleDegrees(const glm::vec3& a, const glm::vec3& b) {
    return glm::degrees(
        std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}

TEST(SmoothNormals, ABoxStaysABoxBelowTheCreaseAndRoundsAboveIt) {
    MeshSpec spec = meshSpecOf("cube:2");
    spec.normals = MeshNormals::Smooth;
    spec.creaseDegrees = 60.0f;  // the cube's edges are 90 degrees: all kept
    const auto mesh3 = builtInMesh(spec);
    for (const Vertex& v : mesh3->vertices) {
        EXPECT_NEAR(std::abs(v.normal.x) + std::abs(v.normal.y) + std::abs(v.normal.z), 1.0f,
                    1e-6f);
    }
    spec.creaseDegrees = 100.0f;  // every edge smoothed: a corner's normal points out of it
    std::set<std::tuple<float, float, float>> corners;
    const auto mesh4 = builtInMesh(spec);
    for (const Vertex& v : mesh4->vertices) {
        const glm::vec3 p = v.position;
        if (std::abs(p.x) == 0.5f && std::abs(p.y) == 0.5f && std::abs(p.z) == 0.5f) {
            EXPECT_LT(maxAngleDegrees(v.normal, p), 1e-3f) << p.x << "," << p.y << "," << p.z;
            corners.insert({p.x, p.y, p.z});
        }
    }
    // Each of the 8 corners (a corner may be several vertices: each face's texture coordinates
    // there are its own).
    EXPECT_EQ(corners.size(), 8u);
}

TEST(SmoothNormals, AreAngleWeightedSoTheTriangulationDoesNotTiltThem) {
    // The chapter's cube: at each corner, one face has two triangles there and another one.
    // Area weighting alone would lean towards the first; area times angle gives (1,1,1)/sqrt 3.
    MeshSpec spec = meshSpecOf("cube");
    spec.normals = MeshNormals::Smooth;
    spec.creaseDegrees = 180.0f;
    const auto mesh5 = builtInMesh(spec);
    for (const Vertex& v : mesh5->vertices) {
        EXPECT_LT(maxAngleDegrees(v.normal, v.position), 1e-3f);
    }
}

TEST(SmoothNormals, OfADenseSphereAreTheSpheresOwn) {
    MeshSpec spec = meshSpecOf("sphere:96");
    spec.normals = MeshNormals::Smooth;
    float worst = 0.0f;
    const auto mesh6 = builtInMesh(spec);
    for (const Vertex& v : mesh6->vertices) {
        worst = std::max(worst, maxAngleDegrees(v.normal, v.position));
    }
    EXPECT_LT(worst, 0.5f);
    EXPECT_GT(worst, 0.0f);  // computed, not copied
}

// One position shared by 20,000 faces of scattered directions (a fan): smoothing is linear in
// them, not quadratic (this would take minutes otherwise), and each corner's normal is a unit
// vector.
TEST(SmoothNormals, AFanOfManyScatteredFacesIsSmoothedInOnePass) {
    TriangleSoup s;
    s.positions.push_back({0, 0, 0});
    constexpr int kFaces = 20000;
    unsigned x = 7;
    for (int i = 0; i <= kFaces; ++i) {
        x = x * 1103515245u + 12345u;
        const float a = 6.2831853f * static_cast<float>(i) / kFaces;
        const float h = static_cast<float>((x >> 16) % 1000) / 1000.0f - 0.5f;
        s.positions.push_back({std::cos(a), std::sin(a), h});
    }
    for (std::uint32_t i = 1; i <= kFaces; ++i) {
        s.triangles.insert(s.triangles.end(), {0, i, i + 1});
    }
    MeshSpec spec = meshSpecOf("fan.obj");
    spec.normals = MeshNormals::Smooth;
    spec.fit = false;
    const Mesh m = buildMesh(s, spec, "fan.obj");
    EXPECT_EQ(m.triangleCount(), static_cast<std::size_t>(kFaces));
    for (const Vertex& v : m.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
}

TEST(FlatNormals, AreEachTrianglesOwn) {
    MeshSpec spec = meshSpecOf("sphere:16");
    spec.normals = MeshNormals::Flat;
    const auto m = builtInMesh(spec);
    for (std::size_t c = 0; c < m->indices.size(); c += 3) {
        const Vertex& a = m->vertices[m->indices[c]];
        const Vertex& b = m->vertices[m->indices[c + 1]];
        const Vertex& d = m->vertices[m->indices[c + 2]];
        const glm::vec3 face =
            glm::normalize(glm::cross(b.position - a.position, d.position - a.position));
        EXPECT_LT(maxAngleDegrees(a.normal, face), 1e-3f);
        EXPECT_EQ(a.normal, b.normal);
        EXPECT_EQ(a.normal, d.normal);
    }
}

TEST(BuildMesh, DegenerateTrianglesAreSkippedAndCounted) {
    TriangleSoup s;
    s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
    s.triangles = {0, 1, 2, 0, 0, 1, 0, 1, 3};  // a good one, a repeated corner, a collinear one
    MeshSpec spec = meshSpecOf("a.obj");
    const Mesh m = buildMesh(s, spec, "a.obj");
    EXPECT_EQ(m.triangleCount(), 1u);
    EXPECT_EQ(m.skippedTriangles, 2u);
    s.triangles = {0, 0, 1};
    EXPECT_THROW(buildMesh(s, spec, "a.obj"), MeshError);
}

// A tetrahedron is a mesh at any size a float holds: edges of 5e9 and of 1e-12 were refused as
// "no triangles with an area (4 degenerate)" when the area was squared in float.
TEST(BuildMesh, AHugeOrTinyTetrahedronKeepsItsFacesAndUnitNormals) {
    for (const float edge : {5e9f, 1e-12f, 1.0f}) {
        SCOPED_TRACE(edge);
        TriangleSoup s;
        s.positions = {{0, 0, 0}, {edge, 0, 0}, {0, edge, 0}, {0, 0, edge}};
        s.triangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};  // outward, counter-clockwise
        for (const bool fit : {true, false}) {
            MeshSpec spec = meshSpecOf("a.obj");
            spec.fit = fit;
            spec.normals = MeshNormals::Flat;
            const Mesh m = buildMesh(s, spec, "a.obj");
            ASSERT_EQ(m.triangleCount(), 4u);
            EXPECT_EQ(m.skippedTriangles, 0u);
            // The slanted face's normal is (1, 1, 1)/sqrt(3) whatever the size.
            bool sawSlanted = false;
            for (const Vertex& v : m.vertices) {
                EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
                sawSlanted |= glm::length(v.normal - glm::vec3(1.0f / std::sqrt(3.0f))) < 1e-5f;
            }
            EXPECT_TRUE(sawSlanted);
        }
    }
}

// Vertices at +-3e38 are finite floats whose extent is not: fitted in float they became a
// point (a scale of 1/inf) and rendered as background. Fitted in double they fill the unit cube;
// unfitted they are refused, as float arithmetic cannot hold them.
TEST(BuildMesh, AnExtentPastFloatsRangeIsFittedOrRefused) {
    TriangleSoup s;
    s.positions = {{-3e38f, -3e38f, 0}, {3e38f, -3e38f, 0}, {-3e38f, 3e38f, 0}};
    s.triangles = {0, 1, 2};
    MeshSpec spec = meshSpecOf("huge.obj");
    const Bounds b = boundsOf(buildMesh(s, spec, "huge.obj").vertices);
    EXPECT_EQ(b.min, glm::vec3(-0.5f, -0.5f, 0.0f));
    EXPECT_EQ(b.max, glm::vec3(0.5f, 0.5f, 0.0f));
    spec.fit = false;
    try {
        (void)buildMesh(s, spec, "huge.obj");
        FAIL() << "an extent of 6e38 was accepted unfitted";
    } catch (const MeshError& e) {
        EXPECT_NE(std::string(e.what()).find("huge.obj: the mesh is too large"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("--fit on"), std::string::npos) << e.what();
    }
}

TEST(BuildMesh, AFileIsFittedToTheUnitCubeUnlessAskedNotTo) {
    TriangleSoup s;
    s.positions = {{100, 200, 300}, {300, 200, 300}, {100, 250, 300}};
    s.triangles = {0, 1, 2};
    MeshSpec spec = meshSpecOf("a.obj");
    Bounds b = boundsOf(buildMesh(s, spec, "a.obj").vertices);
    EXPECT_EQ(b.min, glm::vec3(-0.5f, -0.125f, 0.0f));
    EXPECT_EQ(b.max, glm::vec3(0.5f, 0.125f, 0.0f));
    spec.fit = false;
    b = boundsOf(buildMesh(s, spec, "a.obj").vertices);
    EXPECT_EQ(b.max, glm::vec3(300, 250, 300));
}

TEST(BuildMesh, AutoNormalsAreTheFilesWhereEveryFaceHasThemElseSmooth) {
    TriangleSoup s;
    s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    s.triangles = {0, 1, 2};
    s.cornerNormals = {{1, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    MeshSpec spec = meshSpecOf("a.obj");
    spec.fit = false;
    const Mesh own = buildMesh(s, spec, "a.obj");
    EXPECT_LT(maxAngleDegrees(own.vertices[0].normal, {1, 0, 1}), 1e-4f);
    spec.normals = MeshNormals::Smooth;
    EXPECT_EQ(buildMesh(s, spec, "a.obj").vertices[0].normal, glm::vec3(0, 0, 1));
    s.cornerNormals[1] = glm::vec3(0.0f);  // one corner without: auto smooths them all
    spec.normals = MeshNormals::Auto;
    EXPECT_EQ(buildMesh(s, spec, "a.obj").vertices[0].normal, glm::vec3(0, 0, 1));
    spec.normals = MeshNormals::File;  // file keeps what there is, smooths the rest
    const Mesh partly = buildMesh(s, spec, "a.obj");
    EXPECT_LT(maxAngleDegrees(partly.vertices[0].normal, {1, 0, 1}), 1e-4f);
}

TEST(MeshLibrary, ReadsAFileOnceAndReportsItsWarningsOnce) {
    const auto dir = test::freshTestFolder("mesh_library");
    test::writeBlobObj(dir / "blob.obj", 16, false);
    MeshLibrary lib;
    Scene s;
    s.objects[0].mesh = meshSpecOf((dir / "blob.obj").string());
    s.objects.push_back(s.objects[0]);
    EXPECT_TRUE(lib.load(s).empty());
    EXPECT_EQ(lib.get(s.objects[0].mesh).get(), lib.get(s.objects[1].mesh).get());
    EXPECT_EQ(lib.get(s.objects[0].mesh)->triangleCount(), 2u * 16 * 7);
    s.objects[0].mesh.path = (dir / "none.obj").string();
    EXPECT_THROW(lib.load(s), MeshError);
}

}  // namespace
}  // namespace phonglab

namespace phonglab {
namespace {

// --- Texture coordinates (the Lighting maps chapter's aTexCoords) ----------------------------

TEST(TexCoords, EveryBuiltInShapeHasOnePerVertexInTheUnitSquare) {
    for (const char* text :
         {"cube", "cube:3", "sphere", "sphere:12", "torus", "torus:12,6", "plane", "plane:4"}) {
        SCOPED_TRACE(text);
        const auto mesh = builtInMesh(meshSpecOf(text));
        ASSERT_EQ(mesh->uvs.size(), mesh->vertices.size());
        for (const glm::vec2& uv : mesh->uvs) {
            EXPECT_TRUE(uv.x >= 0.0f && uv.x <= 1.0f && uv.y >= 0.0f && uv.y <= 1.0f)
                << uv.x << "," << uv.y;
        }
    }
}

TEST(TexCoords, TheChaptersCubeHasTheChaptersCoordinatesOnEveryFace) {
    const auto mesh = builtInMesh(meshSpecOf("cube"));
    ASSERT_EQ(mesh->uvs.size(), 36u);
    // The front face as the chapter lays it: (0, 0) at its bottom left, (1, 1) at its top right.
    int found = 0;
    for (std::size_t i = 0; i < mesh->vertices.size(); ++i) {
        const Vertex& v = mesh->vertices[i];
        if (v.normal != glm::vec3(0, 0, 1)) continue;
        const glm::vec2 expected(v.position.x + 0.5f, v.position.y + 0.5f);
        EXPECT_EQ(mesh->uvs[i], expected) << v.position.x << "," << v.position.y;
        ++found;
    }
    EXPECT_EQ(found, 6);
    // Every face spans the whole map: each of its corners is a corner of the unit square.
    for (const glm::vec2& uv : mesh->uvs) {
        EXPECT_TRUE((uv.x == 0.0f || uv.x == 1.0f) && (uv.y == 0.0f || uv.y == 1.0f));
    }
    // The seed's order and the rewound one give each position the same coordinates.
    const auto seed = seedCubeVertices();
    const auto seedUvs = seedCubeTexCoords();
    for (std::size_t c = 0; c < 36; ++c) {
        for (std::size_t k = c / 3 * 3; k < c / 3 * 3 + 3; ++k) {
            if (seed[k].position == mesh->vertices[c].position) {
                EXPECT_EQ(seedUvs[k], mesh->uvs[c]);
            }
        }
    }
}

TEST(TexCoords, ThePlaneMapsOnceAndTheSphereHasASeam) {
    const auto plane = builtInMesh(meshSpecOf("plane:4"));
    for (std::size_t i = 0; i < plane->vertices.size(); ++i) {
        const glm::vec3 p = plane->vertices[i].position;
        EXPECT_NEAR(plane->uvs[i].x, p.x + 0.5f, 1e-6f);
        EXPECT_NEAR(plane->uvs[i].y, 0.5f - p.z, 1e-6f);
    }
    // Where the sphere's u wraps, one position is two vertices: u = 0 and u = 1.
    const auto sphere = builtInMesh(meshSpecOf("sphere:12"));
    std::map<std::tuple<float, float, float>, std::set<float>> us;
    for (std::size_t i = 0; i < sphere->vertices.size(); ++i) {
        const glm::vec3 p = sphere->vertices[i].position;
        us[{p.x, p.y, p.z}].insert(sphere->uvs[i].x);
    }
    int seams = 0;
    for (const auto& [p, u] : us) seams += u.count(0.0f) == 1 && u.count(1.0f) == 1;
    EXPECT_EQ(seams, 12 / 2 - 1);  // every ring but the poles
}

// An OBJ file's vt, as the file gives them (a quad split in two keeps each corner's); a file
// where only some faces have them has none, and says so.
TEST(TexCoords, AnObjsVtAreReadForEveryFaceOrNone) {
    const ObjContents all = parseObjText(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1 0.5\n"
        "f 1/1 2/2 3/3 4/4\n",
        "quad.obj");
    ASSERT_EQ(all.soup.cornerUvs.size(), 6u);
    // v turned over: OBJ's v = 0 is the image's last row, phonglab's its first.
    for (std::size_t c = 0; c < 6; ++c) {
        const glm::vec3 p = all.soup.positions[all.soup.triangles[c]];
        EXPECT_EQ(all.soup.cornerUvs[c], glm::vec2(p.x, 1.0f - p.y));
    }
    const Mesh mesh = buildMesh(all.soup, meshSpecOf("quad.obj"), "quad.obj");
    ASSERT_EQ(mesh.uvs.size(), mesh.vertices.size());
    const ObjContents some = parseObjText(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\n"
        "f 1/1 2/2 3/3\nf 1 3 4\n",
        "half.obj");
    EXPECT_TRUE(some.soup.cornerUvs.empty());
    bool said = false;
    for (const std::string& w : some.warnings) {
        said = said || w.find("1 of 2 faces have no texture coordinates") != std::string::npos;
    }
    EXPECT_TRUE(said);
}

TEST(TexCoords, AnObjWithoutThemHasNone) {
    const std::filesystem::path dir = test::freshTestFolder("uv-obj");
    std::ofstream(dir / "t.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    MeshLibrary library;
    const auto mesh = library.get(meshSpecOf((dir / "t.obj").string()));
    EXPECT_TRUE(mesh->uvs.empty());
}

}  // namespace
}  // namespace phonglab
