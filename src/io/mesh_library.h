// MeshLibrary: every mesh a scene names, built once and kept while it is used; the meshes of
// OBJ files come from obj_reader, the rest from the built-in shapes.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "scene/scene.h"

namespace phonglab {

class MeshLibrary {
  public:
    // The mesh of a spec; throws MeshError (file:line) or OutOfMemory.
    std::shared_ptr<const Mesh> get(const MeshSpec& spec);
    // This library as a renderer's mesh source (the library must outlive the renderer).
    MeshSource source();

    // Builds every mesh the scene's objects name, so that a bad file is reported before any GL
    // work; returns the warnings (degenerate triangles, liberties the reader took), each once.
    std::vector<std::string> load(const Scene& scene);

    // Meshes not asked for since the last call are dropped (the lab calls it once a frame after
    // asking for every object's, so sliding a density does not keep every mesh it passed
    // through).
    void dropUnused();

  private:
    struct Entry {
        std::shared_ptr<const Mesh> mesh;
        std::vector<std::string> warnings;
        bool used = true;
        bool warned = false;
    };
    std::mutex lock_;  // every member below; a mesh is built with it held
    std::map<MeshSpec, Entry> meshes_;
    Entry& entryLocked(const MeshSpec& spec);
};

}  // namespace phonglab
