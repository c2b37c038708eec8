// The demo scenes' values: each chosen so that what it shows changes a large part of the image
// (tests/gl/demo_scene_test.cpp measures it); the chapters' scenes as their programs set them.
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

// Light casters' and Multiple lights' scene: the chapters' ten crates at their cubePositions,
// crate i turned by 20i degrees about (1, 0.3, 0.5), the camera at (0, 0, 3) looking down -z
// (45 degrees, 0.1 to 100), 800x600, the crate's maps with shininess 32 sampled through mipmaps
// (the chapters' GL_LINEAR_MIPMAP_LINEAR); the strengths are the lights' (the material's are 1).
// No light yet: each chapter's own.
Scene cratesScene() {
    Scene s;
    s.width = 800;
    s.height = 600;
    s.background = glm::vec3(0.1f);
    s.camera.position = {0.0f, 0.0f, 3.0f};
    s.camera.target = {0.0f, 0.0f, 2.0f};
    s.camera.up = {0.0f, 1.0f, 0.0f};
    s.camera.fovDegrees = 45.0f;
    s.camera.nearPlane = 0.1f;
    s.camera.farPlane = 100.0f;
    s.mapFilter = TextureFilter::Mipmap;
    MaterialSpec& m = s.materials[0];
    m.ambient = m.diffuse = m.specular = 1.0f;
    m.shininess = 32.0f;
    m.maps = {"builtin:crate", "builtin:crate-specular", ""};
    s.objects.clear();
    for (std::size_t i = 0; i < kChapterCratePositions.size(); ++i) {
        Object o;
        o.translate = kChapterCratePositions[i];
        o.rotate = {20.0f * static_cast<float>(i), {1.0f, 0.3f, 0.5f}};
        s.objects.push_back(o);
    }
    s.lights.clear();
    return s;
}

Light termLight(LightKind kind, float ambient, float diffuse, float specular) {
    Light l;
    l.kind = kind;
    l.ambient = glm::vec3(ambient);
    l.diffuse = glm::vec3(diffuse);
    l.specular = glm::vec3(specular);
    return l;
}

// The chapters' attenuation, 1 / (1 + 0.09 d + 0.032 d^2): a range of about 50.
constexpr glm::vec3 kChapterAttenuation{1.0f, 0.09f, 0.032f};

// 5.1: the sun, shining along (-0.2, -1, -0.3), ambient 0.2, diffuse 0.5, specular 1.
Scene lightCastersDirectionalDemo() {
    Scene s = cratesScene();
    Light l = termLight(LightKind::Directional, 0.2f, 0.5f, 1.0f);
    l.direction = {-0.2f, -1.0f, -0.3f};
    s.lights.push_back(l);
    return s;
}

// 5.2: the point light at (1.2, 1, 2), its cube drawn, the same terms, attenuated.
Scene lightCastersPointDemo() {
    Scene s = cratesScene();
    Light l = termLight(LightKind::Point, 0.2f, 0.5f, 1.0f);
    l.position = {1.2f, 1.0f, 2.0f};
    l.attenuation = kChapterAttenuation;
    s.lights.push_back(l);
    return s;
}

// 5.3 and 5.4: the flashlight, at the camera and shining where it looks, ambient 0.1, diffuse
// 0.8, specular 1, attenuated; 5.3 cut hard at 12.5 degrees with its ambient undimmed, 5.4 soft
// out to 17.5 with its ambient attenuated. The chapters draw no light cube.
Light flashlight(float inner, float outer) {
    Light l = termLight(LightKind::Spot, 0.1f, 0.8f, 1.0f);
    l.followCamera = true;
    l.cutoffDegrees = {inner, outer};
    l.attenuation = kChapterAttenuation;
    return l;
}
Scene lightCastersSpotDemo() {
    Scene s = cratesScene();
    Light l = flashlight(12.5f, 12.5f);
    l.ambientFalloff = AmbientFalloff::None;
    s.lights.push_back(l);
    return s;
}
Scene lightCastersSpotSoftDemo() {
    Scene s = cratesScene();
    s.lights.push_back(flashlight(12.5f, 17.5f));
    return s;
}

// 6: the sun (0.05, 0.4, 0.5), four point lights at the chapter's pointLightPositions (0.05,
// 0.8, 1, attenuated; their cubes drawn, white) and the flashlight (0, 1, 1, 12.5 to 15
// degrees, all three terms times the attenuation and the cone).
Scene multipleLightsDemo() {
    Scene s = cratesScene();
    Light sun = termLight(LightKind::Directional, 0.05f, 0.4f, 0.5f);
    sun.direction = {-0.2f, -1.0f, -0.3f};
    s.lights.push_back(sun);
    for (const glm::vec3& p : kChapterPointLightPositions) {
        Light l = termLight(LightKind::Point, 0.05f, 0.8f, 1.0f);
        l.position = p;
        l.attenuation = kChapterAttenuation;
        s.lights.push_back(l);
    }
    Light torch = termLight(LightKind::Spot, 0.0f, 1.0f, 1.0f);
    torch.followCamera = true;
    torch.cutoffDegrees = {12.5f, 15.0f};
    torch.attenuation = kChapterAttenuation;
    torch.ambientFalloff = AmbientFalloff::AttenuatedAndCone;
    s.lights.push_back(torch);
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
    if (name == "light-casters-directional") return lightCastersDirectionalDemo();
    if (name == "light-casters-point") return lightCastersPointDemo();
    if (name == "light-casters-spot") return lightCastersSpotDemo();
    if (name == "light-casters-spot-soft") return lightCastersSpotSoftDemo();
    if (name == "multiple-lights") return multipleLightsDemo();
    throw std::logic_error("the demo scene " + std::string(name) + " has no builder");
}

}  // namespace phonglab
