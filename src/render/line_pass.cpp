// The overlay lines (the light's path, the inspected point's arrows): uploaded each frame into
// one buffer and drawn as GL lines, depth-tested or on top.
#include "render/scene_renderer.h"

namespace phonglab {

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
