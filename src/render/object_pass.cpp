// The object pass: the lit objects submitted one of three ways (planned runs of instances, the
// chapter's naive draw per object, the learner's program with the chapter's uniforms), their
// maps bound, and the edges pass, the same objects again as lines.
#include <algorithm>

#include "geometry/triangle_soup.h"
#include "gl/gl_error.h"
#include "image/map_source.h"
#include "render/scene_renderer.h"

namespace phonglab {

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

void SceneRenderer::bindMaps(const Scene& scene, const MaterialSpec& m, const Material* colours) {
    // Every texture found (or made) first: a map that fails throws before any unit changes, so
    // no other unit is left active. A map the material lacks reads GL's texture 0, black:
    // nothing left bound from an earlier material (a learner's program may sample every unit).
    GLuint textures[std::size(kMapSamplers)] = {};
    for (std::size_t i = 0; i < m.maps.size(); ++i) {
        const MapSlot slot = static_cast<MapSlot>(i);
        if (!m.map(slot).empty()) {
            textures[i] = mapTextures_.texture(loadMap(m.map(slot)), scene.mapFilter);
        } else if (colours != nullptr && slot == MapSlot::Diffuse) {
            textures[i] = mapTextures_.colour(colours->diffuseColor);
        } else if (colours != nullptr && slot == MapSlot::Specular) {
            textures[i] = mapTextures_.colour(colours->specularColor);
        }
    }
    for (std::size_t i = 0; i < m.maps.size(); ++i) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(kMapSamplers[i].unit));
        glBindTexture(GL_TEXTURE_2D, textures[i]);
    }
    glActiveTexture(GL_TEXTURE0);
}

void SceneRenderer::planRuns(const LightingFrame& f, const Scene& scene, const DrawDescription& d) {
    // The plan (culling, order, runs) is plain data; here it is only turned into instances.
    slotExtents_.clear();
    for (const GpuMesh* m : slotMeshes_) {
        slotExtents_.push_back({m->bounds, m->centre, m->radius, m->occluder});
    }
    const FramePlan& plan = planner_.plan(f, slotExtents_,
                                          {scene.width, scene.height, scene.camera.farPlane,
                                           options_.occlusionCulling && !d.wireframe});
    stats_.culled = plan.culled;
    stats_.occluded = plan.occluded;
    for (const PlannedRun& r : plan.runs) {
        runs_.push_back(
            {slotMeshes_[r.mesh], r.mesh, r.mirrored, r.mapSet, instances_.size(), r.count});
        for (std::size_t i = r.first; i < r.first + r.count; ++i) {
            instances_.push_back(instanceData(f.objects[plan.objects[i]]));
        }
    }
}

void SceneRenderer::drawInstancedObjects(const LightingFrame& f, const Scene& scene,
                                         const DrawDescription& d, const PipelineKey& key) {
    // The runs come without maps first, then a material's maps at a time: the program (and the
    // maps' textures) change only between those.
    Pipeline objects = pipeline(Pass::Object, key, d);
    apply(objects);
    std::uint32_t mapSet = 0;
    for (const InstanceRun& run : runs_) {
        if (run.mapSet != mapSet) {
            mapSet = run.mapSet;
            objects = mappedPipeline(scene, key, d, mapSet, *run.mesh, f.meshes[run.slot]);
            apply(objects);
        } else if (mapSet != 0) {
            requireTexCoords(*run.mesh, f.meshes[run.slot], mapSet);
        }
        applyWinding(objects, run.mirrored);
        drawRun(run, run.mesh->vertexArray());
    }
    stats_.drawCalls = runs_.size();
}

void SceneRenderer::drawInstancedEdges(const PipelineKey& key, const DrawDescription& d) {
    // The objects again as lines, pulled towards the camera so the surface does not hide them,
    // in one dark colour: the same instances, read by the edges program.
    const Pipeline edges = pipeline(Pass::Edges, key, d);
    apply(edges);
    for (const InstanceRun& run : runs_) {
        applyWinding(edges, run.mirrored);
        drawRun(run, run.mesh->vertexArray());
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

void SceneRenderer::setNaiveCamera(const gl::ShaderProgram& p, const LightingFrame& f) {
    glUniformMatrix4fv(p.uniformLocation("view"), 1, GL_FALSE, &f.view[0][0]);
    glUniformMatrix4fv(p.uniformLocation("projection"), 1, GL_FALSE, &f.projection[0][0]);
}

void SceneRenderer::drawNaiveObjects(const LightingFrame& f, const Scene& scene,
                                     const DrawDescription& d, const PipelineKey& key, Pass pass) {
    // As the chapter does it: every object in the scene's order, each uniform looked up by
    // name and set for every draw, the normal matrix left to the vertex shader.
    const bool useNormalMatrix =
        scene.shading.normalMatrix && scene.shading.mistake != Mistake::NoNormalMatrix;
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
        setNaiveCamera(*p, f);
        if (lit) {
            glUniform1f(p->uniformLocation("materialIndex"), static_cast<float>(o.materialIndex));
            glUniform4f(p->uniformLocation("tintSign"), o.tint.x, o.tint.y, o.tint.z,
                        o.mirrored ? -1.0f : 1.0f);
            glUniform1i(p->uniformLocation("useNormalMatrix"), useNormalMatrix ? 1 : 0);
        }
        glBindVertexArray(mesh.vertexArray());
        glDrawElements(GL_TRIANGLES, mesh.indexCount(), GL_UNSIGNED_INT, nullptr);
    }
    if (lit) stats_.drawCalls = f.objects.size();
}

void SceneRenderer::drawLearnerObjects(const LightingFrame& f, const Scene& scene,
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
    // The lights as the frame has them (their terms' colours, the colour animation included),
    // their positions and directions in world space.
    std::vector<LightSource> lights = f.lights;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        lights[i].position = effectiveLightPosition(scene, i);
        lights[i].direction = effectiveLightDirection(scene, i);
    }
    const MaterialColours declared = d.learner->materialColours();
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
            bindMaps(scene, scene.materials.at(o.materialIndex), &o.material);
        }
        u.model = o.model;
        u.objectColor = o.material.color;
        // The Materials chapter's material.ambient...: each term's colour with its strength in.
        const Material& m = o.material;
        u.materialAmbient = m.ambient * m.ambientColor;
        u.materialDiffuse = m.diffuse * m.diffuseColor;
        u.materialSpecular = m.specular * m.specularColor;
        u.materialShininess = m.shininess;
        // A term whose material colour the program has no vec3 for (a map's texel, or the
        // Basic Lighting chapter's objectColor) has the material's strength in the light's
        // term instead, so that light.diffuse * texel is phonglab's diffuse term in any scene
        // (the check's are at strength 1, the Lighting maps demo's at 0.2, 0.5 and 1).
        u.lights = lights;
        for (LightSource& l : u.lights) {
            if (!declared.ambient) l.ambient *= m.ambient;
            if (!declared.diffuse) l.diffuse *= m.diffuse;
            if (!declared.specular) l.specular *= m.specular;
        }
        d.learner->setObject(u);
        const GpuMesh& mesh = *slotMeshes_[o.mesh];
        glBindVertexArray(mesh.vertexArray());
        glDrawElements(GL_TRIANGLES, mesh.indexCount(), GL_UNSIGNED_INT, nullptr);
    }
    stats_.drawCalls = f.objects.size();
}

}  // namespace phonglab
