// A lighting map on the GPU: every level of its MipChain uploaded as it is, wrap mode repeat,
// the filter as --filter names it, so that GL samples the texels the CPU reference samples.
#pragma once

#include "gl/gl_object.h"
#include "image/texture_sampler.h"

namespace phonglab {

// A new 2D texture (left bound on the active unit) with the chain's levels: RGBA8, rows in the
// image's order (v = 0 is its first row), GL_REPEAT both ways; nearest (GL_NEAREST), linear
// (GL_LINEAR, level 0 only) or mipmap (GL_LINEAR_MIPMAP_LINEAR over every level, mag GL_LINEAR).
gl::TextureName uploadMap(const MipChain& chain, TextureFilter filter);

}  // namespace phonglab
