// Uploading an image into a texture and blitting a rectangle of it.
#include "render/image_blitter.h"

#include "gl/gl_error.h"

namespace phonglab {

ImageBlitter::ImageBlitter() : texture_(gl::makeTexture()), framebuffer_(gl::makeFramebuffer()) {}

void ImageBlitter::blit(const Image& img, const PixelRect& from, int x, int y) {
    GLint drawFramebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer);
    glBindTexture(GL_TEXTURE_2D, texture_.id());
    flipped_ = img;
    flipped_.flipRows();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (img.width() != width_ || img.height() != height_) {
        width_ = img.width();
        height_ = img.height();
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     flipped_.bytes());
        glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
        glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                               texture_.id(), 0);
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE,
                        flipped_.bytes());
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(drawFramebuffer));
    const int srcY = height_ - from.y - from.height;  // GL's rows from the bottom
    glBlitFramebuffer(from.x, srcY, from.x + from.width, srcY + from.height, x, y, x + from.width,
                      y + from.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(drawFramebuffer));
    gl::checkGlError("blitting an image");
}

}  // namespace phonglab
