// The OBJ reader against a table of bad and odd inputs: each is refused with its file and line,
// or read (with a warning where the reader took a liberty), as a real viewer would.
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "io/obj_reader.h"
#include "support/test_folder.h"

namespace phonglab {
namespace {

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

struct ObjCase {
    std::string name;
    std::string text;
    // Refused: the message contains this ("f.obj:4: ..."); empty when the file is read.
    std::string error;
    // Read: this many triangles, and a warning containing `warning` (when not empty).
    std::size_t triangles = 0;
    std::string warning;
};

ObjCase refused(std::string name, std::string text, std::string error) {
    return {std::move(name), std::move(text), std::move(error), 0, ""};
}
ObjCase read(std::string name, std::string text, std::size_t triangles, std::string warning = "") {
    return {std::move(name), std::move(text), "", triangles, std::move(warning)};
}

std::string utf16(const std::string& ascii, bool little) {
    std::string out = little ? std::string("\xFF\xFE") : std::string("\xFE\xFF");
    for (char c : ascii) {
        out += little ? std::string{c, '\0'} : std::string{'\0', c};
    }
    return out;
}

std::string bigPolygon(int n) {
    std::string s;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * 3.14159265358979 * i / n;
        s.append("v ").append(std::to_string(std::cos(a))).append(" ");
        s.append(std::to_string(std::sin(a))).append(" 0\n");
    }
    s += "f";
    for (int i = 1; i <= n; ++i) s.append(" ").append(std::to_string(i));
    return s + "\n";
}

std::string garbage(bool withNul) {
    std::string s;
    unsigned x = 12345;
    for (int i = 0; i < 4096; ++i) {
        x = x * 1103515245u + 12345u;
        char c = static_cast<char>((x >> 16) & 0xFF);
        if (!withNul && c == '\0') c = '\x7f';
        s += c;
    }
    if (withNul) s[100] = '\0';
    return s;
}

std::vector<ObjCase> cases() {
    const std::string t = kTriangle;
    return {
        refused("empty", "", "f.obj: holds no faces"),
        refused("only_comments", "# a comment\n# another\n", "f.obj: holds no faces"),
        refused("only_vertices", t, "f.obj: holds no faces"),
        refused("only_lines", t + "l 1 2\nl 2 3\n", "holds no faces (only lines or points)"),
        refused("only_points", t + "p 1 2 3\n", "holds no faces (only lines or points)"),
        refused("index_zero", t + "f 0 1 2\n", "f.obj:4: position index 0 in \"0\": OBJ indices"),
        read("negative_indices", t + "f -3 -2 -1\n", 1),
        read("negative_index_first_vertex", t + "f -3 2 3\n", 1),
        refused("negative_out_of_range", t + "f -4 -2 -1\n",
                "f.obj:4: position index -4 in \"-4\" is out of range: 3 defined so far"),
        refused("index_past_count", t + "f 1 2 4\n",
                "f.obj:4: position index 4 in \"4\" is out of range: 3 defined so far"),
        refused("index_before_its_vertex", "v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n",
                "f.obj:3: position index 3"),
        refused("index_overflows", t + "f 1 2 99999999999999999999999\n",
                "f.obj:4: position index in \"99999999999999999999999\" is out of range"),
        refused("nan_coordinate", std::string("v 0 nan 0\n") + t + "f 2 3 4\n",
                "f.obj:1: coordinate \"nan\" is not a finite number"),
        refused("infinite_coordinate", "v inf 0 0\n",
                "f.obj:1: coordinate \"inf\" is not a finite"),
        refused("number_1e400", "v 0 0 1e400\n", "f.obj:1: coordinate \"1e400\" is out of range"),
        refused("number_minus_1e400", "v -1e400 0 0\n", "f.obj:1: coordinate \"-1e400\" is out"),
        refused("past_float_range", "v 1e39 0 0\n", "f.obj:1: coordinate \"1e39\" is out of range"),
        refused("nan_normal", t + "vn 0 nan 1\nf 1//1 2//1 3//1\n",
                "f.obj:4: coordinate \"nan\" is not a finite number"),
        read("face_of_two_vertices", t + "f 1 2\nf 1 2 3\n", 1,
             "skipped 1 face(s) with fewer than 3 vertices (the first on line 4)"),
        read("face_of_one_vertex", t + "f 1\nf 1 2 3\n", 1, "fewer than 3 vertices"),
        refused("only_short_faces", t + "f 1 2\nf 3\n", "f.obj: holds no faces"),
        read("quad", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", 2),
        // An L of 6 corners: ear clipping makes 4 triangles, none outside the L.
        read("concave_polygon",
             "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n", 4),
        read("polygon_of_100000_vertices", "@big polygon", 99998),
        read("normals_on_some_faces", t + "v 1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 2 4 3\n", 2,
             "1 of 2 faces have no normals; theirs are smoothed"),
        read("crlf", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n", 1),
        read("cr_only", "v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r", 1),
        read("no_final_newline", t + "f 1 2 3", 1),
        read("utf8_byte_order_mark", std::string("\xEF\xBB\xBF") + t + "f 1 2 3\n", 1),
        read("utf16_little_endian", utf16(t + "f 1 2 3\n", true), 1),
        read("utf16_big_endian", utf16(std::string("# box\r\n") + t + "f 1 2 3\r\n", false), 1),
        refused("binary_with_nul", garbage(true), "f.obj:"),
        refused("binary_garbage", garbage(false), "f.obj"),
        refused("truncated_vertex", t + "v 1.0 2.0\n", "f.obj:4: a vertex position needs 3"),
        refused("truncated_face_vertex", t + "f 1 2 3/\n",
                "f.obj:4: face vertex \"3/\" is not V, V/T, V//N or V/T/N"),
        refused("face_vertex_not_a_number", t + "f 1 2 x\n",
                "f.obj:4: face vertex \"x\" is not V, V/T, V//N or V/T/N"),
        refused("face_vertex_fraction", t + "f 1 2 3.5\n", "f.obj:4: face vertex \"3.5\""),
        refused("texcoord_out_of_range", t + "vt 0 0\nf 1/1 2/2 3/1\n",
                "f.obj:5: texture coordinate index 2 in \"2/2\" is out of range: 1 defined"),
        refused("normal_out_of_range", t + "vn 0 0 1\nf 1//1 2//2 3//1\n",
                "f.obj:5: normal index 2 in \"2//2\" is out of range"),
        refused("normal_index_zero", t + "vn 0 0 1\nf 1//0 2//1 3//1\n", "f.obj:5: normal index 0"),
        refused("normal_of_two_numbers", t + "vn 0 1\n", "f.obj:4: a normal needs 3 coordinates"),
        refused("texcoord_without_numbers", t + "vt\n", "f.obj:4: a texture coordinate needs"),
        read("number_with_trailing_junk", "v 0 0 3.1+e2\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", 1,
             "f.obj:1: \"3.1+e2\" read as 3.1"),
        read("plus_signs", "v +0 +0 +0\nv +1 0 0\nv 0 +1 0\nf +1 +2 +3\n", 1),
        read("tabs_and_spaces", "v\t0  0\t0\nv 1 0 0\nv 0 1 0\nf\t1 2   3\n", 1),
        read("comment_after_data", "v 0 0 0 # origin\nv 1 0 0\nv 0 1 0\nf 1 2 3 # the face\n", 1),
        read("vertex_colours", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n", 1),
        read("vertex_w", "v 0 0 0 1\nv 1 0 0 1\nv 0 1 0 1\nf 1 2 3\n", 1),
        read("groups_merged", t + "v 1 1 0\ng a\nf 1 2 3\ng b\nf 2 4 3\no c\nf 1 2 4\n", 3),
        read("missing_material_library",
             std::string("mtllib none.mtl\nusemtl red\n") + t + "f 1 2 3\n", 1),
        read("all_index_forms", t + "vt 0 0\nvn 0 0 1\nf 1/1/1 2//1 3/1\n", 1),
        read("long_comment_line", "@long comment", 1),
        read("unknown_keywords", std::string("s off\nusemtl x\ncstype bezier\n") + t + "f 1 2 3\n",
             1),
        // Tags make tinyobjloader allocate 300 KB a line; they never reach it.
        read("tag_lines",
             std::string("t crease 8192/8192/8192\n") + t + "t a 8192/8192/8192\nf 1 2 3\n", 1),
        refused("sign_before_sign", "v +-1 0 0\n", "f.obj:1: coordinate \"+-1\" is not a number"),
        refused("vertical_tab_in_face", t + "f 1 2 \v3\n", "f.obj:4: face vertex"),
        read("form_feed_keyword", t + "\ff 1 2 3\nf 1 2 3\n", 1),
    };
}

void PrintTo(const ObjCase& c, std::ostream* os) {
    *os << c.name;
}

// The large inputs are made when their case runs, not when the table is: every test process
// of the suite builds the table.
std::string textOf(const ObjCase& c) {
    if (c.text == "@big polygon") return bigPolygon(100000);
    if (c.text == "@long comment") {
        return std::string("# ") + std::string(1 << 20, 'x') + "\n" + kTriangle + "f 1 2 3\n";
    }
    return c.text;
}

class ObjTable : public ::testing::TestWithParam<ObjCase> {};

TEST_P(ObjTable, IsRefusedWithFileAndLineOrReadAsAViewerWould) {
    const ObjCase& c = GetParam();
    if (!c.error.empty()) {
        try {
            (void)parseObjText(textOf(c), "f.obj");
            FAIL() << "read, but expected: " << c.error;
        } catch (const MeshError& e) {
            EXPECT_NE(std::string(e.what()).find(c.error), std::string::npos)
                << "message: " << e.what() << "\nexpected: " << c.error;
            // One line: a message, not a dump of the file.
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        }
        return;
    }
    const ObjContents obj = parseObjText(textOf(c), "f.obj");
    EXPECT_EQ(obj.soup.triangleCount(), c.triangles);
    std::string warnings;
    for (const std::string& w : obj.warnings) warnings += w + "\n";
    if (c.warning.empty()) {
        EXPECT_TRUE(obj.warnings.empty()) << warnings;
    } else {
        EXPECT_NE(warnings.find(c.warning), std::string::npos) << warnings;
    }
}

INSTANTIATE_TEST_SUITE_P(Inputs, ObjTable, ::testing::ValuesIn(cases()),
                         [](const auto& p) { return p.param.name; });

// The line a message names ("f.obj:4: ..."), or 0 when it names none (the whole file).
int lineNamed(const std::string& message) {
    const std::size_t at = message.find("f.obj:");
    if (at == std::string::npos) return 0;
    std::size_t i = at + 6;
    int line = 0;
    while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i]))) {
        line = line * 10 + (message[i++] - '0');
    }
    return i > at + 6 && i < message.size() && message[i] == ':' ? line : 0;
}

