// The meshes' check, for the window.
#include "lab/mesh_check.h"

#include <exception>

#include "io/mesh_library.h"

namespace phonglab {

namespace {

std::vector<MeshSpec> meshSpecs(const Scene& s) {
    std::vector<MeshSpec> out;
    for (const Object& o : s.objects) out.push_back(o.mesh);
    return out;
}

}  // namespace

std::vector<std::string> MeshCheck::check(LabState& state, MeshLibrary& meshes) {
    std::vector<std::string> warnings;
    const std::vector<MeshSpec> asked = meshSpecs(state.scene);
    if (asked == good_) return warnings;
    try {
        warnings = meshes.load(state.scene);
        good_ = asked;
        state.meshError.clear();
    } catch (const std::exception& e) {
        state.meshError = e.what();
        for (std::size_t i = 0; i < state.scene.objects.size(); ++i) {
            state.scene.objects[i].mesh = i < good_.size() ? good_[i] : good_.back();
        }
        good_ = meshSpecs(state.scene);
    }
    return warnings;
}

void MeshCheck::accept(const Scene& scene) {
    good_ = meshSpecs(scene);
}

}  // namespace phonglab
