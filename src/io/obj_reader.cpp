// OBJ reading: decode the text, check every line, let tinyobjloader read it, triangulate.
#include "io/obj_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <string_view>
#include <system_error>

#include <tiny_obj_loader.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "util/out_of_memory.h"
#include "util/regular_file.h"

namespace phonglab {

namespace {

constexpr std::size_t kMaxWarnings = 8;     // then only a count, so a broken file cannot flood
constexpr std::size_t kEarClipLimit = 256;  // larger polygons are fanned (ear clipping is n^2)

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& what) {
    throw MeshError(name + ":" + std::to_string(line) + ": " + what);
}

std::string quoted(std::string_view token) {
    std::string t(token.substr(0, 40));
    for (char& c : t) {
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    }
    return "\"" + t + (token.size() > 40 ? "...\"" : "\"");
}

// UTF-16 with a byte order mark becomes UTF-8; a UTF-8 byte order mark is dropped. Any other
// NUL byte means the file is not text.
std::string decodeText(std::string bytes, const std::string& name) {
    const auto b = [&](std::size_t i) { return static_cast<unsigned char>(bytes[i]); };
    if (bytes.size() >= 2 && ((b(0) == 0xFF && b(1) == 0xFE) || (b(0) == 0xFE && b(1) == 0xFF))) {
        const bool little = b(0) == 0xFF;
        std::string out;
        out.reserve(bytes.size() / 2);
        for (std::size_t i = 2; i + 1 < bytes.size(); i += 2) {
            const unsigned u = little ? b(i) | (b(i + 1) << 8) : (b(i) << 8) | b(i + 1);
            if (u == 0) throw MeshError(name + ": holds a NUL character: not an OBJ text file");
            if (u < 0x80) {
                out.push_back(static_cast<char>(u));
            } else {
                out.push_back('?');  // names and comments only: numbers and keywords are ASCII
            }
        }
        return out;
    }
    if (bytes.size() >= 3 && b(0) == 0xEF && b(1) == 0xBB && b(2) == 0xBF) bytes.erase(0, 3);
    if (const std::size_t nul = bytes.find('\0'); nul != std::string::npos) {
        const auto line =
            1 + static_cast<std::size_t>(std::count(bytes.begin(), bytes.begin() + nul, '\n'));
        fail(name, line, "holds binary data (a NUL byte): not an OBJ text file");
    }
    return bytes;
}

bool isSpace(char c) {
    return c == ' ' || c == '\t';
}

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i])) ++i;
        if (i >= line.size()) break;
        std::size_t j = i;
        while (j < line.size() && !isSpace(line[j])) ++j;
        out.push_back(line.substr(i, j - i));
        i = j;
    }
    return out;
}

// The line-by-line check: what tinyobjloader would read silently wrong or not at all is an
// error with its line here; what a viewer reads with a shrug is a warning.
class Checker {
  public:
    Checker(const std::string& name, ObjContents& out) : name_(name), out_(out) {}

    void line(std::string_view text, std::size_t number) {
        number_ = number;
        if (const std::size_t hash = text.find('#'); hash != std::string_view::npos) {
            text = text.substr(0, hash);
        }
        const std::vector<std::string_view> t = tokens(text);
        if (t.empty()) return;
        if (t[0] == "v") {
            positionValues.push_back(
                coordinates(t, 3, "a vertex position needs 3 coordinates (x y z)"));
            ++positions_;
        } else if (t[0] == "vn") {
            normalValues.push_back(coordinates(t, 3, "a normal needs 3 coordinates (x y z)"));
            ++normals_;
        } else if (t[0] == "vt") {
            const glm::vec3 c = coordinates(t, 1, "a texture coordinate needs at least u");
            texcoordValues.push_back(glm::vec2(c.x, c.y));
            ++texcoords_;
        } else if (t[0] == "f") {
            face(t);
        } else if (t[0] == "l" || t[0] == "p") {
            ++out_.lineElements;
        }
        // Other keywords (g, o, s, usemtl, mtllib, ...) carry nothing phonglab draws.
    }

