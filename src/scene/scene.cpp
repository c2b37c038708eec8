// The matrices a Scene implies.
#include "scene/scene.h"

#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include "lighting/light_animation.h"

namespace phonglab {

glm::mat4 modelMatrix(const Object& o) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), o.translate);
    m = glm::rotate(m, glm::radians(o.rotate.degrees), glm::normalize(o.rotate.axis));
    return glm::scale(m, o.scale);
}

namespace {
// splitmix64: a well-mixed 64-bit hash, so that neighbouring copies look unrelated.
std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}
// Sixteen bits of h from `shift` as a float in [0, 1].
float unit(std::uint64_t h, int shift) {
    return static_cast<float>((h >> shift) & 0xffffu) / 65535.0f;
}
}  // namespace

GridCopy gridCopy(const Scene& s, std::size_t k) {
    const Object& o = s.objects.at(0);
    const auto nx = static_cast<std::size_t>(s.grid.x), ny = static_cast<std::size_t>(s.grid.y);
    const glm::vec3 cell(static_cast<float>(k % nx), static_cast<float>(k / nx % ny),
                         static_cast<float>(k / (nx * ny)));
    const glm::vec3 centre = (glm::vec3(s.grid) - 1.0f) * 0.5f;
    const glm::vec3 place = o.translate + (cell - centre) * s.spacing;

    const std::uint64_t turn = mix(k), tint = mix(k ^ 0x5bd1e995u);
    glm::vec3 axis(unit(turn, 0) * 2.0f - 1.0f, unit(turn, 16) * 2.0f - 1.0f,
                   unit(turn, 32) * 2.0f - 1.0f);
    if (glm::length(axis) < 0.1f) axis = glm::vec3(0.0f, 1.0f, 0.0f);
    const float degrees = unit(turn, 48) * 360.0f;

    GridCopy c;
    c.model = glm::translate(glm::mat4(1.0f), place);
    c.model = glm::rotate(c.model, glm::radians(degrees), glm::normalize(axis));
    c.model = glm::rotate(c.model, glm::radians(o.rotate.degrees), glm::normalize(o.rotate.axis));
    c.model = glm::scale(c.model, o.scale);
    c.materialIndex = (static_cast<std::size_t>(o.material) + k) % s.materials.size();
    // Tints in [0.55, 1]: every copy stays lit enough to read its shading.
    c.tint = glm::vec3(0.55f) + 0.45f * glm::vec3(unit(tint, 0), unit(tint, 16), unit(tint, 32));
    c.material = resolveMaterial(s.materials[c.materialIndex], c.tint);
    return c;
}

glm::mat4 lightCubeModelMatrix(const glm::vec3& lightPosition) {
    const glm::mat4 m = glm::translate(glm::mat4(1.0f), lightPosition);
    return glm::scale(m, glm::vec3(kLightCubeScale));
}

glm::mat4 viewMatrix(const Camera& c) {
    return glm::lookAt(c.position, c.target, c.up);
}

glm::mat4 projectionMatrix(const Camera& c, float aspect) {
    return glm::perspective(glm::radians(c.fovDegrees), aspect, c.nearPlane, c.farPlane);
}

glm::vec3 effectiveLightPosition(const Scene& s, std::size_t light) {
    const Light& l = s.lights[light];
    if (l.followCamera && hasPosition(l.kind)) return s.camera.position;
    if (light == 0 && s.time && hasPosition(l.kind)) {
        return animatedLightPosition(*s.time, l.position.z);
    }
    return l.position;
}

glm::vec3 effectiveLightDirection(const Scene& s, std::size_t light) {
    const Light& l = s.lights[light];
    if (l.followCamera && hasPosition(l.kind)) return s.camera.target - s.camera.position;
    return l.direction;
}

void holdLight(Scene& s, std::size_t light) {
    const glm::vec3 position = effectiveLightPosition(s, light);
    const glm::vec3 direction = effectiveLightDirection(s, light);
    Light& l = s.lights[light];
    l.position = position;
    l.direction = direction;
    l.followCamera = false;
}

std::vector<LightKind> lightKinds(const Scene& s) {
    std::vector<LightKind> kinds;
    for (const Light& l : s.lights) kinds.push_back(l.kind);
    return kinds;
}

}  // namespace phonglab
