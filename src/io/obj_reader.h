// Reading Wavefront OBJ files into a triangle soup: tinyobjloader does the reading, after a
// line-by-line check that names the file and line of anything it cannot take.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/triangle_soup.h"

namespace phonglab {

// Larger files are refused before they are read (an OBJ of 512 MiB holds about ten million
// triangles).
inline constexpr std::uintmax_t kMaxObjFileBytes = 512u << 20;
// And at most this many faces and face vertices, checked before the file is handed to
// tinyobjloader (which needs about 100 bytes a face): a file of "f 1 2 3" lines would otherwise
// make 67 million faces of 512 MiB and ask for over 10 GB.
inline constexpr std::size_t kMaxObjFaces = 20'000'000;
inline constexpr std::size_t kMaxObjCorners = 60'000'000;

struct ObjContents {
    TriangleSoup soup;  // every face of every group, polygons triangulated
    std::size_t faces = 0;
    std::size_t polygons = 0;           // faces of more than 3 vertices
    std::size_t lineElements = 0;       // `l` and `p` lines, read and not drawn
    std::vector<std::string> warnings;  // "FILE:LINE: ..." where the reader took a liberty
};

// Throws MeshError "FILE:LINE: what is wrong" (or "FILE: ..." for the whole file): it cannot
// be read, is a folder, is too large, is binary, has a face index of 0, out of range, not a
// number, a coordinate that is not finite, or no faces at all. Accepts what viewers accept:
// CRLF or CR line ends, no final newline, UTF-8 or UTF-16 with a byte order mark, negative
// (relative) indices, polygons of any size (ear clipped), faces with fewer than 3 vertices
// (skipped, with a warning), numbers with trailing junk (the number's prefix, with a warning).
ObjContents readObjFile(const std::filesystem::path& path);

// The same for text already in memory; `name` stands for the file in messages.
ObjContents parseObjText(std::string text, const std::string& name);

}  // namespace phonglab