    void warn(const std::string& text) {
        if (out_.warnings.size() < kMaxWarnings) {
            out_.warnings.push_back(text);
        } else {
            ++dropped_;
        }
    }
    void finish() {
        if (skippedFaces_ > 0) {
            warn(name_ + ": skipped " + std::to_string(skippedFaces_) +
                 " face(s) with fewer than 3 vertices (the first on line " +
                 std::to_string(firstSkipped_) + ")");
        }
        if (dropped_ > 0) {
            out_.warnings.push_back(name_ + ": and " + std::to_string(dropped_) +
                                    " more warning(s)");
        }
    }

    std::vector<std::uint32_t> faceSizes;  // in file order, faces of 3 or more vertices
    // The values as this check read them: the ones the mesh is made of. (tinyobjloader's own
    // number parser reads some tokens differently: "1e" as 0, "0e400" as NaN.)
    std::vector<glm::vec3> positionValues;
    std::vector<glm::vec3> normalValues;
    std::vector<glm::vec2> texcoordValues;  // u and v (a w is left out)
    std::size_t corners = 0;
    std::size_t positions() const { return positions_; }
    std::size_t normals() const { return normals_; }

  private:
    const std::string& name_;
    ObjContents& out_;
    std::size_t number_ = 0;
    std::size_t positions_ = 0, normals_ = 0, texcoords_ = 0;
    std::size_t skippedFaces_ = 0, firstSkipped_ = 0, dropped_ = 0;

    // The first three coordinates of a v, vn or vt line (missing ones 0), each checked.
    glm::vec3 coordinates(const std::vector<std::string_view>& t, std::size_t needed,
                          const char* what) {
        if (t.size() < needed + 1) fail(name_, number_, what);
        glm::vec3 out(0.0f);
        for (std::size_t i = 1; i < t.size() && i <= 4; ++i) {
            std::string_view s = t[i];
            // A sign of its own ("+1"), not one before another ("+-1").
            if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
            double d = 0.0;
            const auto r = std::from_chars(s.data(), s.data() + s.size(), d);
            if (r.ec == std::errc::result_out_of_range ||
                (r.ec == std::errc{} && std::isfinite(d) &&
                 std::abs(d) > std::numeric_limits<float>::max())) {
                fail(name_, number_,
                     "coordinate " + quoted(t[i]) + " is out of range (floats reach 3.4e38)");
            }
            if (r.ec == std::errc{} && !std::isfinite(d)) {
                fail(name_, number_, "coordinate " + quoted(t[i]) + " is not a finite number");
            }
            if (r.ec != std::errc{} || r.ptr == s.data()) {
                if (i <= needed) {
                    fail(name_, number_, "coordinate " + quoted(t[i]) + " is not a number");
                }
                continue;  // an optional w or colour component the reader ignores
            }
            if (r.ptr != s.data() + s.size()) {
                warn(name_ + ":" + std::to_string(number_) + ": " + quoted(t[i]) + " read as " +
                     std::string(s.data(), r.ptr));
            }
            if (i <= 3) out[static_cast<int>(i - 1)] = static_cast<float>(d);
        }
        return out;
    }

    // One index of a face corner: 1..count, or -count..-1 counting back from the last.
    void index(std::string_view s, std::size_t count, const char* kind, std::string_view token) {
        long long v = 0;
        std::string_view digits = s;
        if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
        const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
        if (r.ec == std::errc::result_out_of_range) {
            fail(name_, number_,
                 std::string(kind) + " index in " + quoted(token) +
                     " is out of range: " + std::to_string(count) + " defined so far");
        }
        if (r.ec != std::errc{} || r.ptr != digits.data() + digits.size() || digits.empty()) {
            fail(name_, number_,
                 "face vertex " + quoted(token) +
                     " is not V, V/T, V//N or V/T/N with whole numbers");
        }
        if (v == 0)
            fail(name_, number_,
                 std::string(kind) + " index 0 in " + quoted(token) + ": OBJ indices start at 1");
        const auto n = static_cast<long long>(count);
        if (v > n || v < -n) {
            fail(name_, number_,
                 std::string(kind) + " index " + std::to_string(v) + " in " + quoted(token) +
                     " is out of range: " + std::to_string(count) + " defined so far");
        }
    }

