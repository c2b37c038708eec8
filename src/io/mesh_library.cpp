// Building, caching and warning about the scene's meshes.
#include "io/mesh_library.h"

#include "geometry/shapes.h"
#include "io/obj_reader.h"
#include "util/out_of_memory.h"
#include "util/used_cache.h"

namespace phonglab {

MeshLibrary::Entry& MeshLibrary::entryLocked(const MeshSpec& spec) {
    if (auto it = meshes_.find(spec); it != meshes_.end()) {
        it->second.used = true;
        return it->second;
    }
    Entry e;
    if (spec.shape == MeshShape::File) {
        ObjContents obj = readObjFile(spec.path);
        e.warnings = std::move(obj.warnings);
        // Asked for the file's own normals where it has none: smoothed, as auto does, and said
        // (it had been silent).
        if (spec.normals == MeshNormals::File && obj.soup.cornerNormals.empty()) {
            e.warnings.push_back(spec.path +
                                 ": normals file, but the file has no normals (no vn lines); "
                                 "they are smoothed at the crease angle");
        }
        e.mesh = whileDoing("building the mesh of " + spec.path, [&] {
            return std::make_shared<const Mesh>(buildMesh(std::move(obj.soup), spec, spec.path));
        });
    } else {
        e.mesh = whileDoing("building the mesh " + meshText(spec) + " (" +
                                std::to_string(shapeTriangleCount(spec)) + " triangles)",
                            [&] { return builtInMesh(spec); });
    }
    if (e.mesh->skippedTriangles > 0) {
        e.warnings.push_back(meshText(spec) + ": skipped " +
                             std::to_string(e.mesh->skippedTriangles) +
                             " degenerate triangle(s) (no area)");
    }
    return meshes_.emplace(spec, std::move(e)).first->second;
}

std::shared_ptr<const Mesh> MeshLibrary::get(const MeshSpec& spec) {
    std::lock_guard guard(lock_);
    return entryLocked(spec).mesh;
}

MeshSource MeshLibrary::source() {
    return [this](const MeshSpec& spec) { return get(spec); };
}

std::vector<std::string> MeshLibrary::load(const Scene& scene) {
    std::lock_guard guard(lock_);
    std::vector<std::string> out;
    for (const Object& o : scene.objects) {
        Entry& e = entryLocked(o.mesh);
        if (e.warned) continue;
        e.warned = true;
        out.insert(out.end(), e.warnings.begin(), e.warnings.end());
    }
    return out;
}

void MeshLibrary::dropUnused() {
    std::lock_guard guard(lock_);
    dropUnusedEntries(meshes_);
}

}  // namespace phonglab
