// Scene: everything that decides an image. The lab edits it, the renderers only read it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geometry/mesh_spec.h"
#include "image/texture_filter.h"
#include "lighting/light_terms.h"
#include "lighting/shading.h"
#include "scene/material_spec.h"

namespace phonglab {

struct Camera {
    // Sees the front face's highlight, two faces and the light cube (the chapter's view of
    // (3.4, 1.8, 3.2) shows no highlight at all).
    glm::vec3 position{-1.2f, -0.8f, 3.4f};
    glm::vec3 target{0.5f, 0.4f, 0.9f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovDegrees = 45.0f;
    float nearPlane = 0.1f;
    float farPlane = 100.0f;
    friend bool operator==(const Camera&, const Camera&) = default;
};

// A light as the scene stores it: world space, cutoffs in degrees. Each kind reads only its own
// fields (a directional light has no position, attenuation or cutoff).
struct Light {
    LightKind kind = LightKind::Point;
    glm::vec3 position{1.2f, 1.0f, 2.0f};
    glm::vec3 direction{-1.2f, -1.0f, -2.0f};  // from the default position towards the origin
    PHONGLAB_LIGHT_FIELDS(
        PHONGLAB_FIELD_MEMBER)              // color, attenuation, ...: lighting/light_fields.h
    glm::vec2 cutoffDegrees{12.5f, 17.5f};  // inner, outer
    AmbientFalloff ambientFalloff = AmbientFalloff::Attenuated;  // a positioned light's
    // Light casters' flashlight: at the camera, shining where it looks (its own position and
    // direction are then not read).
    bool followCamera = false;
    // The Materials chapter's light.ambient, .diffuse and .specular: each term's own colour;
    // none, the light's one colour (the Basic Lighting chapter's lightColor).
    std::optional<glm::vec3> ambient, diffuse, specular;
    friend bool operator==(const Light&, const Light&) = default;
};

// rotate(degrees, axis); the axis need not be unit length, only non-zero.
struct Rotation {
    float degrees = 0.0f;
    glm::vec3 axis{0.0f, 1.0f, 0.0f};
    friend bool operator==(const Rotation&, const Rotation&) = default;
};

// One lit object: model = translate * rotate * scale.
struct Object {
    MeshSpec mesh;
    int material = 0;  // index into Scene::materials
    glm::vec3 translate{0.0f};
    Rotation rotate;
    glm::vec3 scale{1.0f};
    friend bool operator==(const Object&, const Object&) = default;
};

// The learner's own vertex and fragment shaders (the chapter's interface), as the user named
// them: --vertex and --fragment, or a scene file's "program" (there relative to the file).
struct LearnerShaderFiles {
    std::string vertex;
    std::string fragment;
    friend bool operator==(const LearnerShaderFiles&, const LearnerShaderFiles&) = default;
};

struct Scene {
    int width = 800;
    int height = 600;
    glm::vec3 background{0.1f, 0.1f, 0.1f};
    Camera camera;
    // Where the lighting's V points (the shader's viewPos), when not the camera: the lab's side
    // view looks at an inspected point's arrows from elsewhere while the lighting still sees it
    // from the camera that was (V would otherwise point at the eye, a dot on the screen).
    std::optional<glm::vec3> viewer;
    // When set, light 0 (a point or spot light) follows exercise 1's path at this time; its
    // position's z is kept.
    std::optional<double> time;
    // The Materials chapter's light: light 0's colour over time, (sin 2t, sin 0.7t, sin 1.3t),
    // its diffuse term half of it, its ambient a fifth of that, its specular white; at
    // `colorTime` seconds (the lab's clock runs it while playing).
    bool lightColorAnimation = false;
    float colorTime = 0.0f;
    bool lightCubes = true;  // a small cube in the light's colour at each point and spot light
    bool lightPath = false;  // exercise 1's path of light 0, drawn as a curve
    bool edges = false;      // the triangles' edges over the shaded surface (exercise 4's seam)
    std::vector<Light> lights = std::vector<Light>(1);
    std::vector<MaterialSpec> materials = std::vector<MaterialSpec>(1);
    std::vector<Object> objects = std::vector<Object>(1);
    // Object 0 as a grid of grid.x * grid.y * grid.z copies, `spacing` apart and centred on its
    // translation, each with its own rotation and tint (gridCopy): many objects from one line.
    glm::ivec3 grid{1, 1, 1};
    float spacing = 2.0f;
    Shading shading;
    // How the materials' lighting maps are sampled (mipmap: trilinear, GL's usual choice).
    TextureFilter mapFilter = TextureFilter::Mipmap;
    // When set, the learner's program draws the lit objects instead of phonglab's shading (the
    // light cubes stay phonglab's).
    std::optional<LearnerShaderFiles> program;
    friend bool operator==(const Scene&, const Scene&) = default;
};

inline constexpr float kLightCubeScale = 0.2f;
inline constexpr std::size_t kMaxLights = 8;

// The matrices a scene implies; both renderers use these and nothing else.
glm::mat4 modelMatrix(const Object& o);
glm::mat4 lightCubeModelMatrix(const glm::vec3& lightPosition);
glm::mat4 viewMatrix(const Camera& c);
glm::mat4 projectionMatrix(const Camera& c, float aspect);
// Copy k of the grid of object 0 (k in [0, grid.x * grid.y * grid.z), x varying fastest):
// translate(object 0's + its place) * its own turn * object 0's rotate * scale, and material
// (object 0's + k) modulo the materials' count with its colour tinted. The turn and the tint come
// from a hash of k, so an image of the grid is the same on every run and machine.
struct GridCopy {
    glm::mat4 model{1.0f};
    std::size_t materialIndex = 0;  // into Scene::materials
    glm::vec3 tint{1.0f};           // what the material's colour is multiplied by
    Material material;              // that material resolved, its colours tinted
};
GridCopy gridCopy(const Scene& s, std::size_t k);
// Where V points: the viewer if set, else the camera's position (world space).
inline glm::vec3 viewerPosition(const Scene& s) {
    return s.viewer.value_or(s.camera.position);
}
// Light i's world position: the camera's for a light that follows it, else after exercise 1's
// animation if the scene has a time.
glm::vec3 effectiveLightPosition(const Scene& s, std::size_t light);
// Light i's world direction: where the camera looks for a light that follows it.
glm::vec3 effectiveLightDirection(const Scene& s, std::size_t light);
// Light i held where it is now: its effective position and direction its own, no longer
// following the camera (the side view's flashlight, a slip's changed copy of it).
void holdLight(Scene& s, std::size_t light);
// The kinds of the scene's lights, in order (which of them the learner's structs are).
std::vector<LightKind> lightKinds(const Scene& s);
// Whether light kind k is drawn as a light cube and has a position.
constexpr bool hasPosition(LightKind k) {
    return kLightKindTraits[static_cast<std::size_t>(k)].positioned;
}

}  // namespace phonglab
