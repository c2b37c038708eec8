// The diffuse and specular lobes at a point, in the plane of N and L: what the lab's inspect
// panel and `explain --lobe` plot.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace phonglab {

struct Lobe {
    // Directions d(a) = cos(a) N + sin(a) T in the plane of N and L (T: L's part across N), for
    // a from -90 to 90 degrees; positive a leans towards L.
    std::vector<float> anglesRadians;
    std::vector<float> diffuse;   // max(N.d, 0): Lambert's cosine, the light arriving along d
    std::vector<float> specular;  // the specular power seen from d: phong max(R.d, 0)^s,
                                  // blinn max(N.normalize(L + d), 0)^s
    float lightAngle = 0.0f;      // L's angle in the plane
    float viewAngle = 0.0f;       // V's angle, projected into the plane
    float specularAtView = 0.0f;  // the specular power at V itself (not projected)
};

// N, L and V unit vectors; `samples` points on each curve.
Lobe lobeAt(const glm::vec3& N, const glm::vec3& L, const glm::vec3& V, float shininess, bool blinn,
            int samples = 181);

// The specular power seen from direction d: the curve's function.
float specularLobe(const glm::vec3& N, const glm::vec3& L, const glm::vec3& d, float shininess,
                   bool blinn);

}  // namespace phonglab
