// Computes a LightingFrame for world or view space.
#include "scene/lighting_frame.h"

#include <cmath>

#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "lighting/normal_matrix.h"

namespace phonglab {

LightingFrame lightingFrame(const Scene& scene) {
    LightingFrame f;
    f.view = viewMatrix(scene.camera);
    const float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
    f.projection = projectionMatrix(scene.camera, aspect);
    const Mistake mistake = scene.shading.mistake;
    const bool viewSpace = scene.shading.space == LightingSpace::View;
    // mixed-spaces: the surface goes to view space, the light and the camera stay in world space.
    const bool surfaceInView = viewSpace || mistake == Mistake::MixedSpaces;
    const bool lightsInView = viewSpace && mistake != Mistake::MixedSpaces;
    f.viewPos = lightsInView ? glm::vec3(0.0f) : scene.camera.position;
    if (mistake == Mistake::ViewPosOrigin) f.viewPos = glm::vec3(0.0f);  // never set
    // The view's rotation is orthonormal: its inverse is its transpose.
    f.surfaceSpace = surfaceInView ? LightingSpace::View : LightingSpace::World;
    f.normalToWorld = surfaceInView ? glm::transpose(glm::mat3(f.view)) : glm::mat3(1.0f);
    f.rules = {scene.shading.specular == SpecularModel::Blinn, scene.shading.specularGuard,
               mistake};

    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        const glm::vec3 worldPos = effectiveLightPosition(scene, i);
        LightSource s;
        s.kind = l.kind;
        s.position = lightsInView ? glm::vec3(f.view * glm::vec4(worldPos, 1.0f)) : worldPos;
        s.direction = lightsInView ? glm::mat3(f.view) * l.direction : l.direction;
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
        of.toLighting = surfaceInView ? f.view * of.model : of.model;
        of.mirrored = glm::determinant(glm::mat3(of.model)) < 0.0f;
        const bool useNormalMatrix =
            scene.shading.normalMatrix && mistake != Mistake::NoNormalMatrix;
        of.normalMatrix = useNormalMatrix ? normalMatrix(of.toLighting) : glm::mat3(of.toLighting);
        f.objects.push_back(of);
    }
    return f;
}

}  // namespace phonglab
