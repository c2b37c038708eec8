// Drawing a scene: every object with its material under every light, then the light cubes
// sharing the objects' VBO.
#include "render/scene_renderer.h"

#include <string>

#include "geometry/cube.h"
#include "gl/gl_error.h"
#include "scene/lighting_frame.h"
#include "util/used_cache.h"

namespace phonglab {

namespace {
constexpr GLsizei kStride = sizeof(Vertex);  // 6 floats: position, normal

void bindBlocks(gl::ShaderProgram& p) {
    p.bindBlock("FrameBlock", std140::kFrameBinding, sizeof(std140::FrameBlock));
    p.bindBlock("ObjectBlock", std140::kObjectBinding, sizeof(std140::ObjectBlock));
}
}  // namespace

SceneRenderer::GpuMesh SceneRenderer::upload(const Mesh& mesh, const std::string& name) {
    GpuMesh g{gl::makeBuffer(), gl::makeBuffer(), gl::makeVertexArray(),
              static_cast<GLsizei>(mesh.indices.size())};
    glBindVertexArray(g.vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)),
                 mesh.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride,
                          reinterpret_cast<void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(1);
    glBindVertexArray(0);
    const std::string what =
        "uploading the mesh " + name + " (" + std::to_string(mesh.triangleCount()) + " triangles)";
    gl::checkGlError(what.c_str());
    return g;
}

SceneRenderer::SceneRenderer(ShaderLibrary shaders, RendererOptions options, MeshSource meshes)
    : shaders_(std::move(shaders)),
      options_(options),
      meshSource_(std::move(meshes)),
      cube_(upload(
          options.useSeedWinding ? meshFromTriangles(seedCubeVertices()) : *builtInMesh(MeshSpec{}),
          "cube")),
      lightVao_(gl::makeVertexArray()),
      frameBlock_(std140::kFrameBinding),
      objectBlock_(std140::kObjectBinding),
      lineVbo_(gl::makeBuffer()),
      lineVao_(gl::makeVertexArray()) {
    // The chapter's trick: the light cube reuses the object's vertex data, positions only,
    // by keeping the stride of 6 floats and skipping the normals.
    glBindVertexArray(lightVao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, cube_.vbo.id());
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
    glEnableVertexAttribArray(0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, cube_.ebo.id());

    // Overlay lines: position and colour, 6 floats a vertex, filled each frame.
    glBindVertexArray(lineVao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, lineVbo_.id());
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(1);

    glBindVertexArray(0);
    gl::checkGlError("setting up the vertex arrays");
}

const SceneRenderer::GpuMesh& SceneRenderer::meshFor(const MeshSpec& spec) {
    if (isChapterCube(spec)) return cube_;
    if (auto it = meshes_.find(spec); it != meshes_.end()) {
        it->second.used = true;
        return it->second;
    }
    const std::shared_ptr<const Mesh> mesh = meshSource_(spec);
    return meshes_.emplace(spec, upload(*mesh, meshText(spec))).first->second;
}

void SceneRenderer::dropUnusedMeshes() {
    // Every few draws, meshes no draw asked for since the last sweep are freed: the lab's
    // density slider passes through many meshes and should not keep them all.
    if (++drawsSinceSweep_ < 8) return;
    drawsSinceSweep_ = 0;
    dropUnusedEntries(meshes_);
}

gl::ShaderProgram& SceneRenderer::objectProgram(const PipelineKey& key) {
    if (auto it = objectPrograms_.find(key); it != objectPrograms_.end()) return it->second;

    const std::vector<std::string> defines = shaderDefines(key);

    std::vector<gl::ShaderStage> stages;
    stages.push_back(shaders_.stage(GL_VERTEX_SHADER, "object.vert", defines));
    if (key.normals == NormalSource::Face) {
        stages.push_back(shaders_.stage(GL_GEOMETRY_SHADER, "object_flat.geom", defines));
    }
    stages.push_back(shaders_.stage(GL_FRAGMENT_SHADER, "object.frag", defines));
    gl::ShaderProgram program = gl::ShaderProgram::build(stages);
    bindBlocks(program);
    return objectPrograms_.emplace(key, std::move(program)).first->second;
}

gl::ShaderProgram& SceneRenderer::lightCubeProgram() {
    if (!lightCubeProgram_) {
        const gl::ShaderStage stages[] = {
            shaders_.stage(GL_VERTEX_SHADER, "light_cube.vert", {}),
            shaders_.stage(GL_FRAGMENT_SHADER, "light_cube.frag", {})};
        lightCubeProgram_ = gl::ShaderProgram::build(stages);
        bindBlocks(*lightCubeProgram_);
    }
    return *lightCubeProgram_;
}

gl::ShaderProgram& SceneRenderer::lineProgram() {
    if (!lineProgram_) {
        const gl::ShaderStage stages[] = {shaders_.stage(GL_VERTEX_SHADER, "lines.vert", {}),
                                          shaders_.stage(GL_FRAGMENT_SHADER, "lines.frag", {})};
        lineProgram_ = gl::ShaderProgram::build(stages);
        bindBlocks(*lineProgram_);
    }
    return *lineProgram_;
}

