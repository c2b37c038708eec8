// A lighting map on the GPU: every level of its MipChain uploaded as it is, wrap mode repeat,
// the filter as --filter names it, so that GL samples the texels the CPU reference samples.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <utility>

#include <glm/vec3.hpp>

#include "gl/gl_object.h"
#include "gl/shader_program.h"
#include "image/texture_sampler.h"
#include "lighting/map_texels.h"

namespace phonglab {

// A new 2D texture (left bound on the active unit) with the chain's levels: RGBA8, rows in the
// image's order (v = 0 is its first row), GL_REPEAT both ways; nearest (GL_NEAREST), linear
// (GL_LINEAR, level 0 only) or mipmap (GL_LINEAR_MIPMAP_LINEAR over every level, mag GL_LINEAR).
gl::TextureName uploadMap(const MipChain& chain, TextureFilter filter);

// Each map's texture unit, by MapSlot: the samplers of shaders/maps.glsl, set when an object
// program is built.
inline constexpr gl::ShaderProgram::SamplerBinding kMapSamplers[] = {
    {"diffuseMap", 0}, {"specularMap", 1}, {"emissionMap", 2}};
constexpr GLint mapUnit(MapSlot s) {
    return kMapSamplers[static_cast<std::size_t>(s)].unit;
}

// The maps a renderer has uploaded, each kept while draws use it: a chain (image/map_source,
// the same object while its file is unchanged) and a filter give one texture.
class MapTextureCache {
  public:
    // The texture of `chain` with `filter`, uploaded on its first use.
    GLuint texture(const std::shared_ptr<const MipChain>& chain, TextureFilter filter);
    // A map of one texel in `colour` (RGBA32F, nearest): what a learner's program that samples a
    // map reads where the material has none, so that it draws the material's colour as
    // phonglab's own program does.
    GLuint colour(const glm::vec3& colour);
    // Drops the textures no draw asked for since the last sweep.
    void sweep();
    std::size_t size() const { return textures_.size(); }

  private:
    struct Kept {
        std::shared_ptr<const MipChain> chain;  // kept alive: its address is the key
        gl::TextureName texture;
        bool used = true;
    };
    std::map<std::pair<const MipChain*, TextureFilter>, Kept> textures_;
    struct KeptColour {
        gl::TextureName texture;
        bool used = true;
    };
    std::map<std::array<float, 3>, KeptColour> colours_;
};

}  // namespace phonglab