// A comment line put before each input the table refuses at a line moves that line by one: the
// number is the reader's own count of the lines it read, not one it happens to agree with.
TEST(ObjTable, EachRefusalNamesTheLineTheReaderFoundItOn) {
    int shifted = 0;
    for (const ObjCase& c : cases()) {
        const int line = lineNamed(c.error);
        if (line == 0) continue;  // read, or refused as a whole
        try {
            (void)parseObjText("# one more line\n" + textOf(c), "f.obj");
            ADD_FAILURE() << c.name << ": read once a comment came first";
        } catch (const MeshError& e) {
            EXPECT_EQ(lineNamed(e.what()), line + 1) << c.name << ": " << e.what();
        }
        ++shifted;
    }
    EXPECT_GT(shifted, 0) << "no refusal in the table names a line";
}

TEST(ObjReader, NegativeIndicesCountBackFromTheLastVertexSoFar) {
    const ObjContents obj =
        parseObjText("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf 1 2 -1\n", "f.obj");
    ASSERT_EQ(obj.soup.triangleCount(), 2u);
    EXPECT_EQ(obj.soup.positions[obj.soup.triangles[5]], glm::vec3(5, 5, 5));
    EXPECT_EQ(obj.soup.positions[obj.soup.triangles[2]], glm::vec3(0, 1, 0));
}