    void face(const std::vector<std::string_view>& t) {
        const std::size_t count = t.size() - 1;
        for (std::size_t i = 1; i < t.size(); ++i) {
            const std::string_view c = t[i];
            const std::size_t s1 = c.find('/');
            index(c.substr(0, s1), positions_, "position", c);
            if (s1 == std::string_view::npos) continue;
            const std::size_t s2 = c.find('/', s1 + 1);
            const std::string_view tex = c.substr(
                s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1);
            if (!tex.empty() || s2 == std::string_view::npos) {
                index(tex, texcoords_, "texture coordinate", c);
            }
            if (s2 != std::string_view::npos) index(c.substr(s2 + 1), normals_, "normal", c);
        }
        if (count < 3) {
            if (skippedFaces_++ == 0) firstSkipped_ = number_;
            return;
        }
        if (count > std::numeric_limits<std::uint32_t>::max()) {
            fail(name_, number_, "a face with too many vertices");
        }
        if (out_.faces >= kMaxObjFaces || corners + count > kMaxObjCorners) {
            fail(name_, number_,
                 "more than " + std::to_string(kMaxObjFaces) + " faces or " +
                     std::to_string(kMaxObjCorners) +
                     " face vertices; OBJ files up to that are read");
        }
        faceSizes.push_back(static_cast<std::uint32_t>(count));
        corners += count;
        ++out_.faces;
        if (count > 3) ++out_.polygons;
    }
};

// Splits text into lines at \n, \r\n or \r, calling f(line, number).
template <typename F>
void forEachLine(std::string_view text, F f) {
    std::size_t number = 1, i = 0;
    while (i < text.size()) {
        std::size_t j = i;
        while (j < text.size() && text[j] != '\n' && text[j] != '\r') ++j;
        f(text.substr(i, j - i), number++);
        if (j < text.size() && text[j] == '\r' && j + 1 < text.size() && text[j + 1] == '\n') ++j;
        i = j + 1;
    }
}

