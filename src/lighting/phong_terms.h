// The Phong lighting terms, one small function each; shaders/lighting.glsl mirrors them name for
// name.
#pragma once

#include <glm/vec3.hpp>

namespace phonglab {

// The strengths and exponent the chapter varies in exercise 2.
struct PhongParams {
    float ambientStrength = 0.5f;
    float diffuseStrength = 1.0f;
    float specularStrength = 0.5f;
    float shininess = 32.0f;
    // The chapter's formula lets a highlight appear on a face turned away from the light
    // (N.L <= 0 but R.V > 0). The guard zeroes specular there; off restores the chapter exactly.
    bool specularGuard = true;
};

// The vectors at one shaded point, all in the same space and all unit length.
struct ShadingVectors {
    glm::vec3 normal;    // N
    glm::vec3 toLight;   // L, from the point towards the light
    glm::vec3 toViewer;  // V, from the point towards the eye
};

// ambientStrength * lightColor: a constant, whatever the geometry.
float ambientFactor(const PhongParams& p);
// max(N.L, 0) * diffuseStrength.
float diffuseFactor(const PhongParams& p, const ShadingVectors& v);
// The chapter's reflect(-L, N), as GLSL's reflect defines it: I - 2 dot(N, I) N.
glm::vec3 reflectVector(const glm::vec3& incident, const glm::vec3& normal);
// specularStrength * max(V.R, 0)^shininess, with R the reflection of -L about N.
float phongSpecularFactor(const PhongParams& p, const ShadingVectors& v);
// specularStrength * max(N.H, 0)^shininess, with H = normalize(L + V).
float blinnSpecularFactor(const PhongParams& p, const ShadingVectors& v);

// The light's contribution before it is multiplied by the object colour:
// (ambient + diffuse + specular) * lightColor. useBlinn picks the specular term.
glm::vec3 lightContribution(const PhongParams& p, const ShadingVectors& v,
                            const glm::vec3& lightColor, bool useBlinn);

}  // namespace phonglab
