// The lab's check of the meshes the panel asks for (the window's: the page draws built-in shapes
// alone and refuses OBJ files before they reach the scene).
#pragma once

#include <string>
#include <vector>

#include "geometry/mesh_spec.h"
#include "lab/lab_state.h"

namespace phonglab {

class MeshLibrary;

// The meshes the panel asked for, made now: one that cannot be made (a bad file, too little
// memory) is not drawn, the object keeps its last good mesh, and state.meshError says why.
class MeshCheck {
  public:
    // The library's warnings (an OBJ file's skipped lines) are returned, for the face to print.
    std::vector<std::string> check(LabState& state, MeshLibrary& meshes);
    void accept(const Scene& scene);

  private:
    std::vector<MeshSpec> good_;
};

}  // namespace phonglab
