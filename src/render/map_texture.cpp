// Uploading a lighting map's levels.
#include "render/map_texture.h"

#include "gl/gl_error.h"
#include "util/used_cache.h"

namespace phonglab {

gl::TextureName uploadMap(const MipChain& chain, TextureFilter filter) {
    GLuint id = 0;
    glGenTextures(1, &id);
    gl::TextureName name(id);
    glBindTexture(GL_TEXTURE_2D, id);
    // Rows of any width: a map 3 texels wide has rows of 12 bytes, a level 1 wide of 4.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const bool mipmapped = filter == TextureFilter::Mipmap;
    const int levels = mipmapped ? chain.levelCount() : 1;
    for (int i = 0; i < levels; ++i) {
        const Image& l = chain.level(i);
        glTexImage2D(GL_TEXTURE_2D, i, GL_RGBA8, l.width(), l.height(), 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, l.bytes());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels - 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    const GLint mag = filter == TextureFilter::Nearest ? GL_NEAREST : GL_LINEAR;
    const GLint min = filter == TextureFilter::Nearest ? GL_NEAREST
                      : mipmapped                      ? GL_LINEAR_MIPMAP_LINEAR
                                                       : GL_LINEAR;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // GL's default again, for whoever uploads next
    gl::checkGlError("uploading a lighting map");
    return name;
}

GLuint MapTextureCache::texture(const std::shared_ptr<const MipChain>& chain,
                                TextureFilter filter) {
    const auto key = std::pair(chain.get(), filter);
    auto it = textures_.find(key);
    if (it == textures_.end()) {
        it = textures_.emplace(key, Kept{chain, uploadMap(*chain, filter), true}).first;
    }
    it->second.used = true;
    return it->second.texture.id();
}

GLuint MapTextureCache::colour(const glm::vec3& c) {
    const std::array<float, 3> key = {c.x, c.y, c.z};
    auto it = colours_.find(key);
    if (it == colours_.end()) {
        GLuint id = 0;
        glGenTextures(1, &id);
        gl::TextureName name(id);
        glBindTexture(GL_TEXTURE_2D, id);
        // Floats, so that the texel is the colour itself, not its nearest 8-bit step.
        const float texel[4] = {c.x, c.y, c.z, 1.0f};
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 1, 1, 0, GL_RGBA, GL_FLOAT, texel);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl::checkGlError("making a map of one colour");
        it = colours_.emplace(key, KeptColour{std::move(name), true}).first;
    }
    it->second.used = true;
    return it->second.texture.id();
}

void MapTextureCache::sweep() {
    dropUnusedEntries(textures_);
    dropUnusedEntries(colours_);
}

}  // namespace phonglab