// The soup's total area, each triangle checked to face +z (counter-clockwise from above); with
// `flatAllowed`, triangles of no area pass too (a keyhole's seam makes them).
float areaFacingUp(const TriangleSoup& s, bool flatAllowed) {
    float area = 0.0f;
    for (std::size_t t = 0; t < s.triangleCount(); ++t) {
        const glm::vec3 a = s.positions[s.triangles[t * 3]],
                        b = s.positions[s.triangles[t * 3 + 1]],
                        c = s.positions[s.triangles[t * 3 + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        EXPECT_TRUE(flatAllowed ? n.z >= 0.0f : n.z > 0.0f)
            << "triangle " << t << " is wound the other way";
        area += 0.5f * glm::length(n);
    }
    return area;
}

TEST(ObjReader, ConcavePolygonsAreCutInsideTheirOutline) {
    // The L's area is 3; a fan from corner 1 would cover 4 (one triangle outside the L).
    const ObjContents obj = parseObjText(
        "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n", "f.obj");
    EXPECT_NEAR(areaFacingUp(obj.soup, false), 3.0f, 1e-5f);
}

// The values are the check's own reading, which its warnings describe: tinyobjloader would read
// "1e" as 0 and "0e400" as NaN.
TEST(ObjReader, NumbersAreWhatTheWarningsSay) {
    const ObjContents obj =
        parseObjText("v 1e 0 0\nv 0 1 0\nv 0 0 1\nvn 0e400 0 1\nf 1//1 2//1 3//1\n", "f.obj");
    EXPECT_EQ(obj.soup.positions[0], glm::vec3(1, 0, 0));
    ASSERT_EQ(obj.soup.cornerNormals.size(), 3u);
    EXPECT_EQ(obj.soup.cornerNormals[0], glm::vec3(0, 0, 1));
    ASSERT_FALSE(obj.warnings.empty());
    EXPECT_NE(obj.warnings[0].find("\"1e\" read as 1"), std::string::npos) << obj.warnings[0];
}

// A keyhole: a square with a square hole, joined by a seam whose corners repeat. The repeated
// corners do not block the ears; the cut covers the ring's area (16 - 4) and nothing more.
TEST(ObjReader, AKeyholePolygonIsCutWithinItsRing) {
    const ObjContents obj = parseObjText(
        "v 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\nv 1 1 0\nv 1 3 0\nv 3 3 0\nv 3 1 0\n"
        "f 1 2 3 4 1 5 6 7 8 5\n",
        "f.obj");
    EXPECT_NEAR(areaFacingUp(obj.soup, true), 12.0f, 1e-4f);
}

TEST(ObjReader, FileNormalsAreKeptPerCorner) {
    const ObjContents obj =
        parseObjText(kTriangle + "vn 0 0 1\nvn 1 0 0\nf 1//1 2//2 3//1\n", "f.obj");
    ASSERT_EQ(obj.soup.cornerNormals.size(), 3u);
    EXPECT_EQ(obj.soup.cornerNormals[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(obj.soup.cornerNormals[2], glm::vec3(0, 0, 1));
}

TEST(ObjReader, AFileWithoutNormalsHasNoCornerNormals) {
    EXPECT_TRUE(parseObjText(kTriangle + "f 1 2 3\n", "f.obj").soup.cornerNormals.empty());
}

TEST(ObjReader, WarningsStopAtAFewAndCountTheRest) {
    std::string text = kTriangle + "f 1 2 3\n";
    for (int i = 0; i < 50; ++i) text += "v 1.5x 0 0\n";
    const ObjContents obj = parseObjText(text, "f.obj");
    EXPECT_LE(obj.warnings.size(), 10u);
    EXPECT_NE(obj.warnings.back().find("more warning(s)"), std::string::npos);
}

// Files: the reader's own checks before any byte is parsed.
TEST(ObjFile, MissingFolderUnreadableAndTooLargeFilesAreRefusedByName) {
    const auto dir = test::freshTestFolder("obj_files");
    auto message = [](const std::filesystem::path& p) -> std::string {
        try {
            (void)readObjFile(p);
        } catch (const MeshError& e) {
            return e.what();
        }
        return "(read)";
    };
    EXPECT_EQ(message(dir / "none.obj"), (dir / "none.obj").string() + ": no such file");
    std::filesystem::create_directory(dir / "folder.obj");
    EXPECT_EQ(message(dir / "folder.obj"),
              (dir / "folder.obj").string() + ": is a folder, not a file");

    // A socket cannot be opened as a file, even by root (who reads a mode-000 file).
    const std::filesystem::path sock = dir / "socket.obj";
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", sock.c_str());
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    EXPECT_NE(message(sock).find(sock.string() + ": cannot be read"), std::string::npos)
        << message(sock);
    ::close(fd);

    // A sparse file past the limit: refused from its size, without reading 513 MiB.
    const std::filesystem::path big = dir / "big.obj";
    { std::ofstream(big) << "v 0 0 0\n"; }
    std::filesystem::resize_file(big, kMaxObjFileBytes + (1u << 20));
    EXPECT_EQ(message(big),
              big.string() + ": larger than 512 MiB; an OBJ file is read up to that size");

    const std::filesystem::path good = dir / "good.obj";
    { std::ofstream(good) << kTriangle << "f 1 2 3\n"; }
    EXPECT_EQ(readObjFile(good).soup.triangleCount(), 1u);
}

}  // namespace
}  // namespace phonglab
