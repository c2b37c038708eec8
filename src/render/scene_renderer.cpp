// Drawing a scene: every object with its material under every light, then the light cubes
// sharing the objects' VBO; instanced, culled and ordered, or the chapter's naive way.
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
#include "render/shader_constants.h"
#include "scene/lighting_frame.h"
#include "util/used_cache.h"

namespace phonglab {

namespace {

void bindBlocks(gl::ShaderProgram& p) {
    p.bindBlock("FrameBlock", std140::kFrameBinding, sizeof(std140::FrameBlock));
}
// The lit objects' programs read the materials too.
void bindObjectBlocks(gl::ShaderProgram& p) {
    bindBlocks(p);
    p.bindBlock("MaterialBlock", std140::kMaterialBinding, sizeof(std140::MaterialBlock));
}

// The uniforms the naive path sets by name (shaders/object.vert and light_cube.vert, NAIVE).
constexpr const char* kNaiveObjectUniforms[] = {"model",         "view",     "projection",
                                                "materialIndex", "tintSign", "useNormalMatrix"};
constexpr const char* kNaiveCubeUniforms[] = {"model", "view", "projection", "color"};
}  // namespace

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

namespace {
void requireTexCoords(const GpuMesh& mesh, const MeshSpec& spec, std::uint32_t mapSet) {
    if (mesh.hasTexCoords()) return;
    throw MeshError(meshText(spec) + ": has no texture coordinates, and material " +
                    std::to_string(mapSet - 1) +
                    "'s lighting maps need them (an OBJ file's vt, on every face)");
}
}  // namespace

SceneRenderer::Pipeline SceneRenderer::mappedPipeline(const Scene& scene, const PipelineKey& key,
                                                      const DrawDescription& d,
                                                      std::uint32_t mapSet, const GpuMesh& mesh,
                                                      const MeshSpec& spec) {
    PipelineKey mapped = key;
    if (mapSet != 0) {
        const MaterialSpec& m = scene.materials.at(mapSet - 1);
        mapped.maps = mapBits(m);
        requireTexCoords(mesh, spec, mapSet);
        bindMaps(scene, m);
    }
    return pipeline(Pass::Object, mapped, d);
}

void SceneRenderer::bindMaps(const Scene& scene, const MaterialSpec& m) {
    // Every texture found (or made) first: a map that fails throws before any unit changes, so
    // no other unit is left active. A map the material lacks reads GL's texture 0, black:
    // nothing left bound from an earlier material (a learner's program may sample every unit).
    GLuint textures[std::size(kMapSamplers)] = {};
    for (std::size_t i = 0; i < m.maps.size(); ++i) {
        if (!m.maps[i].empty()) {
            textures[i] = mapTextures_.texture(loadMap(m.maps[i]), scene.mapFilter);
        }
    }
    for (std::size_t i = 0; i < m.maps.size(); ++i) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(kMapSamplers[i].unit));
        glBindTexture(GL_TEXTURE_2D, textures[i]);
    }
    glActiveTexture(GL_TEXTURE0);
}

namespace {
// The files a program was assembled from: every stage's, each once.
std::vector<std::string> filesOf(std::span<const gl::ShaderStage> stages) {
    std::vector<std::string> files;
    for (const gl::ShaderStage& st : stages) {
        for (const std::string& f : st.sourceNames) {
            if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
        }
    }
    return files;
}
}  // namespace

ProgramCache::Build SceneRenderer::buildProgram(const ProgramKey& key) {
    switch (key.pass) {
        case Pass::Object:
            return buildObjectProgram(key.object);
        case Pass::LightCube:
            return buildLightCubeProgram(key.naive, false, key.srgb);
        case Pass::Edges:
            return buildLightCubeProgram(key.naive, true, false);
        case Pass::Lines:
            return buildLineProgram();
    }
    throw std::logic_error("a pass without programs");
}

