// Tessellating the built-in shapes, and the built-in mesh source.
#include "geometry/shapes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>

#include "geometry/cube.h"
#include "geometry/sphere.h"

namespace phonglab {

namespace {
constexpr int kDefaultTorusMajor = 32;
constexpr int kDefaultTorusMinor = 16;

// Point k of n + 1 across [-0.5, 0.5]. Point n - k is exactly its negation (an integer over an
// integer, rounded once), so the faces that meet at an edge of cube:N, one counting from each
// end, make the same positions bit for bit and weld without cracks.
float gridCoordinate(int k, int n) {
    return static_cast<float>((2.0 * k - n) / (2.0 * n));
}

int sphereStacks(int segments) {
    return std::max(2, segments / 2);
}

// A grid of (n + 1) x (n + 1) points; point(i, j) for i, j in [0, n], normal(i, j) its normal,
// its texture coordinates (i / nu, j / nv). Quads (i, j)-(i + 1, j + 1) become two triangles,
// counter-clockwise when point's u cross v faces the normal.
template <typename Point, typename Normal>
void addGrid(TriangleSoup& s, int nu, int nv, Point point, Normal normal) {
    auto uv = [&](int i, int j) {
        return glm::vec2(static_cast<float>(i) / static_cast<float>(nu),
                         static_cast<float>(j) / static_cast<float>(nv));
    };
    const auto base = static_cast<std::uint32_t>(s.positions.size());
    for (int j = 0; j <= nv; ++j) {
        for (int i = 0; i <= nu; ++i) s.positions.push_back(point(i, j));
    }
    auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (nu + 1) + i); };
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1),
                                d = at(i, j + 1);
            s.triangles.insert(s.triangles.end(), {a, b, c, a, c, d});
            const glm::vec3 na = normal(i, j), nb = normal(i + 1, j), nc = normal(i + 1, j + 1),
                            nd = normal(i, j + 1);
            s.cornerNormals.insert(s.cornerNormals.end(), {na, nb, nc, na, nc, nd});
            s.cornerUvs.insert(s.cornerUvs.end(), {uv(i, j), uv(i + 1, j), uv(i + 1, j + 1),
                                                   uv(i, j), uv(i + 1, j + 1), uv(i, j + 1)});
        }
    }
}

TriangleSoup cubeSoup(int n) {
    TriangleSoup s;
    // Each face: an origin corner and two edge directions whose cross product is outward.
    struct Face {
        glm::vec3 normal, u, v;
    };
    const Face faces[] = {
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
    };
    for (const Face& f : faces) {
        addGrid(
            s, n, n,
            [&](int i, int j) {
                auto coord = [&](int k) { return gridCoordinate(k, n); };
                return 0.5f * f.normal + coord(i) * f.u + coord(j) * f.v;
            },
            [&](int, int) { return f.normal; });
    }
    weldPositions(s);
    return s;
}

TriangleSoup torusSoup(int major, int minor) {
    TriangleSoup s;
    auto angle = [](int k, int n) { return 2.0 * std::numbers::pi * (k % n) / n; };
    auto normal = [&](int i, int j) {
        const double a = angle(i, major), b = angle(j, minor);
        return glm::vec3(static_cast<float>(std::cos(b) * std::cos(a)),
                         static_cast<float>(std::sin(b)),
                         static_cast<float>(-std::cos(b) * std::sin(a)));
    };
    addGrid(
        s, major, minor,
        [&](int i, int j) {
            const double a = angle(i, major);
            const glm::vec3 ring(static_cast<float>(std::cos(a)), 0.0f,
                                 static_cast<float>(-std::sin(a)));
            return kTorusMajorRadius * ring + kTorusMinorRadius * normal(i, j);
        },
        normal);
    weldPositions(s);  // the seams close
    return s;
}

TriangleSoup planeSoup(int n) {
    TriangleSoup s;
    auto coord = [&](int k) { return gridCoordinate(k, n); };
    // u along +x, v along -z: u cross v is +y.
    addGrid(
        s, n, n, [&](int i, int j) { return glm::vec3(coord(i), 0.0f, -coord(j)); },
        [](int, int) { return glm::vec3(0.0f, 1.0f, 0.0f); });
    return s;
}

// Built meshes of the default specs are kept: the chapter's cube is drawn every frame.
std::shared_ptr<const Mesh> cached(const MeshSpec& spec) {
    static std::mutex lock;
    static std::map<MeshSpec, std::shared_ptr<const Mesh>> meshes;
    std::lock_guard guard(lock);
    auto& m = meshes[spec];
    if (!m) {
        if (isChapterCube(spec)) {
            m = std::make_shared<const Mesh>(meshFromTriangles(cubeVertices(), cubeTexCoords()));
        } else {
            m = std::make_shared<const Mesh>(
                meshFromTriangles(sphereVertices(), sphereTexCoords()));
        }
    }
    return m;
}
}  // namespace

TriangleSoup shapeSoup(const MeshSpec& spec) {
    switch (spec.shape) {
        case MeshShape::Cube:
            return spec.segments == 0 ? soupFromTriangles(cubeVertices(), cubeTexCoords())
                                      : cubeSoup(spec.segments);
        case MeshShape::Sphere:
            return spec.segments == 0
                       ? soupFromTriangles(sphereVertices(), sphereTexCoords())
                       : soupFromTriangles(
                             makeUvSphere(spec.segments, sphereStacks(spec.segments)),
                             makeUvSphereTexCoords(spec.segments, sphereStacks(spec.segments)));
        case MeshShape::Torus:
            return spec.segments == 0 ? torusSoup(kDefaultTorusMajor, kDefaultTorusMinor)
                                      : torusSoup(spec.segments, spec.minorSegments);
        case MeshShape::Plane:
            return planeSoup(std::max(1, spec.segments));
        case MeshShape::File:
            break;
    }
    throw MeshError("a file is not a built-in shape: " + spec.path);
}

std::size_t shapeTriangleCount(const MeshSpec& spec) {
    const auto n = static_cast<std::size_t>(spec.segments);
    switch (spec.shape) {
        case MeshShape::Cube:
            return n == 0 ? 12 : 12 * n * n;
        case MeshShape::Sphere: {
            const std::size_t slices = n == 0 ? 32 : n;
            const auto stacks = static_cast<std::size_t>(sphereStacks(static_cast<int>(slices)));
            return 2 * slices * (stacks - 1);
        }
        case MeshShape::Torus:
            return n == 0 ? 2 * kDefaultTorusMajor * kDefaultTorusMinor
                          : 2 * n * static_cast<std::size_t>(spec.minorSegments);
        case MeshShape::Plane:
            return 2 * std::max<std::size_t>(1, n) * std::max<std::size_t>(1, n);
        case MeshShape::File:
            break;
    }
    return 0;
}

std::shared_ptr<const Mesh> builtInMesh(const MeshSpec& spec) {
    const bool ownNormals = spec.normals == MeshNormals::Auto || spec.normals == MeshNormals::File;
    // The chapter's cube and the 32 x 16 sphere stay exactly the triangle lists they always were.
    if (ownNormals && spec.segments == 0 &&
        (spec.shape == MeshShape::Cube || spec.shape == MeshShape::Sphere)) {
        MeshSpec key;
        key.shape = spec.shape;
        return cached(key);
    }
    MeshSpec shape = spec;
    shape.fit = true;  // shapes already fit; one cache entry whatever the flag says
    return std::make_shared<const Mesh>(buildMesh(shapeSoup(shape), shape, meshText(shape)));
}

}  // namespace phonglab
