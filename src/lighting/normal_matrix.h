// The normal matrix transpose(inverse(mat3(model))) and how wrong normals get without it.
#pragma once

#include <span>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace phonglab {

// Keeps normals perpendicular to surfaces under non-uniform scale; computed once per object on
// the CPU rather than once per vertex in the shader as the chapter does.
glm::mat3 normalMatrix(const glm::mat4& model);

// The largest angle, in degrees, between a normal transformed by mat3(model) (the mistake the
// chapter warns about) and the same normal transformed by the normal matrix, over the given
// object-space normals. Zero for rotations and uniform scales.
float maxNormalAngleErrorDegrees(const glm::mat4& model, std::span<const glm::vec3> normals);

}  // namespace phonglab
