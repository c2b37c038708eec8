// Drawing a scene in passes: the objects (instanced, culled and ordered; the chapter's naive
// way; or the learner's program), the light cubes sharing the objects' VBO, the edges and the
// overlay lines, each pass through its pipeline (its program and render state).
#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "geometry/cube.h"
#include "geometry/triangle_soup.h"
#include "gl/gl_error.h"
#include "gl/gl_features.h"
#include "image/map_source.h"
#include "image/texture_sampler.h"
#include "render/shader_constants.h"
#include "scene/lighting_frame.h"
#include "util/used_cache.h"

namespace phonglab {

SceneRenderer::SceneRenderer(ShaderLibrary shaders, RendererOptions options, MeshSource meshes)
    : features_(gl::queryFeatures()),
      renderState_(features_),
      shaders_(std::move(shaders)),
      options_(options),
      meshSource_(std::move(meshes)),
      cube_(GpuMesh::upload(
          options.useSeedWinding ? meshFromTriangles(seedCubeVertices()) : *builtInMesh(MeshSpec{}),
          "cube", false)),
      lightVao_(gl::makeVertexArray()),
      frameBlock_(std140::kFrameBinding),
      materialBlock_(std140::kMaterialBinding),
      programs_([this](const ProgramKey& key) { return buildProgram(key); }),
      lineVbo_(gl::makeBuffer()),
      lineVao_(gl::makeVertexArray()) {
    // The reference this process holds images to models this GL's texture filter.
    setSamplerModel(features_.llvmpipe ? SamplerModel::Llvmpipe : SamplerModel::Float);
    shaders_.setEs(features_.es);
    // The chapter's trick: the light cube reuses the object's vertex data, positions only,
    // by keeping the stride of 6 floats and skipping the normals.
    glBindVertexArray(lightVao_.id());
    applyLayout(kPositionOnlyLayout, cube_.vertexBuffer());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, cube_.indexBuffer());

    // Overlay lines: filled each frame.
    glBindVertexArray(lineVao_.id());
    applyLayout(kLineLayout, lineVbo_.id());

    glBindVertexArray(0);
    gl::checkGlError("setting up the vertex arrays");
}

const GpuMesh& SceneRenderer::meshFor(const MeshSpec& spec, bool corners) {
    if (isChapterCube(spec) && !corners) return cube_;
    const auto key = std::pair(spec, corners);
    if (auto it = meshes_.find(key); it != meshes_.end()) {
        it->second.used = true;
        return it->second;
    }
    const std::shared_ptr<const Mesh> mesh =
        isChapterCube(spec) && options_.useSeedWinding
            ? std::make_shared<const Mesh>(meshFromTriangles(seedCubeVertices()))
            : meshSource_(spec);
    return meshes_.emplace(key, GpuMesh::upload(*mesh, meshText(spec), corners)).first->second;
}

void SceneRenderer::dropUnusedMeshes() {
    // Every few draws, meshes no draw asked for since the last sweep are freed: the lab's
    // density slider passes through many meshes and should not keep them all.
    if (++drawsSinceSweep_ < 8) return;
    drawsSinceSweep_ = 0;
    dropUnusedEntries(meshes_);
    mapTextures_.sweep();
}

Gamma drawnGamma(const Scene& scene, const DrawDescription& d) {
    return d.learner != nullptr ? Gamma::Linear : scene.shading.gamma;
}

glm::vec3 drawnBackground(const Scene& scene, const DrawDescription& d) {
    return encodeOutput(drawnGamma(scene, d), scene.background);
}