// Triangulates one polygon (corner position indices `poly`) into soup triangles: ear clipping
// in the plane of its Newell normal, so concave polygons are cut correctly; a fan for very
// large ones and where no ear is found (a self-intersecting polygon).
void triangulate(const std::vector<glm::vec3>& positions, std::span<const std::uint32_t> poly,
                 std::span<const glm::vec3> normals, std::span<const glm::vec2> uvs,
                 TriangleSoup& out) {
    auto emit = [&](std::size_t a, std::size_t b, std::size_t c) {
        for (std::size_t k : {a, b, c}) {
            out.triangles.push_back(poly[k]);
            if (!normals.empty()) out.cornerNormals.push_back(normals[k]);
            if (!uvs.empty()) out.cornerUvs.push_back(uvs[k]);
        }
    };
    const std::size_t n = poly.size();
    if (n == 3 || n > kEarClipLimit) {
        for (std::size_t i = 1; i + 1 < n; ++i) emit(0, i, i + 1);
        return;
    }
    glm::vec3 newell(0.0f);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 a = positions[poly[i]], b = positions[poly[(i + 1) % n]];
        newell += glm::vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                            (a.x - b.x) * (a.y + b.y));
    }
    const glm::vec3 ax = glm::abs(newell);
    const int drop = ax.x >= ax.y && ax.x >= ax.z ? 0 : (ax.y >= ax.z ? 1 : 2);
    const float sign = newell[drop] >= 0.0f ? 1.0f : -1.0f;
    std::vector<glm::vec2> p(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 q = positions[poly[i]];
        p[i] = drop == 0   ? glm::vec2(q.y, q.z)
               : drop == 1 ? glm::vec2(q.z, q.x)
                           : glm::vec2(q.x, q.y);
    }
    auto cross2 = [](glm::vec2 a, glm::vec2 b, glm::vec2 c) {
        return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    };
    std::vector<std::size_t> ring(n);
    for (std::size_t i = 0; i < n; ++i) ring[i] = i;
    while (ring.size() > 3) {
        bool clipped = false;
        const std::size_t m = ring.size();
        for (std::size_t i = 0; i < m && !clipped; ++i) {
            const std::size_t a = ring[(i + m - 1) % m], b = ring[i], c = ring[(i + 1) % m];
            if (sign * cross2(p[a], p[b], p[c]) <= 0.0f) continue;  // reflex: not an ear
            bool inside = false;
            for (std::size_t k : ring) {
                // A corner at the same place as the ear's (a keyhole's seam) does not block it.
                if (k == a || k == b || k == c || p[k] == p[a] || p[k] == p[b] || p[k] == p[c]) {
                    continue;
                }
                // On the ear's edge counts as inside: an ear may not swallow a reflex corner.
                if (sign * cross2(p[a], p[b], p[k]) >= 0.0f &&
                    sign * cross2(p[b], p[c], p[k]) >= 0.0f &&
                    sign * cross2(p[c], p[a], p[k]) >= 0.0f) {
                    inside = true;
                    break;
                }
            }
            if (inside) continue;
            emit(a, b, c);
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
            clipped = true;
        }
        if (!clipped) break;
    }
    for (std::size_t i = 1; i + 1 < ring.size(); ++i) emit(ring[0], ring[i], ring[i + 1]);
}

}  // namespace

