// Scene files: the documented example reads back, save/load/save is byte-stable, and every bad
// file gets one clear line naming the file and the JSON path (or line and column).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "geometry/mesh_spec.h"
#include "io/scene_file.h"
#include "scene/scene_json.h"
#include "scene/usage_error.h"

namespace phonglab {
namespace {

namespace fs = std::filesystem;

fs::path tempFile(const std::string& name, const std::string& text) {
    const fs::path dir = fs::path(PHONGLAB_TEST_TMP) / "scene-files";
    fs::create_directories(dir);
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

// The complete example of docs/SCENE_FORMAT.md (and of the issue that asked for the format).
const char* kExample = R"({
  "format": "phonglab-scene", "version": 1,
  "size": [800, 600], "background": [0.1, 0.1, 0.1], "time": null, "light_cubes": true,
  "camera": {"position": [-1.2, -0.8, 3.4], "target": [0.5, 0.4, 0.9], "fov": 45},
  "shading": {"evaluate": "fragment", "specular": "phong", "normals": "interpolated",
              "space": "world", "specular_guard": true, "normal_matrix": true},
  "lights": [{"kind": "point", "position": [1.2, 1.0, 2.0], "color": [1, 1, 1], "attenuation": [1, 0, 0]}],
  "materials": [{"color": [1.0, 0.5, 0.31], "ambient": 0.5, "diffuse": 1.0, "specular": 0.5, "shininess": 32}],
  "objects": [{"mesh": "cube", "material": 0, "translate": [0, 0, 0], "rotate": [0, 0, 1, 0], "scale": [1, 1, 1]}]
})";

TEST(SceneFile, TheDocumentedExampleIsTheDefaultScene) {
    EXPECT_EQ(loadSceneFile(tempFile("example.json", kExample)), Scene{});
}

TEST(SceneFile, OmittedKeysTakeTheirDefaults) {
    const Scene s = loadSceneFile(tempFile(
        "minimal.json", R"({"format": "phonglab-scene", "version": 1, "size": [64, 48]})"));
    Scene expected;
    expected.width = 64;
    expected.height = 48;
    EXPECT_EQ(s, expected);
}

Scene richScene() {
    Scene s;
    s.time = 2.5;
    s.lights = {Light{}, Light{}, Light{}};
    s.lights[1].kind = LightKind::Directional;
    s.lights[1].direction = {-0.2f, -1.0f, -0.3f};
    s.lights[2].kind = LightKind::Spot;
    s.lights[2].cutoffDegrees = {10.0f, 15.5f};
    s.lights[2].attenuation = {1.0f, 0.09f, 0.032f};
    // By name, so that a new member of MaterialSpec keeps its default here.
    MaterialSpec& m = s.materials.emplace_back();
    m.color = {0.2f, 0.6f, 0.9f};
    m.ambient = 0.1f;
    m.diffuse = 0.7f;
    m.specular = 1.0f;
    m.shininess = 128.0f;
    m.diffuseColor = glm::vec3(0.1f, 0.2f, 0.3f);
    s.objects.push_back({meshSpecOf("sphere"),
                         1,
                         {1.5f, 0.0f, 0.0f},
                         {30.0f, {1, 0.3f, 0.5f}},
                         {0.6f, 1.4f, 1.6f}});
    s.shading.evaluate = Evaluate::Vertex;
    s.shading.specular = SpecularModel::Blinn;
    s.camera.position = {3.14159274f, -0.1f, 1.0f / 3.0f};
    return s;
}

TEST(SceneFile, SaveLoadAndSaveAgainGivesTheSameBytesAndTheSameScene) {
    const Scene s = richScene();
    const fs::path p = fs::path(PHONGLAB_TEST_TMP) / "scene-files" / "rich.json";
    fs::create_directories(p.parent_path());
    saveSceneFile(p, s);
    const Scene back = loadSceneFile(p);
    EXPECT_EQ(back, s);
    EXPECT_EQ(sceneJsonText(back), sceneJsonText(s));
    std::ifstream in(p, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(bytes, sceneJsonText(s));
}

// The learner's program is written relative to the scene file and found beside it again,
// wherever phonglab is run from; the saved text names the files as the folder has them.
TEST(SceneFile, AProgramIsWrittenRelativeToTheSceneFileAndFoundBesideIt) {
    const fs::path dir = fs::path(PHONGLAB_TEST_TMP) / "scene-files" / "program";
    fs::create_directories(dir / "shaders");
    Scene s;
    s.program = LearnerShaderFiles{(dir / "shaders" / "mine.vert").string(),
                                   (dir / "shaders" / "mine.frag").string()};
    saveSceneFile(dir / "lesson.json", s);
    std::ifstream in(dir / "lesson.json");
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(
        text.find(R"("program": {"vertex": "shaders/mine.vert", "fragment": "shaders/mine.frag"})"),
        std::string::npos)
        << text;
    EXPECT_EQ(loadSceneFile(dir / "lesson.json"), s);
    EXPECT_FALSE(loadSceneFile(dir / "lesson.json").program->vertex.empty());
    // A scene without one writes none.
    EXPECT_EQ(sceneJsonText(Scene{}).find("program"), std::string::npos);
}

// A material's map files are written relative to the scene file and found beside it; a
// built-in keeps its name, and a map left out is null.
TEST(SceneFile, MapFilesAreWrittenRelativeToTheSceneFileAndFoundBesideIt) {
    const fs::path dir = fs::path(PHONGLAB_TEST_TMP) / "scene-files" / "maps";
    fs::create_directories(dir / "maps");
    Scene s;
    s.materials[0].maps = {(dir / "maps" / "wood.png").string(), "builtin:crate-specular", ""};
    s.mapFilter = TextureFilter::Nearest;
    saveSceneFile(dir / "crate.json", s);
    std::ifstream in(dir / "crate.json");
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find(R"("diffuse-map": "maps/wood.png")"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("specular-map": "builtin:crate-specular")"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("filter": "nearest")"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("emission-map": null)"), std::string::npos) << text;
    EXPECT_EQ(loadSceneFile(dir / "crate.json"), s);
    // Found from the file's folder, not the one phonglab runs in.
    EXPECT_EQ(loadSceneFile(dir / "crate.json").materials[0].maps[0],
              (dir / "maps" / "wood.png").lexically_normal().string());
}

struct BadFile {
    std::string name;
    std::string text;
    std::string expected;  // a piece of the message after the file name
};

void PrintTo(const BadFile& b, std::ostream* os) {
    *os << b.name;
}

std::string doc(const std::string& body) {
    return R"({"format": "phonglab-scene", "version": 1)" + (body.empty() ? "" : ", " + body) + "}";
}

class BadSceneFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadSceneFile, IsRefusedWithOneLineNamingTheFile) {
    const fs::path p = tempFile(GetParam().name + ".json", GetParam().text);
    try {
        loadSceneFile(p);
        FAIL() << "accepted";
    } catch (const UsageError& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.rfind(p.string(), 0), 0u) << msg;
        EXPECT_NE(msg.find(GetParam().expected), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadSceneFile,
    ::testing::Values(
        BadFile{"syntax", "{\n  \"format\": \"phonglab-scene\",\n  \"version\": 1,,\n}",
                ":3:16: not valid JSON"},
        BadFile{"truncated", "{\"format\": \"phonglab-scene\", \"version\": 1, \"size\": [8",
                ":1:54: not valid JSON"},
        BadFile{"empty", "", "not valid JSON"},
        // Found by fuzzing: nlohmann throws out_of_range, not parse_error, for such a number.
        BadFile{"number_overflow", "{\"format\": 777000000001E690586731}\n",
                ":1:12: the number 777000000001E690586731 is out of range"},
        BadFile{"number_overflow_later", doc(R"("size": [800, 6e400])"), ":1:58: the number 6e400"},
        BadFile{"not_an_object", "[1, 2]", "/: expected an object"},
        BadFile{"no_format", R"({"version": 1})", "/format: missing"},
        BadFile{"wrong_format", R"({"format": "gltf", "version": 1})",
                "/format: expected \"phonglab-scene\", got \"gltf\""},
        BadFile{"no_version", R"({"format": "phonglab-scene"})", "/version: missing"},
        BadFile{"future_version", R"({"format": "phonglab-scene", "version": 2})",
                "/version: this phonglab reads version 1, got 2"},
        // A version is a whole number: 1.0 compared equal to 1 and was read.
        BadFile{"float_version", R"({"format": "phonglab-scene", "version": 1.0})",
                "/version: this phonglab reads version 1, got 1.0"},
        BadFile{"unknown_key", doc(R"("shininess": 3)"), "/shininess: unknown key"},
        BadFile{"unknown_camera_key", doc(R"("camera": {"pos": [0, 0, 3]})"),
                "/camera/pos: unknown key"},
        BadFile{"camera_not_object", doc(R"("camera": [0, 0, 3])"), "/camera: expected an object"},
        BadFile{"size_type", doc(R"("size": "800x600")"),
                "/size: expected 2 whole numbers in 1..16384, got \"800x600\""},
        BadFile{"size_range", doc(R"("size": [0, 600])"), "/size: expected 2 whole numbers"},
        BadFile{"size_fraction", doc(R"("size": [800.5, 600])"), "/size: expected 2 whole numbers"},
        BadFile{"background_range", doc(R"("background": [0, 0, 2])"),
                "/background: expected 3 numbers in [0, 1], got [0,0,2]"},
        BadFile{"fov_range", doc(R"("camera": {"fov": 180})"),
                "/camera/fov: expected a number in [0.01, 179.99]"},
        BadFile{"fov_string", doc(R"("camera": {"fov": "45"})"), "/camera/fov: expected a number"},
        BadFile{"time_string", doc(R"("time": "now")"),
                "/time: expected a number in [-1e+07, 1e+07] or null, got \"now\""},
        BadFile{"evaluate_unknown", doc(R"("shading": {"evaluate": "pixel"})"),
                "/shading/evaluate: expected one of fragment or vertex"},
        BadFile{"guard_string", doc(R"("shading": {"specular_guard": "on"})"),
                "/shading/specular_guard: expected true or false"},
        BadFile{
            "attenuation_negative",
            doc(R"("lights": [{"kind": "point"}, {"kind": "point", "attenuation": [1, -2, 0]}])"),
            "/lights/1/attenuation: expected 3 numbers in [0, 1000], not all zero (a length of at "
            "least "
            "1e-06), got [1,-2,0]"},
        BadFile{"light_kind", doc(R"("lights": [{"kind": "area"}])"),
                "/lights/0/kind: expected one of point, directional or spot"},
        BadFile{
            "directional_position",
            doc(R"("lights": [{"kind": "directional", "position": [1, 2, 3]}])"),
            "/lights/0/position: not a key of this kind of light; expected kind, direction, color"},
        BadFile{"cutoff_order", doc(R"("lights": [{"kind": "spot", "cutoff": [20, 10]}])"),
                "/lights/0/cutoff: expected 2 numbers"},
        BadFile{"no_lights", doc(R"("lights": [])"), "/lights: expected 1 to 8 entries, got 0"},
        BadFile{"nine_lights", doc(R"("lights": [{}, {}, {}, {}, {}, {}, {}, {}, {}])"),
                "/lights: expected 1 to 8 entries, got 9"},
        BadFile{"lights_not_list", doc(R"("lights": {"kind": "point"})"),
                "/lights: expected a list"},
        BadFile{"light_not_object", doc(R"("lights": [3])"),
                "/lights/0: expected an object, got 3"},
        BadFile{"material_missing", doc(R"("objects": [{"material": 1}])"),
                "/objects/0/material: material 1 does not exist (there is 1 material"},
        BadFile{"material_negative", doc(R"("objects": [{"material": -1}])"),
                "/objects/0/material: expected a whole number >= 0"},
        BadFile{"shininess_zero", doc(R"("materials": [{"shininess": 0}])"),
                "/materials/0/shininess: expected a number in (0, 4096]"},
        BadFile{"shininess_tiny", doc(R"("materials": [{"shininess": 1e-50}])"),
                "/materials/0/shininess: expected a number in (0, 4096]"},
        BadFile{"mesh_unknown", doc(R"("objects": [{"mesh": "teapot"}])"),
                "/objects/0/mesh: expected a string: cube, cube:N (1..1024), sphere"},
        BadFile{"rotate_zero_axis", doc(R"("objects": [{"rotate": [30, 0, 0, 0]}])"),
                "/objects/0/rotate: expected [degrees, x, y, z]"},
        BadFile{"rotate_huge_axis", doc(R"("objects": [{"rotate": [30, 1e30, 1e30, 0]}])"),
                "/objects/0/rotate: expected"},
        BadFile{"scale_zero", doc(R"("objects": [{"scale": [0, 1, 1]}])"),
                "/objects/0/scale: expected 3 numbers in [0.001, 1000]"},
        BadFile{"camera_on_target",
                doc(R"("camera": {"position": [1, 1, 1], "target": [1, 1, 1]})"),
                "/camera: must differ"},
        // A NUL ends a file name for the system: "a\0b.obj" had opened "a", and been called so.
        BadFile{"mesh_nul", doc(R"("objects": [{"mesh": "a\u0000b.obj"}])"),
                "/objects/0/mesh: expected a string"},
        // The second of two equal keys had silently won.
        BadFile{"duplicate_key", doc(R"("size": [80, 60], "size": [40, 30])"),
                "/size: given twice"},
        BadFile{"duplicate_light_key",
                doc(R"("lights": [{"kind": "point", "color": [1, 0, 0]}, {"kind": "point", )"
                    R"("color": [1, 0, 0], "color": [0, 1, 0]}])"),
                "/lights/1/color: given twice"},
        BadFile{"garbage_after", doc("") + " {\"more\": 1}",
                ":1:44: not valid JSON: syntax error "
                "while parsing value - unexpected '{'; expected end of input"},
        BadFile{"deep", std::string(100000, '[') + std::string(100000, ']'),
                "nested deeper than 16 levels"},
        // The learner's program: both stages, file names, nothing else.
        BadFile{"program_one_stage", doc(R"("program": {"vertex": "a.vert"})"),
                "/program/fragment: missing; a program needs both stages"},
        BadFile{"program_not_object", doc(R"("program": "a.vert")"),
                "/program: expected an object"},
        BadFile{"program_unknown_key",
                doc(R"("program": {"vertex": "a.vert", "fragment": "a.frag", "geometry": "g"})"),
                "/program/geometry: unknown key; expected vertex and fragment"},
        BadFile{"program_not_a_name", doc(R"("program": {"vertex": 3, "fragment": "a.frag"})"),
                "/program/vertex: expected a file name, got 3"},
        BadFile{"program_nul", doc(R"("program": {"vertex": "a\u0000b", "fragment": "a.frag"})"),
                "/program/vertex: expected a file name"}),
    [](const auto& p) { return p.param.name; });

// A file name is bytes; a scene file is JSON, which holds only UTF-8. A name that is not is
// refused by where it is in the scene, never written changed (nlohmann threw type_error 316).
TEST(SceneFile, ANameThatIsNotUtf8IsRefusedByItsPlace) {
    Scene scene;
    scene.objects[0].mesh = meshSpecOf("m\xFF.obj");
    try {
        (void)sceneJsonText(scene);
        FAIL() << "a name with the byte FF was written";
    } catch (const UsageError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("/objects/0/mesh"), std::string::npos) << m;
        EXPECT_NE(m.find("m\\xFF.obj"), std::string::npos) << m;
        EXPECT_NE(m.find("not UTF-8"), std::string::npos) << m;
    }
    scene.objects[0].mesh = meshSpecOf("caf\xC3\xA9.obj");  // UTF-8 is written as it is
    EXPECT_NE(sceneJsonText(scene).find("caf\xC3\xA9.obj"), std::string::npos);
}

TEST(SceneFile, AFileLargerThanTheLimitIsRefusedWithoutParsing) {
    const fs::path p = tempFile("huge.json", std::string(kMaxSceneFileBytes + 10, ' '));
    try {
        loadSceneFile(p);
        FAIL() << "accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
    }
}

TEST(SceneFile, AMissingFileNamesItself) {
    try {
        loadSceneFile("/nonexistent/scene.json");
        FAIL() << "accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.json: cannot read"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace phonglab
