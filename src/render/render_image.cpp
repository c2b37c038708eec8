// Offscreen draw and readback of one scene.
#include "render/render_image.h"

#include "gl/gl_error.h"
#include "render/offscreen_target.h"

namespace phonglab {

Image renderImage(SceneRenderer& renderer, const Scene& scene, const OverlayLines& overlays) {
    OffscreenTarget target(scene.width, scene.height);
    target.bind();
    renderer.draw(scene, {}, overlays);
    gl::checkGlError("drawing the scene");
    Image img = target.readback();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return img;
}

}  // namespace phonglab
