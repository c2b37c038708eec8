// The path's camera.
#include "scene/light_path_view.h"

namespace phonglab {

Camera lightPathCamera(const Scene& scene) {
    Camera c = scene.camera;
    const float z = scene.lights.at(0).position.z;
    // The path's centre is (1, 0, z); 5.5 in front of it and a little up, a 45 degree view holds
    // its width of 4 (and the light cube at either end) with a margin.
    c.target = {1.0f, 0.0f, z};
    c.position = {1.0f, 0.6f, z + 5.5f};
    c.fovDegrees = Camera{}.fovDegrees;
    return c;
}

}  // namespace phonglab
