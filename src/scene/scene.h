// Scene: everything that decides an image. The lab edits it, the renderers only read it.
#pragma once

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "geometry/mesh_kind.h"
#include "lighting/phong_terms.h"
#include "lighting/shading_model.h"

namespace phonglab {

struct Camera {
    glm::vec3 position{3.4f, 1.8f, 3.2f};
    glm::vec3 target{0.3f, 0.3f, 0.5f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovDegrees = 45.0f;
    float nearPlane = 0.1f;
    float farPlane = 100.0f;
};

struct Light {
    glm::vec3 position{1.2f, 1.0f, 2.0f};
    glm::vec3 color{1.0f, 1.0f, 1.0f};
};

// The lit cube's placement: model = translate * rotate(angle, axis) * scale.
struct ObjectTransform {
    glm::vec3 translate{0.0f};
    float rotateDegrees = 0.0f;
    glm::vec3 rotateAxis{0.0f, 1.0f, 0.0f};
    glm::vec3 scale{1.0f};
};

struct Scene {
    int width = 800;
    int height = 600;
    Camera camera;
    Light light;
    ObjectTransform object;
    MeshKind mesh = MeshKind::Cube;  // the chapter's cube; a sphere shows the normal matrix at work
    glm::vec3 objectColor{1.0f, 0.5f, 0.31f};
    glm::vec3 background{0.1f, 0.1f, 0.1f};
    PhongParams phong;
    ShadingModel shading = ShadingModel::Phong;
    LightingSpace space = LightingSpace::World;
    bool showLightCube = true;
    // Off transforms normals by mat3(model), the mistake the chapter warns about.
    bool useNormalMatrix = true;
    // When set, the light follows exercise 1's path at this time; position.z is kept.
    std::optional<double> time;
};

inline constexpr float kLightCubeScale = 0.2f;

// The matrices a scene implies; both renderers use these and nothing else.
glm::mat4 modelMatrix(const ObjectTransform& t);
glm::mat4 lightCubeModelMatrix(const glm::vec3& lightPosition);
glm::mat4 viewMatrix(const Camera& c);
glm::mat4 projectionMatrix(const Camera& c, float aspect);
// The light's position after exercise 1's animation, if the scene has a time.
glm::vec3 effectiveLightPosition(const Scene& s);

}  // namespace phonglab
