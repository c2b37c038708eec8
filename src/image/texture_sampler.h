// Sampling a lighting map as GL does, for the CPU reference: the mip levels phonglab makes and
// uploads (so that both sides read the same texels), wrap mode repeat, nearest, bilinear or
// trilinear filtering, and the level of detail from the texture coordinates' change across a
// 2x2 quad of pixels, computed as Mesa's llvmpipe computes it.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "image/image.h"
#include "image/texture_filter.h"

namespace phonglab {

// Level 0 is the image; each next level is half the last (rounded down, at least 1) a side, made
// as Mesa's glGenerateMipmap makes it on llvmpipe (a linear blit of each level to the next): each
// texel the level below sampled bilinearly at the texel's centre scaled to it, in 8-bit steps
// (an even side: the 2x2 texels under it, half and half). GL is given exactly these levels rather
// than its own glGenerateMipmap's, whose filter each driver chooses; on llvmpipe they are its own,
// texel for texel (LearnOpenGL's 500x500 specular map included).
class MipChain {
  public:
    explicit MipChain(Image base);
    // Every level's colour channels inverted (255 - v), alpha kept.
    MipChain inverted() const;
    int levelCount() const { return static_cast<int>(levels_.size()); }
    const Image& level(int i) const { return levels_.at(static_cast<std::size_t>(i)); }
    // Every level's bytes together (RGBA8): what keeping the chain costs.
    std::size_t bytes() const;

  private:
    std::vector<Image> levels_;
};

// How (u, v) changes across the pixel's quad: from its first pixel to the one beside it (dx)
// and to the one above or below it (dy), in texture coordinates (1 = the whole map).
struct UvDerivatives {
    glm::vec2 dx{0.0f};
    glm::vec2 dy{0.0f};
};

// The level of detail: llvmpipe's, log2 of rho where rho^2 = max(|dx|^2, |dy|^2) in level 0's
// texels, with its fast log2 (exact at powers of two, linear between them); -inf for no change.
float levelOfDetail(const MipChain& chain, const UvDerivatives& d);

// How the filter's arithmetic is modelled: Llvmpipe, as Mesa's llvmpipe filters 8-bit texels
// (coordinates in fixed point with 8 fractional bits, each lerp's weight in 1/256 steps and its
// result rounded to 8 bits), which its images match to a step far more often than a float
// filter does; Float, exact weights and no rounding, for every other GL (a GPU's, the browser's),
// whose filter arithmetic GL leaves to the implementation. The renderer sets it from the GL it
// draws with (SceneRenderer's constructor), so that the reference models the images it is held
// to; Float until then.
enum class SamplerModel { Float, Llvmpipe };
void setSamplerModel(SamplerModel m);
SamplerModel samplerModel();

// The texel colour at (u, v), each channel in [0, 1], as GL_REPEAT and the filter give it.
glm::vec4 sampleTexture(const MipChain& chain, TextureFilter filter, const glm::vec2& uv,
                        const UvDerivatives& d);

// How much the sample at (u, v) hangs on the filter's weights: the largest difference, in any
// channel, between the texels it blends (0 for nearest). A sampler that rounds its weights to
// fewer bits (GL leaves their precision to the implementation) can be off by this much times
// its rounding.
float sampleContrast(const MipChain& chain, TextureFilter filter, const glm::vec2& uv,
                     const UvDerivatives& d);

}  // namespace phonglab
