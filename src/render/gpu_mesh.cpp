// Uploading meshes and applying vertex layouts.
#include "render/gpu_mesh.h"

#include <algorithm>
#include <cstdint>

#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "geometry/occlusion_buffer.h"
#include "gl/gl_error.h"
#include "render/vertex_layout.h"

namespace phonglab {

namespace {
// A vertex of a triangle's own, for face normals and barycentric edges (shaders/object.vert,
// FACE_NORMALS): the triangle's other corners ride along, so the vertex stage computes the
// triangle's normal with no geometry stage; its index's remainder by 3 is its corner.
struct CornerVertex {
    Vertex vertex;
    glm::vec3 second;
    glm::vec3 third;
};
static_assert(sizeof(CornerVertex) == 12 * sizeof(float));

constexpr VertexAttribute kVertexAttributes[] = {
    {location::kPosition, 3, offsetof(Vertex, position)},
    {location::kNormal, 3, offsetof(Vertex, normal)}};
constexpr VertexAttribute kCornerAttributes[] = {
    {location::kPosition, 3, offsetof(Vertex, position)},
    {location::kNormal, 3, offsetof(Vertex, normal)},
    {location::kSecondCorner, 3, offsetof(CornerVertex, second)},
    {location::kThirdCorner, 3, offsetof(CornerVertex, third)}};
constexpr VertexAttribute kPositionAttributes[] = {
    {location::kPosition, 3, offsetof(Vertex, position)}};
constexpr VertexAttribute kLineAttributes[] = {{location::kPosition, 3, 0},
                                               {location::kLineColor, 3, 3 * sizeof(float)}};
}  // namespace

const VertexLayout kVertexLayout{sizeof(Vertex), kVertexAttributes};
const VertexLayout kCornerLayout{sizeof(CornerVertex), kCornerAttributes};
const VertexLayout kPositionOnlyLayout{sizeof(Vertex), kPositionAttributes};
const VertexLayout kLineLayout{6 * sizeof(float), kLineAttributes};

void applyLayout(const VertexLayout& layout, GLuint buffer) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    for (const VertexAttribute& a : layout.attributes) {
        glVertexAttribPointer(a.location, a.components, GL_FLOAT, GL_FALSE, layout.stride,
                              reinterpret_cast<void*>(a.offset));
        glEnableVertexAttribArray(a.location);
    }
}

GpuMesh GpuMesh::upload(const Mesh& mesh, const std::string& name, bool corners) {
    GpuMesh g;
    g.vbo_ = gl::makeBuffer();
    g.ebo_ = gl::makeBuffer();
    g.vao_ = gl::makeVertexArray();
    g.indexCount_ = static_cast<GLsizei>(mesh.indices.size());
    glBindVertexArray(g.vao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo_.id());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo_.id());
    if (corners) {
        std::vector<CornerVertex> vertices(mesh.indices.size());
        std::vector<std::uint32_t> indices(mesh.indices.size());
        for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
            const std::size_t first = i - i % 3;
            vertices[i] = {mesh.vertices[mesh.indices[i]],
                           mesh.vertices[mesh.indices[first + (i + 1) % 3]].position,
                           mesh.vertices[mesh.indices[first + (i + 2) % 3]].position};
            indices[i] = static_cast<std::uint32_t>(i);
        }
        glBufferData(GL_ARRAY_BUFFER,
                     static_cast<GLsizeiptr>(vertices.size() * sizeof(CornerVertex)),
                     vertices.data(), GL_STATIC_DRAW);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                     static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                     indices.data(), GL_STATIC_DRAW);
    } else {
        glBufferData(GL_ARRAY_BUFFER,
                     static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
                     mesh.vertices.data(), GL_STATIC_DRAW);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                     static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                     mesh.indices.data(), GL_STATIC_DRAW);
    }
    applyLayout(corners ? kCornerLayout : kVertexLayout, g.vbo_.id());
    // The texture coordinates in a buffer of their own (the chapter's stride of 6 stays), a
    // corner's own in the corner layout; a mesh without them reads (0, 0), GL's default.
    if (mesh.uvs.size() == mesh.vertices.size() && !mesh.uvs.empty()) {
        std::vector<glm::vec2> cornerUvs;
        if (corners) {
            cornerUvs.reserve(mesh.indices.size());
            for (const std::uint32_t i : mesh.indices) cornerUvs.push_back(mesh.uvs[i]);
        }
        const std::vector<glm::vec2>& uvs = corners ? cornerUvs : mesh.uvs;
        g.uvbo_ = gl::makeBuffer();
        glBindBuffer(GL_ARRAY_BUFFER, g.uvbo_.id());
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(uvs.size() * sizeof(glm::vec2)),
                     uvs.data(), GL_STATIC_DRAW);
        glVertexAttribPointer(location::kTexCoord, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2),
                              nullptr);
        glEnableVertexAttribArray(location::kTexCoord);
    }
    glBindVertexArray(0);
    const Bounds b = boundsOf(mesh.vertices);
    g.bounds = b;
    g.centre = (b.min + b.max) * 0.5f;
    for (const Vertex& v : mesh.vertices) {
        g.radius = std::max(g.radius, glm::length(v.position - g.centre));
    }
    // Up to 64 points: the cube (8) and small convex shapes occlude; a bigger mesh's outline
    // would cost more on the CPU than the draws it saves.
    g.occluder = convexOccluderPoints(mesh, 64);
    const std::string what =
        "uploading the mesh " + name + " (" + std::to_string(mesh.triangleCount()) + " triangles)";
    gl::checkGlError(what.c_str());
    return g;
}

}  // namespace phonglab