ProgramCache::Build SceneRenderer::buildObjectProgram(const PipelineKey& key) {
    std::vector<std::string> defines = commonShaderDefines();
    for (std::string& d : shaderDefines(key)) defines.push_back(std::move(d));
    // Only the custom model's programs read the custom function: a broken --custom file, or a
    // save of it, leaves the chapter's programs alone.
    std::vector<std::string> omit;
    if (key.model != LightingModel::Custom) omit.emplace_back("custom_light.glsl");
    std::vector<gl::ShaderStage> stages;
    stages.push_back(shaders_.stage(GL_VERTEX_SHADER, "object.vert", defines, omit));
    stages.push_back(shaders_.stage(GL_FRAGMENT_SHADER, "object.frag", defines, omit));
    gl::ShaderProgram program = key.naive ? gl::ShaderProgram::buildWithLooseUniforms(
                                                stages, kNaiveObjectUniforms, kMapSamplers)
                                          : gl::ShaderProgram::build(stages, kMapSamplers);
    bindObjectBlocks(program);
    return {std::move(program), filesOf(stages)};
}

ProgramCache::Build SceneRenderer::buildLightCubeProgram(bool naive, bool edges, bool srgb) {
    std::vector<std::string> defines = commonShaderDefines();
    if (naive) defines.emplace_back("NAIVE");
    if (srgb) defines.emplace_back("ENCODE_SRGB");
    if (edges) defines.emplace_back("EDGE_COLOR vec3(0.1, 0.12, 0.25)");
    if (edges && !features_.polygonMode) defines.emplace_back("BARYCENTRIC_EDGES");
    const gl::ShaderStage stages[] = {
        shaders_.stage(GL_VERTEX_SHADER, "light_cube.vert", defines),
        shaders_.stage(GL_FRAGMENT_SHADER, "light_cube.frag", defines)};
    gl::ShaderProgram program =
        naive ? gl::ShaderProgram::buildWithLooseUniforms(stages, kNaiveCubeUniforms)
              : gl::ShaderProgram::build(stages);
    if (!naive) bindBlocks(program);  // the naive one reads its camera from uniforms
    return {std::move(program), filesOf(stages)};
}

ProgramCache::Build SceneRenderer::buildLineProgram() {
    const std::vector<std::string> defines = commonShaderDefines();
    const gl::ShaderStage stages[] = {shaders_.stage(GL_VERTEX_SHADER, "lines.vert", defines),
                                      shaders_.stage(GL_FRAGMENT_SHADER, "lines.frag", defines)};
    gl::ShaderProgram program = gl::ShaderProgram::build(stages);
    bindBlocks(program);
    return {std::move(program), filesOf(stages)};
}

gl::ShaderProgram& SceneRenderer::objectProgram(const PipelineKey& key) {
    return programs_.get({Pass::Object, key, false});
}

gl::ShaderProgram& SceneRenderer::lightCubeProgram(bool edges) {
    return programs_.get(cubeKey(edges, options_.path == RenderPath::Naive));
}

gl::ShaderProgram& SceneRenderer::lineProgram() {
    return programs_.get({Pass::Lines, {}, false});
}

std::size_t SceneRenderer::programCount() const {
    return programs_.size();
}

bool SceneRenderer::usesShaderFile(const std::string& file) const {
    return programs_.uses(file);
}

std::size_t SceneRenderer::reloadShaders(const std::vector<std::string>& changedFiles) {
    return programs_.reload(changedFiles);
}

