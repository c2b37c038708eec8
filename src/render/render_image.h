// renderImage: one scene into an offscreen framebuffer and back as an image; `phonglab render`
// and the GL tests both go through here.
#pragma once

#include "image/image.h"
#include "render/scene_renderer.h"
#include "scene/scene.h"

namespace phonglab {

// Needs a current GL context. Draws at scene.width x scene.height and reads back (rows top first).
// `overlays` are drawn over the scene (the inspected point's arrows).
Image renderImage(SceneRenderer& renderer, const Scene& scene, const OverlayLines& overlays = {});

}  // namespace phonglab
