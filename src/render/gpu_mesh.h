// GpuMesh: a mesh in GL, owning its vertex buffer, index buffer and vertex array, laid out by a
// VertexLayout: each layout (a vertex, a corner vertex, the chapter's positions-only light cube,
// an overlay line) is written once, as data, and applied by one function.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/mesh.h"
#include "gl/gl_api.h"
#include "gl/gl_object.h"

namespace phonglab {

// One float attribute of a vertex: its location (render/vertex_layout.h), size and offset.
struct VertexAttribute {
    unsigned location;
    int components;
    std::size_t offset;
};

struct VertexLayout {
    GLsizei stride;
    std::span<const VertexAttribute> attributes;
};

// A vertex: position and normal, 6 floats (the chapter's stride).
extern const VertexLayout kVertexLayout;
// A vertex of a triangle's own, with the triangle's other corners (face normals, barycentric
// edges), 12 floats.
extern const VertexLayout kCornerLayout;
// The chapter's trick: the light cube reads the object's VBO, positions only, stride 6.
extern const VertexLayout kPositionOnlyLayout;
// An overlay line's vertex: position and colour, 6 floats.
extern const VertexLayout kLineLayout;

// Points the attributes of `layout` at `buffer` in the bound vertex array, and enables them.
void applyLayout(const VertexLayout& layout, GLuint buffer);

class GpuMesh {
  public:
    // `corners`: a vertex per triangle corner, with the triangle's other corners (kCornerLayout).
    // Needs a current context; throws gl::GlError naming the mesh when GL fails.
    static GpuMesh upload(const Mesh& mesh, const std::string& name, bool corners);

    GLuint vertexBuffer() const { return vbo_.id(); }
    GLuint indexBuffer() const { return ebo_.id(); }
    GLuint vertexArray() const { return vao_.id(); }
    GLsizei indexCount() const { return indexCount_; }
    // Whether the mesh has texture coordinates (what lighting maps need).
    bool hasTexCoords() const { return uvbo_.id() != 0; }

    Bounds bounds;           // in the mesh's own coordinates, for occlusion
    glm::vec3 centre{0.0f};  // a sphere around every vertex, for culling
    float radius = 0.0f;
    // Its points as an occluder (geometry/occlusion_buffer.h), when it is closed, convex and
    // small enough to outline on the CPU for each of its objects; else empty.
    std::vector<glm::vec3> occluder;
    bool used = true;  // for the renderer's sweep of meshes no draw asked for

  private:
    gl::BufferName vbo_;
    gl::BufferName uvbo_;  // the texture coordinates at kTexCoord; none when the mesh has none
    gl::BufferName ebo_;
    gl::VertexArrayName vao_;
    GLsizei indexCount_ = 0;
};

}  // namespace phonglab