void SceneRenderer::compileAll(const Scene& scene) {
    // The keys depend on the shading and the lights only: the objects are left out.
    Scene variant = scene;
    variant.objects.resize(1);
    variant.grid = glm::ivec3(1);
    for (std::size_t e = 0; e < kEvaluateNames.size(); ++e) {
        for (std::size_t n = 0; n < kNormalSourceNames.size(); ++n) {
            for (std::size_t s = 0; s < kLightingSpaceNames.size(); ++s) {
                for (std::size_t m = 0; m < kSpecularModelNames.size(); ++m) {
                    variant.shading.evaluate = static_cast<Evaluate>(e);
                    variant.shading.normals = static_cast<NormalSource>(n);
                    variant.shading.space = static_cast<LightingSpace>(s);
                    variant.shading.specular = static_cast<SpecularModel>(m);
                    PipelineKey key =
                        pipelineKey(variant.shading, lightingFrame(variant), std::nullopt);
                    key.naive = options_.path == RenderPath::Naive;
                    objectProgram(key);
                }
            }
        }
    }
    lightCubeProgram();
    lightCubeProgram(true);
    lineProgram();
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
    if (d.learner != nullptr) {
        drawLearner(f, scene, d, key);
    } else if (options_.path == RenderPath::Naive) {
        drawNaive(f, scene, d, key);
    } else {
        drawInstanced(f, scene, d, key);
    }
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

void SceneRenderer::drawInstanced(const LightingFrame& f, const Scene& scene,
                                  const DrawDescription& d, const PipelineKey& key) {
    // The plan (culling, order, runs) is plain data; here it is only executed.
    slotExtents_.clear();
    for (const GpuMesh* m : slotMeshes_) {
        slotExtents_.push_back({m->bounds, m->centre, m->radius, m->occluder});
    }
    const FramePlan& plan = planner_.plan(f, slotExtents_,
                                          {scene.width, scene.height, scene.camera.farPlane,
                                           options_.occlusionCulling && !d.wireframe});
    stats_.culled = plan.culled;
    stats_.occluded = plan.occluded;
    instances_.clear();
    runs_.clear();
    for (const PlannedRun& r : plan.runs) {
        runs_.push_back({slotMeshes_[r.mesh], r.mirrored, r.mapSet, instances_.size(), r.count});
        for (std::size_t i = r.first; i < r.first + r.count; ++i) {
            instances_.push_back(instanceData(f.objects[plan.objects[i]]));
        }
    }
    const std::size_t cubesFirst = instances_.size();
    for (const LightCubeFrame& c : f.lightCubes) instances_.push_back(instanceData(c));
    uploadInstances();

    // The runs come without maps first, then a material's maps at a time: the program (and the
    // maps' textures) change only between those.
    Pipeline objects = pipeline(Pass::Object, key, d);
    apply(objects);
    std::uint32_t mapSet = 0;
    for (std::size_t i = 0; i < runs_.size(); ++i) {
        const InstanceRun& run = runs_[i];
        if (run.mapSet != mapSet) {
            mapSet = run.mapSet;
            objects = mappedPipeline(scene, key, d, mapSet, *run.mesh, f.meshes[plan.runs[i].mesh]);
            apply(objects);
        } else if (mapSet != 0) {
            requireTexCoords(*run.mesh, f.meshes[plan.runs[i].mesh], mapSet);
        }
        applyWinding(objects, run.mirrored);
        drawRun(run, run.mesh->vertexArray());
    }
    stats_.drawCalls = runs_.size();
    if (!f.lightCubes.empty() && !d.ledgerPage) {
        apply(pipeline(Pass::LightCube, key, d));
        drawRun({&cube_, false, 0, cubesFirst, f.lightCubes.size()}, lightVao_.id());
    }
    if (scene.edges && !d.ledgerPage) {
        // The objects again as lines, pulled towards the camera so the surface does not hide
        // them, in one dark colour: the same instances, read by the edges program.
        const Pipeline edges = pipeline(Pass::Edges, key, d);
        apply(edges);
        for (const InstanceRun& run : runs_) {
            applyWinding(edges, run.mirrored);
            drawRun(run, run.mesh->vertexArray());
        }
    }
}

void SceneRenderer::uploadInstances() {
    instanceBuffer_ = (instanceBuffer_ + 1) % instanceBuffers_.size();
    InstanceBuffer& buffer = instanceBuffers_[instanceBuffer_];
    glBindBuffer(GL_ARRAY_BUFFER, buffer.vbo.id());
    // The storage grows and is then rewritten in place: a new glBufferData every frame would
    // have the driver allocate (and llvmpipe, zero) a fresh buffer each time.
    if (instances_.size() > buffer.capacity) {
        buffer.capacity = std::max<std::size_t>(64, instances_.size() + instances_.size() / 4);
        glBufferData(GL_ARRAY_BUFFER,
                     static_cast<GLsizeiptr>(buffer.capacity * sizeof(InstanceData)), nullptr,
                     GL_STREAM_DRAW);
        gl::checkGlError("allocating the instance buffer");
    }
    if (!instances_.empty()) {
        glBufferSubData(GL_ARRAY_BUFFER, 0,
                        static_cast<GLsizeiptr>(instances_.size() * sizeof(InstanceData)),
                        instances_.data());
    }
}

void SceneRenderer::drawRun(const InstanceRun& run, GLuint vao) {
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, instanceBuffers_[instanceBuffer_].vbo.id());
    // GL 3.3 (and WebGL2) has no base instance: the run's first instance is the pointers' offset.
    const std::size_t base = run.first * sizeof(InstanceData);
    for (const InstanceAttribute& a : kInstanceAttributes) {
        glVertexAttribPointer(a.location, a.components, GL_FLOAT, GL_FALSE, sizeof(InstanceData),
                              reinterpret_cast<void*>(base + a.offset));
        glVertexAttribDivisor(a.location, 1);
        glEnableVertexAttribArray(a.location);
    }
    glDrawElementsInstanced(GL_TRIANGLES, run.mesh->indexCount(), GL_UNSIGNED_INT, nullptr,
                            static_cast<GLsizei>(run.count));
}

