// The figures the lab shows for the "use normal matrix" switch: how far normals transformed by
// mat3(model) are from those the normal matrix gives, over object 0's mesh and over every
// direction a rounder mesh would have. Maths only: the panel displays it.
#pragma once

#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/mesh.h"
#include "scene/scene.h"

namespace phonglab {

struct NormalMatrixError {
    float drawnMeshDegrees;      // the largest angle over object 0's mesh's normals
    float allDirectionsDegrees;  // over all 26 face, edge and corner directions
};

// Keeps the distinct normals of the last mesh it was given: the lab asks every frame, and a
// sphere's 2880 vertices share a few hundred normals (a model's million, fewer than a million).
class NormalMatrixErrorFigure {
  public:
    NormalMatrixError operator()(const Scene& scene,
                                 const std::shared_ptr<const Mesh>& object0Mesh);

  private:
    // Held weakly: a new mesh at a freed one's address is not taken for it.
    std::weak_ptr<const Mesh> mesh_;
    std::vector<glm::vec3> normals_;
};

}  // namespace phonglab
