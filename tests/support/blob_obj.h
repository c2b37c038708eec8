// A bumpy sphere written as an OBJ file: a real file of any size for the loader and the GL tests
// (the corpus's models are a few thousand triangles; these tests need 100,000 and more).
#pragma once

#include <filesystem>

namespace phonglab::test {

// `segments` around, segments / 2 from pole to pole: about segments^2 triangles, as quads (so
// the loader triangulates) with the poles as triangles. With `normals`, each vertex has the
// sphere's radial normal as a `vn` (not the bumps' own: a file's normals are whatever it says).
// With `uvs`, each face corner has a `vt`: u around (0 to 1, the seam's two sides apart), v from
// the top pole (OBJ's v, which phonglab reads as 1 - v).
void writeBlobObj(const std::filesystem::path& path, int segments, bool normals, bool uvs = false);

}  // namespace phonglab::test
