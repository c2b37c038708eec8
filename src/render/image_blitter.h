// ImageBlitter: a CPU image copied into the bound draw framebuffer (through a texture and a
// framebuffer blit, no shader): the lab's split view shows its difference image this way.
#pragma once

#include "gl/gl_object.h"
#include "image/image.h"
#include "render/scene_renderer.h"

namespace phonglab {

class ImageBlitter {
  public:
    ImageBlitter();
    // The part `from` of `img` (x right, y down) to the draw framebuffer's pixels whose
    // bottom-left corner is (x, y) in GL's coordinates.
    void blit(const Image& img, const PixelRect& from, int x, int y);

  private:
    gl::TextureName texture_;
    gl::FramebufferName framebuffer_;
    int width_ = 0;
    int height_ = 0;
    Image flipped_;  // rows bottom first, as GL takes them
};

}  // namespace phonglab
