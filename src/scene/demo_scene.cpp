// The demo scenes' values: each chosen so that its switch changes a large part of the image
// (tests/gl/demo_scene_test.cpp measures it).
#include "scene/demo_scene.h"

#include <stdexcept>

namespace phonglab {

std::optional<std::size_t> demoSceneNamed(std::string_view name) {
    for (std::size_t i = 0; i < kDemoScenes.size(); ++i) {
        if (kDemoScenes[i].name == name) return i;
    }
    return std::nullopt;
}

std::string demoSceneList(std::string_view prefix) {
    std::string s;
    for (std::size_t i = 0; i < kDemoScenes.size(); ++i) {
        s += (i == 0                        ? ""
              : i + 1 == kDemoScenes.size() ? " or "
                                            : ", ") +
             std::string(prefix) + std::string(kDemoScenes[i].name);
    }
    return s;
}

std::size_t demoSceneFor(std::string_view name) {
    const auto i = demoSceneNamed(name);
    if (!i) throw std::logic_error("no demo scene named " + std::string(name));
    return *i;
}

namespace {

// A plane (normal +y) with the light just below its level beyond its far edge: N.L < 0 on the
// whole top, so the guard removes the highlight that reflect(-L, N) still puts towards the
// camera. A low shininess widens that highlight to most of the plane.
Scene guardDemo() {
    Scene s;
    s.objects[0].mesh = meshSpecOf("plane");
    s.objects[0].scale = {2.0f, 1.0f, 2.0f};
    s.lights[0].position = {0.0f, -0.2f, -2.6f};
    s.materials[0].shininess = 8.0f;
    s.camera.position = {0.0f, 1.0f, 3.2f};
    s.camera.target = {0.0f, -0.2f, 0.0f};
    return s;
}

// Squashed along y and turned about z: the scale is not uniform, so mat3(model) tilts the
// normals towards the long axis.
Scene normalMatrixDemo() {
    Scene s;
    s.objects[0].mesh = meshSpecOf("sphere");
    s.objects[0].scale = {1.8f, 0.5f, 1.0f};
    s.objects[0].rotate = {30.0f, {0.0f, 0.0f, 1.0f}};
    s.camera.position = {0.0f, 0.3f, 3.2f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    return s;
}

// The light placed where the front face (z = 0.5) mirrors it to the camera near the face's
// top-left corner, so that Phong's highlight sits at a vertex; a sphere of 8 segments beside.
Scene gouraudDemo() {
    Scene s;
    s.objects[0].translate = {-0.85f, 0.0f, 0.0f};
    Object sphere;
    sphere.mesh = meshSpecOf("sphere:8");
    sphere.translate = {0.9f, 0.0f, 0.0f};
    sphere.scale = glm::vec3(0.6f);
    s.objects.push_back(sphere);
    s.lights[0].position = {-1.52f, 0.52f, 2.5f};
    s.materials[0].ambient = 0.2f;
    s.materials[0].specular = 0.8f;
    s.camera.position = {-0.8f, 0.3f, 5.0f};
    s.camera.target = {-0.5f, 0.1f, 0.0f};  // the light cube in view too
    s.edges = true;
    return s;
}

// The Materials chapter's scene at a time when the colour is warm (t = 1: (0.91, 0.64, 0.96)
// before the terms' factors), its material the chapter's: ambient and diffuse (1, 0.5, 0.31),
// specular (0.5, 0.5, 0.5), shininess 32; the default view, the light cube in it.
Scene materialsDemo() {
    Scene s;
    s.lightColorAnimation = true;
    s.colorTime = 1.0f;
    MaterialSpec& m = s.materials[0];
    m.ambientColor = glm::vec3(1.0f, 0.5f, 0.31f);
    m.diffuseColor = glm::vec3(1.0f, 0.5f, 0.31f);
    m.specularColor = glm::vec3(0.5f);
    m.shininess = 32.0f;
    return s;
}

// The Lighting maps chapter's scene: its light's strengths (ambient 0.2, diffuse 0.5, specular
// 1) as the material's, shininess 64, the built-in crate's diffuse and specular maps; the light
// low in front, where the front face mirrors it to the camera on the steel diagonal: the one
// highlight, on steel, none on the wood beside it.
Scene lightingMapsDemo() {
    Scene s;
    s.camera.position = {1.2f, 1.0f, 2.8f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.lights[0].position = {-0.4f, -0.2f, 2.2f};
    MaterialSpec& m = s.materials[0];
    m.ambient = 0.2f;
    m.diffuse = 0.5f;
    m.specular = 1.0f;
    m.shininess = 64.0f;
    m.maps = {"builtin:crate", "builtin:crate-specular", ""};
    return s;
}

}  // namespace

Scene demoScene(std::size_t demo) {
    // By name, not position: the table's order is the panel's, free to change.
    const std::string_view name = kDemoScenes.at(demo).name;
    if (name == "guard") return guardDemo();
    if (name == "normal-matrix") return normalMatrixDemo();
    if (name == "gouraud") return gouraudDemo();
    if (name == "materials") return materialsDemo();
    if (name == "lighting-maps") return lightingMapsDemo();
    throw std::logic_error("the demo scene " + std::string(name) + " has no builder");
}

}  // namespace phonglab
