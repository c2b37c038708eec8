// OffscreenTarget: the renderer's own framebuffer (RGBA8 or RGBA32F colour, 24-bit depth, no
// stencil).
#pragma once

#include <vector>

#include <glm/vec4.hpp>

#include "gl/gl_object.h"
#include "image/image.h"

namespace phonglab {

// Rgba32F keeps values unclamped and unrounded: the lighting terms, read back as floats.
enum class TargetFormat { Rgba8, Rgba32F };

class OffscreenTarget {
  public:
    // Throws gl::GlError if the driver cannot make the framebuffer complete. `colors` colour
    // attachments (1 to 8), all of `format`, drawn to by fragment outputs 0, 1, ...
    OffscreenTarget(int width, int height, TargetFormat format = TargetFormat::Rgba8,
                    int colors = 1);

    void bind() const;
    int width() const { return width_; }
    int height() const { return height_; }

    // Reads the colour attachment back as an image with its rows top first.
    Image readback() const;
    // The same into an existing image of the right size (no allocation per frame).
    void readbackInto(Image& img) const;
    // An Rgba32F target's pixels: 4 floats each, rows top first.
    std::vector<float> readbackFloats() const;
    // One pixel of a float attachment (x right, y down from the top-left pixel).
    glm::vec4 pixelFloats(int attachment, int x, int y) const;

  private:
    int width_;
    int height_;
    gl::FramebufferName framebuffer_;
    std::vector<gl::RenderbufferName> colors_;
    // Depth only: on llvmpipe a depth buffer with stencil bits whose stencil is never cleared
    // makes every clear slow, and nothing here uses a stencil.
    gl::RenderbufferName depth_;
};

}  // namespace phonglab