void SceneRenderer::compileAll(const Scene& scene) {
    Scene variant = scene;
    for (std::size_t e = 0; e < kEvaluateNames.size(); ++e) {
        for (std::size_t n = 0; n < kNormalSourceNames.size(); ++n) {
            for (std::size_t s = 0; s < kLightingSpaceNames.size(); ++s) {
                for (std::size_t m = 0; m < kSpecularModelNames.size(); ++m) {
                    variant.shading.evaluate = static_cast<Evaluate>(e);
                    variant.shading.normals = static_cast<NormalSource>(n);
                    variant.shading.space = static_cast<LightingSpace>(s);
                    variant.shading.specular = static_cast<SpecularModel>(m);
                    objectProgram(
                        pipelineKey(variant.shading, lightingFrame(variant), std::nullopt));
                }
            }
        }
    }
    lightCubeProgram();
    lineProgram();
}

void SceneRenderer::draw(const Scene& scene, ViewportOrigin origin) {
    static const OverlayLines none;
    draw(scene, origin, none);
}

void SceneRenderer::draw(const Scene& scene, ViewportOrigin origin, const OverlayLines& overlays) {
    const LightingFrame f = lightingFrame(scene);

    glViewport(origin.x, origin.y, scene.width, scene.height);
    // The clear is limited to the viewport too, so a lab panel beside it is left alone.
    glEnable(GL_SCISSOR_TEST);
    if (options_.region) {
        const PixelRect& r = *options_.region;
        glScissor(origin.x + r.x, origin.y + scene.height - r.y - r.height, r.width, r.height);
    } else {
        glScissor(origin.x, origin.y, scene.width, scene.height);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (options_.cullBackFaces) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
    } else {
        glDisable(GL_CULL_FACE);
    }
    glPolygonMode(GL_FRONT_AND_BACK, options_.wireframe ? GL_LINE : GL_FILL);
    glClearColor(scene.background.x, scene.background.y, scene.background.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    std140::FrameBlock block = std140::frameBlock(f);
    block.ledgerPage = options_.ledgerPage;
    frameBlock_.upload(block);
    PipelineKey key = pipelineKey(scene.shading, f, options_.termOutput);
    key.ledger = options_.ledger;
    gl::ShaderProgram& object = objectProgram(key);
    object.use();
    for (const ObjectFrame& o : f.objects) {
        const GpuMesh& mesh = meshFor(o.mesh);
        objectBlock_.upload(std140::objectBlock(o));
        // A mirroring model matrix reverses the winding: its front faces are the clockwise ones.
        glFrontFace(o.mirrored ? GL_CW : GL_CCW);
        glBindVertexArray(mesh.vao.id());
        glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
    }
    glFrontFace(GL_CCW);

    if (!f.lightCubes.empty()) {
        lightCubeProgram().use();
        glBindVertexArray(lightVao_.id());
        for (const LightCubeFrame& c : f.lightCubes) {
            objectBlock_.upload(std140::lightCubeBlock(c));
            glDrawElements(GL_TRIANGLES, cube_.indexCount, GL_UNSIGNED_INT, nullptr);
        }
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    if (scene.edges) drawEdges(f);
    if (scene.lightPath) drawLines(lightPathLines(scene), true);
    drawLines(overlays.depthTested, true);
    drawLines(overlays.onTop, false);
    glBindVertexArray(0);
    glDisable(GL_SCISSOR_TEST);
    dropUnusedMeshes();
}

void SceneRenderer::drawEdges(const LightingFrame& f) {
    // The objects again as lines, pulled towards the camera so the surface does not hide them,
    // in one dark colour (the light cube's program: position only, a flat colour).
    lightCubeProgram().use();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f);
    glDepthFunc(GL_LEQUAL);
    for (const ObjectFrame& o : f.objects) {
        objectBlock_.upload(std140::lightCubeBlock({0, o.model, glm::vec3(0.1f, 0.12f, 0.25f)}));
        glFrontFace(o.mirrored ? GL_CW : GL_CCW);
        // The object's own vertex array: the edges program reads only its positions.
        const GpuMesh& mesh = meshFor(o.mesh);
        glBindVertexArray(mesh.vao.id());
        glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
    }
    glFrontFace(GL_CCW);
    glDepthFunc(GL_LESS);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void SceneRenderer::drawLines(const std::vector<OverlayLine>& lines, bool depthTested) {
    if (lines.empty()) return;
    lineVertices_.clear();
    for (const OverlayLine& l : lines) {
        for (const glm::vec3& p : {l.a, l.b}) {
            lineVertices_.insert(lineVertices_.end(),
                                 {p.x, p.y, p.z, l.color.x, l.color.y, l.color.z});
        }
    }
    glBindBuffer(GL_ARRAY_BUFFER, lineVbo_.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lineVertices_.size() * sizeof(float)),
                 lineVertices_.data(), GL_STREAM_DRAW);
    lineProgram().use();
    glBindVertexArray(lineVao_.id());
    if (!depthTested) glDisable(GL_DEPTH_TEST);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size() * 2));
    glEnable(GL_DEPTH_TEST);
}

}  // namespace phonglab
