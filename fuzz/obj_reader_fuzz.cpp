// libFuzzer target: the OBJ reader and the mesh built from what it read, on any bytes. A
// MeshError is a refusal (fine); anything else (a crash, a sanitizer report, another exception,
// a mesh that breaks its own invariants) is a finding.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "geometry/triangle_soup.h"
#include "io/obj_reader.h"

using namespace phonglab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    ObjContents obj;
    try {
        obj = parseObjText(text, "fuzz.obj");
    } catch (const MeshError&) {
        return 0;
    }
    for (MeshNormals normals : {MeshNormals::Auto, MeshNormals::Flat, MeshNormals::Smooth}) {
        MeshSpec spec = meshSpecOf("fuzz.obj");
        spec.normals = normals;
        try {
            const Mesh m = buildMesh(obj.soup, spec, "fuzz.obj");
            // What the renderers rely on: whole triangles, every index in range, a group each.
            if (m.indices.size() % 3 != 0 || m.groups.size() != m.triangleCount()) std::abort();
            for (std::uint32_t i : m.indices) {
                if (i >= m.vertices.size()) std::abort();
            }
        } catch (const MeshError&) {
        }
    }
    return 0;
}
