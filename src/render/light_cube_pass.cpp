// The light cubes, drawn once after the objects whichever way those were submitted: one
// instanced draw of the chapter's cube (its positions-only view of the object's VBO), or on the
// naive path a draw per cube with its uniforms set by name.
#include "render/scene_renderer.h"

namespace phonglab {

void SceneRenderer::drawLightCubes(const LightingFrame& f, const DrawDescription& d,
                                   const PipelineKey& key, std::size_t firstInstance) {
    if (!key.naive) {
        apply(pipeline(Pass::LightCube, key, d));
        drawRun({&cube_, 0, false, 0, firstInstance, f.lightCubes.size()}, lightVao_.id());
        return;
    }
    const gl::ShaderProgram& cubes = apply(pipeline(Pass::LightCube, key, d));
    glBindVertexArray(lightVao_.id());
    for (const LightCubeFrame& c : f.lightCubes) {
        glUniformMatrix4fv(cubes.uniformLocation("model"), 1, GL_FALSE, &c.model[0][0]);
        setNaiveCamera(cubes, f);
        glUniform3fv(cubes.uniformLocation("color"), 1, &c.color[0]);
        glDrawElements(GL_TRIANGLES, cube_.indexCount(), GL_UNSIGNED_INT, nullptr);
    }
}

}  // namespace phonglab