void SceneRenderer::drawNaive(const LightingFrame& f, const Scene& scene, const DrawDescription& d,
                              const PipelineKey& key) {
    // As the chapter does it: every object in the scene's order, each uniform looked up by
    // name and set for every draw, the normal matrix left to the vertex shader.
    const bool useNormalMatrix =
        scene.shading.normalMatrix && scene.shading.mistake != Mistake::NoNormalMatrix;
    auto setCamera = [&](const gl::ShaderProgram& p) {
        glUniformMatrix4fv(p.uniformLocation("view"), 1, GL_FALSE, &f.view[0][0]);
        glUniformMatrix4fv(p.uniformLocation("projection"), 1, GL_FALSE, &f.projection[0][0]);
    };
    auto drawObjects = [&](Pass pass) {
        const bool lit = pass == Pass::Object;
        Pipeline pipe = pipeline(pass, key, d);
        const gl::ShaderProgram* p = &apply(pipe);
        for (const ObjectFrame& o : f.objects) {
            const GpuMesh& mesh = *slotMeshes_[o.mesh];
            // An object with maps gets its material's program and textures, as in a run.
            if (lit && (o.maps != 0 || pipe.program.object.maps != 0)) {
                pipe = mappedPipeline(scene, key, d, mapSetOf(o), mesh, f.meshes[o.mesh]);
                p = &apply(pipe);
            }
            applyWinding(pipe, o.mirrored);
            glUniformMatrix4fv(p->uniformLocation("model"), 1, GL_FALSE, &o.model[0][0]);
            setCamera(*p);
            if (lit) {
                glUniform1f(p->uniformLocation("materialIndex"),
                            static_cast<float>(o.materialIndex));
                glUniform4f(p->uniformLocation("tintSign"), o.tint.x, o.tint.y, o.tint.z,
                            o.mirrored ? -1.0f : 1.0f);
                glUniform1i(p->uniformLocation("useNormalMatrix"), useNormalMatrix ? 1 : 0);
            }
            glBindVertexArray(mesh.vertexArray());
            glDrawElements(GL_TRIANGLES, mesh.indexCount(), GL_UNSIGNED_INT, nullptr);
        }
    };
    drawObjects(Pass::Object);
    stats_.drawCalls = f.objects.size();
    if (!f.lightCubes.empty() && !d.ledgerPage) {
        const gl::ShaderProgram& cubes = apply(pipeline(Pass::LightCube, key, d));
        glBindVertexArray(lightVao_.id());
        for (const LightCubeFrame& c : f.lightCubes) {
            glUniformMatrix4fv(cubes.uniformLocation("model"), 1, GL_FALSE, &c.model[0][0]);
            setCamera(cubes);
            glUniform3fv(cubes.uniformLocation("color"), 1, &c.color[0]);
            glDrawElements(GL_TRIANGLES, cube_.indexCount(), GL_UNSIGNED_INT, nullptr);
        }
    }
    if (scene.edges && !d.ledgerPage) drawObjects(Pass::Edges);
}

