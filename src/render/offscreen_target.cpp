// Framebuffer object creation and readback.
#include "render/offscreen_target.h"

#include <algorithm>
#include <string>

#include "gl/gl_error.h"

namespace phonglab {

namespace {
// llvmpipe does not raise GL_OUT_OF_MEMORY when a renderbuffer's storage cannot be allocated: it
// leaves the renderbuffer empty, and the framebuffer reads "incomplete (status 36054)". An empty
// renderbuffer after asking for a size is that failure, said as what it is.
void requireStorage(int width, int height, int bytesPerPixel) {
    GLint w = 0;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &w);
    const std::string what =
        "creating the " + std::to_string(width) + "x" + std::to_string(height) + " framebuffer (" +
        std::to_string(static_cast<long long>(width) * height * bytesPerPixel >> 20) +
        " MiB a buffer)";
    gl::checkGlError(what.c_str());
    if (w == 0 && width > 0) throw gl::GlError("out of memory while " + what);
}
}  // namespace

OffscreenTarget::OffscreenTarget(int width, int height, TargetFormat format, int colors)
    : width_(width),
      height_(height),
      framebuffer_(gl::makeFramebuffer()),
      depth_(gl::makeRenderbuffer()) {
    if (colors < 1 || colors > 8) throw gl::GlError("a framebuffer has 1 to 8 colour attachments");
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    std::vector<GLenum> drawBuffers;
    for (int i = 0; i < colors; ++i) {
        colors_.push_back(gl::makeRenderbuffer());
        glBindRenderbuffer(GL_RENDERBUFFER, colors_.back().id());
        glRenderbufferStorage(GL_RENDERBUFFER,
                              format == TargetFormat::Rgba32F ? GL_RGBA32F : GL_RGBA8, width,
                              height);
        requireStorage(width, height, format == TargetFormat::Rgba32F ? 16 : 4);
        const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, colors_.back().id());
        drawBuffers.push_back(attachment);
    }
    glDrawBuffers(colors, drawBuffers.data());
    glBindRenderbuffer(GL_RENDERBUFFER, depth_.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    requireStorage(width, height, 4);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
    const std::string what =
        "creating the " + std::to_string(width) + "x" + std::to_string(height) + " framebuffer";
    // A storage the driver could not allocate shows as an incomplete framebuffer; the error
    // queue says why.
    gl::checkGlError(what.c_str());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw gl::GlError("the " + std::to_string(width) + "x" + std::to_string(height) +
                          " framebuffer is incomplete (status " + std::to_string(status) + ")");
    }
    gl::checkGlError(what.c_str());
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, width_, height_);
}

Image OffscreenTarget::readback() const {
    Image img(width_, height_);
    readbackInto(img);
    return img;
}

std::vector<float> OffscreenTarget::readbackFloats() const {
    std::vector<float> out(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) *
                           4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, out.data());
    gl::checkGlError("reading the float framebuffer back");
    // GL's row 0 is the bottom one.
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    for (int y = 0; y < height_ / 2; ++y) {
        std::swap_ranges(out.begin() + static_cast<std::ptrdiff_t>(y * row),
                         out.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                         out.begin() + static_cast<std::ptrdiff_t>((height_ - 1 - y) * row));
    }
    return out;
}

glm::vec4 OffscreenTarget::pixelFloats(int attachment, int x, int y) const {
    glm::vec4 out(0.0f);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
    glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(attachment));
    glReadPixels(x, height_ - 1 - y, 1, 1, GL_RGBA, GL_FLOAT, &out.x);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    gl::checkGlError("reading a float pixel back");
    return out;
}

void OffscreenTarget::readbackInto(Image& img) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.bytes());
    gl::checkGlError("reading the framebuffer back");
    img.flipRows();  // GL's row 0 is the bottom one
}

}  // namespace phonglab
