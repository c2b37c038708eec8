// The normal matrix's figure for the lab: angles between mat3(model) and the normal matrix.
#include "scene/normal_matrix_error.h"

#include <algorithm>
#include <tuple>

#include <glm/geometric.hpp>

#include "lighting/normal_matrix.h"

namespace phonglab {

namespace {
const std::vector<glm::vec3>& allDirections() {
    static const std::vector<glm::vec3> directions = [] {
        std::vector<glm::vec3> d;
        for (int x = -1; x <= 1; ++x) {
            for (int y = -1; y <= 1; ++y) {
                for (int z = -1; z <= 1; ++z) {
                    if (x != 0 || y != 0 || z != 0) d.push_back(glm::normalize(glm::vec3(x, y, z)));
                }
            }
        }
        return d;
    }();
    return directions;
}
}  // namespace

NormalMatrixError NormalMatrixErrorFigure::operator()(
    const Scene& scene, const std::shared_ptr<const Mesh>& object0Mesh) {
    if (mesh_.lock() != object0Mesh) {
        mesh_ = object0Mesh;
        normals_.clear();
        if (object0Mesh) {
            for (const Vertex& v : object0Mesh->vertices) normals_.push_back(v.normal);
        }
        auto less = [](const glm::vec3& a, const glm::vec3& b) {
            return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
        };
        std::sort(normals_.begin(), normals_.end(), less);
        normals_.erase(std::unique(normals_.begin(), normals_.end()), normals_.end());
    }
    const glm::mat4 model = modelMatrix(scene.objects[0]);
    return {maxNormalAngleErrorDegrees(model, normals_),
            maxNormalAngleErrorDegrees(model, allDirections())};
}

}  // namespace phonglab
