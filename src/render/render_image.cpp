// Offscreen draw and readback of one scene.
#include "render/render_image.h"

#include "gl/gl_error.h"
#include "render/offscreen_target.h"
#include "util/signal_cleanup.h"

namespace phonglab {

Image renderImage(SceneRenderer& renderer, const Scene& scene, const DrawDescription& d) {
    const CrashActivity activity("drawing the scene and reading back its pixels", true);
    OffscreenTarget target(scene.width, scene.height);
    target.bind();
    DrawDescription here = d;
    here.origin = {};
    renderer.draw(scene, here);
    gl::checkGlError("drawing the scene");
    Image img = target.readback();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return img;
}

}  // namespace phonglab
