// Applying RenderState: each field's GL calls, made only where the field differs from what is set.
#include "gl/render_state.h"

#include "gl/gl_api.h"

namespace phonglab::gl {

namespace {
void enable(GLenum cap, bool on) {
    if (on) {
        glEnable(cap);
    } else {
        glDisable(cap);
    }
}
}  // namespace

void RenderStateApplier::apply(const RenderState& s) {
    const bool all = !known_;
    const RenderState& c = current_;
    if (all || s.cullBackFaces != c.cullBackFaces) {
        enable(GL_CULL_FACE, s.cullBackFaces);
        glCullFace(GL_BACK);
    }
    if (all || s.clockwiseFront != c.clockwiseFront) glFrontFace(s.clockwiseFront ? GL_CW : GL_CCW);
    if (all || s.depth != c.depth) {
        enable(GL_DEPTH_TEST, s.depth != DepthTest::Off);
        if (s.depth != DepthTest::Off)
            glDepthFunc(s.depth == DepthTest::Less ? GL_LESS : GL_LEQUAL);
    }
    if (all || s.depthWrite != c.depthWrite) glDepthMask(s.depthWrite ? GL_TRUE : GL_FALSE);
    if (all || s.lines != c.lines || s.offset != c.offset) {
        // Desktop GL draws edges as lines, offset as lines; an ES context draws them filled,
        // its program keeping only the fragments next to an edge (shaders/edges.glsl), offset
        // as filled polygons.
        if (features_.polygonMode) {
            setPolygonLines(s.lines, s.offset);
        } else {
            enable(GL_POLYGON_OFFSET_FILL, s.offset);
        }
        if (s.offset) glPolygonOffset(-1.0f, -1.0f);
    }
    if (all || s.blend != c.blend) {
        enable(GL_BLEND, s.blend);
        if (s.blend) glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    }
    if (all || s.scissor != c.scissor) enable(GL_SCISSOR_TEST, s.scissor);
    current_ = s;
    known_ = true;
}

void applyWhole(const RenderState& s, const GlFeatures& features) {
    RenderStateApplier(features).apply(s);
}

void openForClear() {
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
}

void setMultisample(bool on) {
#ifdef GL_MULTISAMPLE
    enable(GL_MULTISAMPLE, on);
#else
    (void)on;  // WebGL2: multisampling is the context's, fixed when it is made
#endif
}

}  // namespace phonglab::gl
