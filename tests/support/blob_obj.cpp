// The bumpy sphere's vertices and faces, written as OBJ text.
#include "support/blob_obj.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace phonglab::test {

void writeBlobObj(const std::filesystem::path& path, int segments, bool normals, bool uvs) {
    const int stacks = segments / 2;
    std::ofstream out(path, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + path.string());
    out << "# a bumpy sphere, " << segments << " x " << stacks << "\no blob\n";
    constexpr double kPi = 3.14159265358979323846;
    char line[128];
    // Rows 1 .. stacks-1 of `segments` vertices each, then the two poles.
    for (int j = 1; j < stacks; ++j) {
        for (int i = 0; i < segments; ++i) {
            const double theta = 2.0 * kPi * i / segments, phi = kPi * j / stacks;
            const double nx = std::sin(phi) * std::cos(theta), ny = std::cos(phi),
                         nz = -std::sin(phi) * std::sin(theta);
            // Mild bumps: the surface stays star-shaped, so no bump hides another.
            const double r = 0.5 * (1.0 + 0.06 * std::sin(5 * theta) * std::sin(4 * phi));
            std::snprintf(line, sizeof line, "v %.7f %.7f %.7f\n", r * nx, r * ny, r * nz);
            out << line;
            if (normals) {
                std::snprintf(line, sizeof line, "vn %.7f %.7f %.7f\n", nx, ny, nz);
                out << line;
            }
        }
    }
    out << "v 0 0.5 0\nv 0 -0.5 0\n";
    if (normals) out << "vn 0 1 0\nvn 0 -1 0\n";
    // The texture coordinates: a grid of (segments + 1) x (stacks + 1), row j at OBJ v = 1 - j /
    // stacks (row 0 the top pole's), column i at u = i / segments.
    if (uvs) {
        for (int j = 0; j <= stacks; ++j) {
            for (int i = 0; i <= segments; ++i) {
                std::snprintf(line, sizeof line, "vt %.7f %.7f\n",
                              static_cast<double>(i) / segments,
                              1.0 - static_cast<double>(j) / stacks);
                out << line;
            }
        }
    }
    const int rows = stacks - 1;
    const int top = rows * segments + 1, bottom = top + 1;
    auto at = [&](int j, int i) { return (j - 1) * segments + (i % segments) + 1; };
    auto texcoord = [&](int j, int i) { return j * (segments + 1) + i + 1; };
    // Vertex v with texture coordinate (j, i) of the grid.
    auto corner = [&](int v, int j, int i) {
        const std::string p = std::to_string(v);
        if (uvs && normals) return p + "/" + std::to_string(texcoord(j, i)) + "/" + p;
        if (uvs) return p + "/" + std::to_string(texcoord(j, i));
        return normals ? p + "//" + p : p;
    };
    auto vertex = [&](int j, int i) { return corner(at(j, i), j, i); };
    for (int i = 0; i < segments; ++i) {
        out << "f " << corner(top, 0, i) << ' ' << vertex(1, i) << ' ' << vertex(1, i + 1) << '\n';
        for (int j = 1; j < rows; ++j) {
            out << "f " << vertex(j, i) << ' ' << vertex(j + 1, i) << ' ' << vertex(j + 1, i + 1)
                << ' ' << vertex(j, i + 1) << '\n';
        }
        out << "f " << corner(bottom, stacks, i) << ' ' << vertex(rows, i + 1) << ' '
            << vertex(rows, i) << '\n';
    }
}

}  // namespace phonglab::test
