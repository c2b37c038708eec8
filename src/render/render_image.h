// renderImage: one scene into an offscreen framebuffer and back as an image; `phonglab render`
// and the GL tests both go through here.
#pragma once

#include "image/image.h"
#include "render/scene_renderer.h"
#include "scene/scene.h"

namespace phonglab {

// Needs a current GL context. Draws at scene.width x scene.height as `d` describes (its origin is
// the target's corner) and reads back (rows top first).
Image renderImage(SceneRenderer& renderer, const Scene& scene, const DrawDescription& d = {});

}  // namespace phonglab
