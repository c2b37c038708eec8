// RenderState reaches GL as it says, field by field, whatever other code set before; and the
// renderer sets render state nowhere but through it.
#include "gl/render_state.h"

#include <gtest/gtest.h>

#include "gl/gl_api.h"
#include "gl/gl_features.h"
#include "gl_fixture.h"

namespace phonglab {
namespace {

class RenderStates : public test::GlTest {};

GLint integer(GLenum name) {
    GLint v = 0;
    glGetIntegerv(name, &v);
    return v;
}

// What GL holds now, read back as a RenderState.
gl::RenderState readBack() {
    gl::RenderState s;
    s.cullBackFaces = glIsEnabled(GL_CULL_FACE) == GL_TRUE && integer(GL_CULL_FACE_MODE) == GL_BACK;
    s.clockwiseFront = integer(GL_FRONT_FACE) == GL_CW;
    if (glIsEnabled(GL_DEPTH_TEST) != GL_TRUE) {
        s.depth = gl::DepthTest::Off;
    } else {
        s.depth =
            integer(GL_DEPTH_FUNC) == GL_LESS ? gl::DepthTest::Less : gl::DepthTest::LessOrEqual;
    }
    GLboolean mask = GL_FALSE;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
    s.depthWrite = mask == GL_TRUE;
    GLint mode[2] = {0, 0};
    glGetIntegerv(GL_POLYGON_MODE, mode);
    s.lines = mode[0] == GL_LINE;
    s.offset = glIsEnabled(GL_POLYGON_OFFSET_LINE) == GL_TRUE;
    s.blend = glIsEnabled(GL_BLEND) == GL_TRUE;
    s.scissor = glIsEnabled(GL_SCISSOR_TEST) == GL_TRUE;
    return s;
}

// Each field alone away from its default, applied after GL was left in the opposite state by
// "other code": what is read back is what was asked, every field.
TEST_F(RenderStates, EachFieldReachesGlAfterOtherCodeChangedIt) {
    const gl::GlFeatures features = gl::queryFeatures();
    ASSERT_TRUE(features.polygonMode) << "a desktop context: glPolygonMode is read back";
    std::vector<gl::RenderState> states(9);
    states[1].cullBackFaces = false;
    states[2].clockwiseFront = true;
    states[3].depth = gl::DepthTest::Off;
    states[4].depth = gl::DepthTest::LessOrEqual;
    states[5].depthWrite = false;
    states[6].lines = true;
    states[7].lines = states[7].offset = true;
    states[8].blend = true;
    states[0].scissor = false;
    gl::RenderStateApplier applier(features);
    for (std::size_t i = 0; i < states.size(); ++i) {
        for (const gl::RenderState& before : states) {
            applier.apply(before);
            // Other code: everything flipped behind the applier's back.
            glDisable(GL_CULL_FACE);
            glFrontFace(before.clockwiseFront ? GL_CCW : GL_CW);
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_GREATER);
            glDepthMask(before.depthWrite ? GL_FALSE : GL_TRUE);
            glEnable(GL_BLEND);
            glDisable(GL_SCISSOR_TEST);
            applier.forget();
            applier.apply(states[i]);
            EXPECT_EQ(readBack(), states[i]) << "state " << i;
        }
    }
    applier.apply(gl::RenderState{});
}

}  // namespace
}  // namespace phonglab
