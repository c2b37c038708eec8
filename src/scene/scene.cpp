// The matrices a Scene implies.
#include "scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include "lighting/light_animation.h"

namespace phonglab {

glm::mat4 modelMatrix(const Object& o) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), o.translate);
    m = glm::rotate(m, glm::radians(o.rotate.degrees), glm::normalize(o.rotate.axis));
    return glm::scale(m, o.scale);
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
    if (light == 0 && s.time && hasPosition(l.kind)) {
        return animatedLightPosition(*s.time, l.position.z);
    }
    return l.position;
}

}  // namespace phonglab