void SceneRenderer::drawLearner(const LightingFrame& f, const Scene& scene,
                                const DrawDescription& d, const PipelineKey& key) {
    // The chapter's uniforms in world space, as its code passes them, whatever the scene's
    // lighting space: the learner's shaders choose theirs (exercise 3 moves to view space).
    ChapterUniforms u;
    u.view = f.view;
    u.projection = f.projection;
    u.viewPos = viewerPosition(scene);
    u.lightPos = effectiveLightPosition(scene, 0);
    u.lightColor = scene.lights.at(0).color;
    u.time = static_cast<float>(scene.time.value_or(0.0));
    // The Materials chapter's light: its terms' colours (the one colour unless given), as the
    // frame has them (the colour animation included).
    u.lightAmbient = f.lights.at(0).ambient;
    u.lightDiffuse = f.lights.at(0).diffuse;
    u.lightSpecular = f.lights.at(0).specular;
    const Pipeline pipe = pipeline(Pass::Object, key, d);
    renderState_.apply(pipe.state);
    d.learner->use();
    const std::uint8_t sampled = d.learner->samplers();
    for (const ObjectFrame& o : f.objects) {
        applyWinding(pipe, o.mirrored);
        // The material's maps at the units the program's samplers read (none left bound from
        // the last object: a map it lacks reads black).
        if (sampled != 0) {
            if (o.maps != 0)
                requireTexCoords(*slotMeshes_[o.mesh], f.meshes[o.mesh], o.materialIndex + 1);
            bindMaps(scene, scene.materials.at(o.materialIndex));
        }
        u.model = o.model;
        u.objectColor = o.material.color;
        // The Materials chapter's material.ambient...: each term's colour with its strength in.
        const Material& m = o.material;
        u.materialAmbient = m.ambient * m.ambientColor;
        u.materialDiffuse = m.diffuse * m.diffuseColor;
        u.materialSpecular = m.specular * m.specularColor;
        u.materialShininess = m.shininess;
        d.learner->setObject(u);
        const GpuMesh& mesh = *slotMeshes_[o.mesh];
        glBindVertexArray(mesh.vertexArray());
        glDrawElements(GL_TRIANGLES, mesh.indexCount(), GL_UNSIGNED_INT, nullptr);
    }
    stats_.drawCalls = f.objects.size();
    if (!f.lightCubes.empty()) {
        // phonglab's own cubes, one instanced draw.
        instances_.clear();
        for (const LightCubeFrame& c : f.lightCubes) instances_.push_back(instanceData(c));
        uploadInstances();
        apply(pipeline(Pass::LightCube, key, d));
        drawRun({&cube_, false, 0, 0, f.lightCubes.size()}, lightVao_.id());
    }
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

void SceneRenderer::drawLines(const std::vector<OverlayLine>& lines, const DrawDescription& d,
                              bool depthTested) {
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
    apply(pipeline(Pass::Lines, {}, d, depthTested));
    glBindVertexArray(lineVao_.id());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size() * 2));
}

}  // namespace phonglab
