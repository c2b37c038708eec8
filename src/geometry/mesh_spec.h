// MeshSpec: which mesh an object is drawn with (a built-in shape at a density, or an OBJ file) and
// how its normals and placement are made. Pure data: both renderers resolve it to a Mesh.
#pragma once

#include <compare>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>

namespace phonglab {

enum class MeshShape { Cube, Sphere, Torus, Plane, File };

// Where the vertex normals come from. Auto: the shape's own (a file's where every face has
// them, otherwise smooth); File: the shape's or the file's own; Flat: each triangle's; Smooth:
// area- and angle-weighted averages, split where faces meet at more than the crease angle.
enum class MeshNormals { Auto, File, Flat, Smooth };
inline constexpr std::string_view kMeshNormalsNames[] = {"auto", "file", "flat", "smooth"};

// The densest built-in shapes (about 8 million triangles each).
inline constexpr int kMaxCubeDivisions = 1024;
inline constexpr int kMaxShapeSegments = 2048;

struct MeshSpec {
    MeshShape shape = MeshShape::Cube;
    // 0: the default mesh (the chapter's 36-vertex cube, the 32 x 16 sphere, a 32 x 16 torus,
    // a 1 x 1 plane); otherwise the shape's density (see parseMeshSpec).
    int segments = 0;
    int minorSegments = 0;  // a torus's segments around its tube
    std::string path;       // a File's, as given (a scene file's are made relative to it)
    MeshNormals normals = MeshNormals::Auto;
    float creaseDegrees = 60.0f;
    bool fit = true;  // a file's mesh is centred and scaled into the unit cube
    friend bool operator==(const MeshSpec&, const MeshSpec&) = default;
    // By hand, not a defaulted <=>: the web build's libc++ has no <=> for std::string.
    friend bool operator<(const MeshSpec& a, const MeshSpec& b) {
        return std::tie(a.shape, a.segments, a.minorSegments, a.path, a.normals, a.creaseDegrees,
                        a.fit) < std::tie(b.shape, b.segments, b.minorSegments, b.path, b.normals,
                                          b.creaseDegrees, b.fit);
    }
};

// "cube", "cube:N" (each face an N x N grid, N in 1..1024), "sphere", "sphere:N" (N segments
// around, N/2 from pole to pole, N in 3..2048), "torus", "torus:M,N" (M around the axis, N
// around the tube, each 3..2048), "plane", "plane:N" (N x N, 1..2048), or a path ending in
// ".obj". Only the shape, density and path are set; nullopt if the text is none of these.
std::optional<MeshSpec> parseMeshSpec(std::string_view text);
// The same for texts known to be good (code and tests): throws std::invalid_argument otherwise.
MeshSpec meshSpecOf(std::string_view text);
// The text parseMeshSpec reads back to the same shape, density and path.
std::string meshText(const MeshSpec& spec);
// For messages: what parseMeshSpec accepts.
inline constexpr std::string_view kMeshAccepted =
    "cube, cube:N (1..1024), sphere, sphere:N (3..2048), torus, torus:M,N (3..2048 each), "
    "plane, plane:N (1..2048), or a FILE.obj";

// The chapter's cube exactly: what the light cubes are drawn with.
inline bool isChapterCube(const MeshSpec& s) {
    return s.shape == MeshShape::Cube && s.segments == 0 &&
           (s.normals == MeshNormals::Auto || s.normals == MeshNormals::File);
}

}  // namespace phonglab
