// Computes a LightingFrame for world or view space.
#include "scene/lighting_frame.h"

#include "lighting/normal_matrix.h"

namespace phonglab {

LightingFrame lightingFrame(const Scene& scene) {
    LightingFrame f;
    f.model = modelMatrix(scene.object);
    f.view = viewMatrix(scene.camera);
    const float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
    f.projection = projectionMatrix(scene.camera, aspect);
    f.lightPosWorld = effectiveLightPosition(scene);
    f.lightCubeModel = lightCubeModelMatrix(f.lightPosWorld);
    if (scene.space == LightingSpace::View) {
        f.toLighting = f.view * f.model;
        f.lightPos = glm::vec3(f.view * glm::vec4(f.lightPosWorld, 1.0f));
        f.viewPos = glm::vec3(0.0f);
    } else {
        f.toLighting = f.model;
        f.lightPos = f.lightPosWorld;
        f.viewPos = scene.camera.position;
    }
    f.normalMatrix = scene.useNormalMatrix ? normalMatrix(f.toLighting) : glm::mat3(f.toLighting);
    return f;
}

}  // namespace phonglab
