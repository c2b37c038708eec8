// The built-in shapes at any density: cube:N, sphere:N, torus:M,N and plane:N.
#pragma once

#include "geometry/mesh_spec.h"
#include "geometry/triangle_soup.h"

namespace phonglab {

// The shape's triangles with its analytic normals, counter-clockwise from outside (the plane's
// front is +y). All fit the unit cube centred at the origin.
TriangleSoup shapeSoup(const MeshSpec& spec);

// Triangles a shape spec makes, without building it (for limits and progress).
std::size_t shapeTriangleCount(const MeshSpec& spec);

// The torus phonglab draws: its ring's radius and its tube's, so that it spans the unit cube.
inline constexpr float kTorusMajorRadius = 0.35f;
inline constexpr float kTorusMinorRadius = 0.15f;

}  // namespace phonglab