ObjContents parseObjText(std::string bytes, const std::string& name) {
    return whileDoing("reading " + name, [&] {
        ObjContents out;
        const std::string text = decodeText(std::move(bytes), name);
        Checker check(name, out);
        // What tinyobjloader reads: the same lines with comments cut and one kind of line end
        // (it refuses "f 1 2 3 # a face").
        std::string plain;
        plain.reserve(text.size());
        forEachLine(text, [&](std::string_view l, std::size_t n) {
            check.line(l, n);
            // Only what the mesh is made of: a `t` line can make tinyobjloader allocate 300 KB
            // for 19 bytes, and `l`, `p` and `vw` lines have errors of its own wording.
            const std::string_view data = l.substr(0, l.find('#'));
            const std::vector<std::string_view> t = tokens(data);
            if (!t.empty() && (t[0] == "v" || t[0] == "vn" || t[0] == "vt" || t[0] == "f")) {
                plain.append(data);
            }
            plain.push_back('\n');
        });
        check.finish();
        if (out.faces == 0) {
            throw MeshError(name + ": holds no faces" +
                            (out.lineElements > 0 ? " (only lines or points)" : "") +
                            ": nothing to light");
        }

        tinyobj::ObjReaderConfig config;
        config.triangulate = false;  // ours handles concave and large polygons
        config.vertex_color = false;
        tinyobj::ObjReader reader;
        if (!reader.ParseFromString(plain, "", config)) {
            throw MeshError(name + ": " + reader.Error());
        }
        const tinyobj::attrib_t& attrib = reader.GetAttrib();
        if (attrib.vertices.size() != check.positions() * 3 ||
            attrib.normals.size() != check.normals() * 3) {
            throw MeshError(name + ": the OBJ reader read " +
                            std::to_string(attrib.vertices.size() / 3) + " positions where " +
                            std::to_string(check.positions()) + " are defined");
        }
        TriangleSoup& soup = out.soup;
        soup.positions = std::move(check.positionValues);
        // Faces in file order across all groups, each with the size the checker counted (the
        // reader's own count is a byte and wraps past 255).
        std::vector<std::uint32_t> poly;
        std::vector<glm::vec3> polyNormals;
        std::vector<glm::vec2> polyUvs;
        std::size_t face = 0, missingNormals = 0, missingUvs = 0;
        bool anyNormals = false, anyUvs = false;
        for (const tinyobj::shape_t& shape : reader.GetShapes()) {
            const auto& idx = shape.mesh.indices;
            std::size_t at = 0;
            while (at < idx.size()) {
                if (face >= check.faceSizes.size() || at + check.faceSizes[face] > idx.size()) {
                    throw MeshError(name + ": the OBJ reader's faces differ from the file's");
                }
                const std::uint32_t size = check.faceSizes[face++];
                poly.clear();
                polyNormals.clear();
                polyUvs.clear();
                bool normals = true, uvs = true;
                for (std::uint32_t k = 0; k < size; ++k) {
                    const tinyobj::index_t& c = idx[at + k];
                    if (c.vertex_index < 0 ||
                        static_cast<std::size_t>(c.vertex_index) >= soup.positions.size()) {
                        throw MeshError(name + ": the OBJ reader gave an index out of range");
                    }
                    poly.push_back(static_cast<std::uint32_t>(c.vertex_index));
                    if (c.normal_index >= 0 &&
                        static_cast<std::size_t>(c.normal_index) < check.normals()) {
                        polyNormals.push_back(
                            check.normalValues[static_cast<std::size_t>(c.normal_index)]);
                    } else {
                        normals = false;
                        polyNormals.push_back(glm::vec3(0.0f));
                    }
                    if (c.texcoord_index >= 0 &&
                        static_cast<std::size_t>(c.texcoord_index) < check.texcoordValues.size()) {
                        // OBJ's v runs up from the image's last row; phonglab's v = 0 is the
                        // map's first row (as stb_image reads it, unflipped), so v becomes 1 - v
                        // and a file's map lies on it as its author saw it.
                        const glm::vec2 uv =
                            check.texcoordValues[static_cast<std::size_t>(c.texcoord_index)];
                        polyUvs.push_back(glm::vec2(uv.x, 1.0f - uv.y));
                    } else {
                        uvs = false;
                        polyUvs.push_back(glm::vec2(0.0f));
                    }
                }
                if (normals) anyNormals = true;
                if (!normals) ++missingNormals;
                if (uvs) anyUvs = true;
                if (!uvs) ++missingUvs;
                at += size;
                triangulate(soup.positions, poly, polyNormals, polyUvs, soup);
            }
        }
        if (face != check.faceSizes.size()) {
            throw MeshError(name + ": the OBJ reader read " + std::to_string(face) +
                            " faces where the file has " + std::to_string(check.faceSizes.size()));
        }
        if (!anyNormals) {
            soup.cornerNormals.clear();
        } else if (missingNormals > 0) {
            check.warn(name + ": " + std::to_string(missingNormals) + " of " +
                       std::to_string(face) + " faces have no normals; theirs are smoothed");
        }
        // Texture coordinates for all faces or for none: a map needs every face's.
        if (missingUvs > 0) {
            if (anyUvs) {
                check.warn(name + ": " + std::to_string(missingUvs) + " of " +
                           std::to_string(face) +
                           " faces have no texture coordinates (vt), so the mesh has none");
            }
            soup.cornerUvs.clear();
        }
        return out;
    });
}

ObjContents readObjFile(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::string bytes;
    try {
        bytes = readRegularFile(path, static_cast<std::size_t>(kMaxObjFileBytes), "an OBJ file");
    } catch (const InputFileError& e) {
        throw MeshError(e.what());
    }
    return whileDoing("reading " + name, [&] { return parseObjText(std::move(bytes), name); });
}

}  // namespace phonglab