void SceneRenderer::draw(const Scene& scene, const DrawDescription& d) {
    lightingFrameInto(scene, frame_);
    const LightingFrame& f = frame_;
    const ViewportOrigin origin = d.origin;
    const bool ledger = d.ledgerPage.has_value();

    glViewport(origin.x, origin.y, scene.width, scene.height);
    // Other code (the lab's panel, a blit) may have set GL state since the last draw.
    renderState_.forget();
    PipelineKey key = pipelineKey(scene.shading, f, d.termOutput);
    key.ledger = ledger;
    // The learner's program draws the objects; the light cubes then come from the instanced
    // path's program (drawLearner), whatever the render path.
    key.naive = options_.path == RenderPath::Naive && d.learner == nullptr;
    // The command line refuses srgb with a learner's program; the lab keeps the switch, says so.
    key.gamma = drawnGamma(scene, d);
    key.wireframe = d.wireframe && !features_.polygonMode;
    // The clear writes depth and is limited to the viewport (the scissor), so a lab panel
    // beside it is left alone: the objects' state has both.
    renderState_.apply(pipeline(Pass::Object, key, d).state);
    if (d.region) {
        const PixelRect& r = *d.region;
        glScissor(origin.x + r.x, origin.y + scene.height - r.y - r.height, r.width, r.height);
    } else {
        glScissor(origin.x, origin.y, scene.width, scene.height);
    }
    if (d.clear) {
        const glm::vec3 bg = drawnBackground(scene, d);
        glClearColor(bg.x, bg.y, bg.z, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }

    std140::FrameBlock block = std140::frameBlock(f);
    block.ledgerPage = d.ledgerPage.value_or(0);
    frameBlock_.upload(block);
    materialBlock_.upload(materials_, std140::packMaterials(scene.materials, materials_));
    // Built (or found) before any mesh is uploaded: a variant that does not build throws here.
    // Not for the learner's draw, which never uses it.
    if (d.learner == nullptr) (void)programs_.use({Pass::Object, key, false});
    slotMeshes_.clear();
    // Face normals read each triangle's corners from vertices of its own (CornerVertex); so do
    // the barycentric edges of a context without glPolygonMode.
    // The learner's program reads the chapter's aNormal: the ordinary meshes.
    const bool corners =
        d.learner == nullptr && (key.normals == NormalSource::Face ||
                                 (!features_.polygonMode && (d.wireframe || scene.edges)));
    for (const MeshSpec& spec : f.meshes) slotMeshes_.push_back(&meshFor(spec, corners));
    stats_ = {f.objects.size(), 0, 0, 0};

    // The frame's instances, uploaded once: the planned runs of objects on the instanced path,
    // then the light cubes wherever they are drawn instanced (not the naive path's).
    const bool instanced = d.learner == nullptr && !key.naive;
    const bool cubes = !f.lightCubes.empty() && !ledger;
    instances_.clear();
    runs_.clear();
    if (instanced) planRuns(f, scene, d);
    const std::size_t cubesFirst = instances_.size();
    if (cubes && !key.naive) {
        for (const LightCubeFrame& c : f.lightCubes) instances_.push_back(instanceData(c));
    }
    if (instanced || !instances_.empty()) uploadInstances();

    // 1. The objects, as the path submits them.
    if (d.learner != nullptr) {
        drawLearnerObjects(f, scene, d, key);
    } else if (key.naive) {
        drawNaiveObjects(f, scene, d, key, Pass::Object);
    } else {
        drawInstancedObjects(f, scene, d, key);
    }
    // 2. The light cubes, once.
    if (cubes) drawLightCubes(f, d, key, cubesFirst);
    // 3. The objects' edges, over the learner's objects too (drawn one by one then: the
    // instances are not uploaded for its draw).
    if (scene.edges && !ledger) {
        if (d.learner != nullptr) {
            PipelineKey one = key;
            one.naive = true;
            drawNaiveObjects(f, scene, d, one, Pass::Edges);
        } else if (key.naive) {
            drawNaiveObjects(f, scene, d, key, Pass::Edges);
        } else {
            drawInstancedEdges(key, d);
        }
    }
    // 4. The overlay lines.
    // The pixel ledger's pass draws the objects alone: its pixel is on an object (the caller's
    // reference says so), and WebGL refuses a draw whose program writes fewer outputs than the
    // ledger's eight targets (the cubes' and lines' programs write one).
    if (!ledger) {
        if (scene.lightPath) drawLines(lightPathLines(scene), d, true);
        if (d.overlays != nullptr) {
            drawLines(d.overlays->depthTested, d, true);
            drawLines(d.overlays->onTop, d, false);
        }
    }
    glBindVertexArray(0);
    // What other code finds after a draw: filled polygons, counter-clockwise fronts, the depth
    // test on, no scissor.
    gl::RenderState after = pipeline(Pass::Object, key, DrawDescription{}).state;
    after.scissor = false;
    renderState_.apply(after);
    dropUnusedMeshes();
}

SceneRenderer::Pipeline SceneRenderer::pipeline(Pass pass, const PipelineKey& object,
                                                const DrawDescription& d, bool depthTested) const {
    gl::RenderState st;
    st.cullBackFaces = options_.cullBackFaces;
    // Desktop GL's wireframe: the objects' and light cubes' triangles as lines (an ES context
    // draws the objects' edges in their program, PipelineKey::wireframe).
    st.lines = d.wireframe && features_.polygonMode;
    switch (pass) {
        case Pass::Object:
            return {{Pass::Object, object, false}, st};
        case Pass::LightCube:
            return {cubeKey(false, object.naive, object.gamma), st};
        case Pass::Edges:
            // Pulled towards the camera, and drawn where the surface's depth is equal.
            st.lines = features_.polygonMode;
            st.offset = true;
            st.depth = gl::DepthTest::LessOrEqual;
            return {cubeKey(true, object.naive), st};
        case Pass::Lines:
            st.lines = false;
            st.depth = depthTested ? gl::DepthTest::Less : gl::DepthTest::Off;
            return {{Pass::Lines, {}, false}, st};
    }
    throw std::logic_error("a pass without a pipeline");
}

gl::ShaderProgram& SceneRenderer::apply(const Pipeline& p) {
    gl::ShaderProgram& program = programs_.use(p.program);
    program.use();
    renderState_.apply(p.state);
    return program;
}

void SceneRenderer::applyWinding(const Pipeline& p, bool mirrored) {
    gl::RenderState st = p.state;
    st.clockwiseFront = mirrored;
    renderState_.apply(st);
}

}  // namespace phonglab
