// Computes a LightingFrame for world or view space.
#include "scene/lighting_frame.h"

#include <cmath>

#include <glm/trigonometric.hpp>

#include "lighting/normal_matrix.h"

namespace phonglab {

LightingFrame lightingFrame(const Scene& scene) {
    LightingFrame f;
    f.view = viewMatrix(scene.camera);
    const float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
    f.projection = projectionMatrix(scene.camera, aspect);
    const bool viewSpace = scene.shading.space == LightingSpace::View;
    f.viewPos = viewSpace ? glm::vec3(0.0f) : scene.camera.position;
    f.rules = {scene.shading.specular == SpecularModel::Blinn, scene.shading.specularGuard};

    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        const glm::vec3 worldPos = effectiveLightPosition(scene, i);
        LightSource s;
        s.kind = l.kind;
        s.position = viewSpace ? glm::vec3(f.view * glm::vec4(worldPos, 1.0f)) : worldPos;
        s.direction = viewSpace ? glm::mat3(f.view) * l.direction : l.direction;
        s.color = l.color;
        s.attenuation = l.attenuation;
        s.cosInner = std::cos(glm::radians(l.cutoffDegrees.x));
        s.cosOuter = std::cos(glm::radians(l.cutoffDegrees.y));
        f.lights.push_back(s);
        if (scene.lightCubes && hasPosition(l.kind)) {
            f.lightCubes.push_back({i, lightCubeModelMatrix(worldPos), l.color});
        }
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        ObjectFrame of;
        of.index = i;
        of.mesh = o.mesh;
        of.material = scene.materials.at(static_cast<std::size_t>(o.material));
        of.model = modelMatrix(o);
        of.toLighting = viewSpace ? f.view * of.model : of.model;
        of.normalMatrix =
            scene.shading.normalMatrix ? normalMatrix(of.toLighting) : glm::mat3(of.toLighting);
        f.objects.push_back(of);
    }
    return f;
}

}  // namespace phonglab
