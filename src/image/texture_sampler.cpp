// The mip levels and GL's filtering on the CPU.
#include "image/texture_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phonglab {

namespace {

// One axis of a level's texel x in the level below it, as Mesa's glGenerateMipmap makes it (a
// linear blit of each level to the next, llvmpipe's 8-bit filter): the centre of texel x scaled
// to the side below, the two texels nearest it and the second's weight in 1/256 steps. An even
// side puts it halfway between texels 2x and 2x + 1 (a weight of 128).
struct Taps {
    int first, second;
    int weight;  // of the second, 0 to 256
};
Taps taps(int x, int from, int to) {
    const float at =
        (static_cast<float>(x) + 0.5f) * static_cast<float>(from) / static_cast<float>(to) - 0.5f;
    const float below = std::floor(at);
    const int i = static_cast<int>(below);
    return {std::clamp(i, 0, from - 1), std::clamp(i + 1, 0, from - 1),
            static_cast<int>(std::lround((at - below) * 256.0f))};
}

// p to q by w/256, rounded, as llvmpipe's lerp of 8-bit texels.
int lerp8(int p, int q, int w) {
    return p + (((q - p) * w + 128) >> 8);
}

Image halved(const Image& src) {
    const int w = std::max(1, src.width() / 2), h = std::max(1, src.height() / 2);
    Image out(w, h);
    for (int y = 0; y < h; ++y) {
        const Taps ty = taps(y, src.height(), h);
        for (int x = 0; x < w; ++x) {
            const Taps tx = taps(x, src.width(), w);
            const Rgba8 a = src.at(tx.first, ty.first), b = src.at(tx.second, ty.first),
                        c = src.at(tx.first, ty.second), d = src.at(tx.second, ty.second);
            auto blend = [&](int p, int q, int r, int t) {
                return static_cast<std::uint8_t>(
                    lerp8(lerp8(p, q, tx.weight), lerp8(r, t, tx.weight), ty.weight));
            };
            out.at(x, y) = {blend(a.r, b.r, c.r, d.r), blend(a.g, b.g, c.g, d.g),
                            blend(a.b, b.b, c.b, d.b), blend(a.a, b.a, c.a, d.a)};
        }
    }
    return out;
}

// i modulo n, never negative: GL_REPEAT.
int wrapped(int i, int n) {
    const int m = i % n;
    return m < 0 ? m + n : m;
}

glm::vec4 texel(const Image& img, int x, int y) {
    const Rgba8 p = img.at(wrapped(x, img.width()), wrapped(y, img.height()));
    return glm::vec4(p.r, p.g, p.b, p.a) / 255.0f;
}

glm::vec4 nearest(const Image& img, const glm::vec2& uv) {
    return texel(img, static_cast<int>(std::floor(uv.x * static_cast<float>(img.width()))),
                 static_cast<int>(std::floor(uv.y * static_cast<float>(img.height()))));
}

// The largest difference, in any channel, between the 2x2 texels a bilinear sample at uv reads.
float footprintContrast(const Image& img, const glm::vec2& uv) {
    const int i = static_cast<int>(std::floor(uv.x * static_cast<float>(img.width()) - 0.5f));
    const int j = static_cast<int>(std::floor(uv.y * static_cast<float>(img.height()) - 0.5f));
    const glm::vec4 a = texel(img, i, j), b = texel(img, i + 1, j), c = texel(img, i, j + 1),
                    d = texel(img, i + 1, j + 1);
    const glm::vec4 spread =
        glm::max(glm::max(a, b), glm::max(c, d)) - glm::min(glm::min(a, b), glm::min(c, d));
    return std::max({spread.x, spread.y, spread.z});
}

// A weight in 1/256 steps as llvmpipe's sampler applies it to 8-bit texels: rescaled from 0..255
// to 0..256 (w + w / 128) and the product rounded.
int samplerLerp8(int p, int q, int w) {
    return p + (((q - p) * (w + (w >> 7)) + 128) >> 8);
}

// A coordinate in llvmpipe's fixed point (8 fractional bits, the half texel taken off after
// the floor), its texel and its weight.
struct FixedTap {
    int texel;
    int weight;  // 0..255
};
FixedTap fixedTap(float u, int side) {
    const int fixed = static_cast<int>(std::floor(u * static_cast<float>(side) * 256.0f)) - 128;
    return {fixed >> 8, fixed & 255};
}

SamplerModel gSamplerModel = SamplerModel::Float;

// GL_LINEAR on one level in floats: the weights exact, no rounding (the browser's sampler and a
// GPU's are within a step of it, each its own way).
glm::vec4 bilinearFloat(const Image& img, const glm::vec2& uv) {
    const float s = uv.x * static_cast<float>(img.width()) - 0.5f;
    const float t = uv.y * static_cast<float>(img.height()) - 0.5f;
    const float fs = std::floor(s), ft = std::floor(t);
    const int i = static_cast<int>(fs), j = static_cast<int>(ft);
    const float a = s - fs, b = t - ft;
    const glm::vec4 top = glm::mix(texel(img, i, j), texel(img, i + 1, j), a);
    const glm::vec4 bottom = glm::mix(texel(img, i, j + 1), texel(img, i + 1, j + 1), a);
    return glm::mix(top, bottom, b);
}

// GL_LINEAR on one level as llvmpipe filters 8-bit texels: the texels and weights of the
// coordinates in fixed point, each lerp rounded to 8 bits. (A float bilinear is within half a
// step of it, but a step here is a step in every term the texel multiplies.)
glm::vec4 bilinear(const Image& img, const glm::vec2& uv) {
    if (gSamplerModel == SamplerModel::Float) return bilinearFloat(img, uv);
    const FixedTap s = fixedTap(uv.x, img.width()), t = fixedTap(uv.y, img.height());
    auto at = [&](int x, int y) {
        return img.at(wrapped(x, img.width()), wrapped(y, img.height()));
    };
    const Rgba8 p = at(s.texel, t.texel), q = at(s.texel + 1, t.texel),
                r = at(s.texel, t.texel + 1), w = at(s.texel + 1, t.texel + 1);
    auto blend = [&](int a, int b, int c, int d) {
        return static_cast<float>(samplerLerp8(samplerLerp8(a, b, s.weight),
                                               samplerLerp8(c, d, s.weight), t.weight)) /
               255.0f;
    };
    return {blend(p.r, q.r, r.r, w.r), blend(p.g, q.g, r.g, w.g), blend(p.b, q.b, r.b, w.b),
            blend(p.a, q.a, r.a, w.a)};
}

// llvmpipe's lp_build_fast_log2: for x = m 2^e with m in [1, 2), (e - 1) + m.
float fastLog2(float x) {
    int e = 0;
    const float half = std::frexp(x, &e);  // x = half 2^e, half in [0.5, 1)
    return static_cast<float>(e - 2) + 2.0f * half;
}

}  // namespace

MipChain::MipChain(Image base) {
    levels_.push_back(std::move(base));
    while (levels_.back().width() > 1 || levels_.back().height() > 1) {
        levels_.push_back(halved(levels_.back()));
    }
}

MipChain MipChain::inverted() const {
    MipChain out = *this;
    for (Image& l : out.levels_) {
        for (int y = 0; y < l.height(); ++y) {
            for (int x = 0; x < l.width(); ++x) {
                Rgba8& p = l.at(x, y);
                p = {static_cast<std::uint8_t>(255 - p.r), static_cast<std::uint8_t>(255 - p.g),
                     static_cast<std::uint8_t>(255 - p.b), p.a};
            }
        }
    }
    return out;
}

std::size_t MipChain::bytes() const {
    std::size_t n = 0;
    for (const Image& l : levels_) {
        n += static_cast<std::size_t>(l.width()) * static_cast<std::size_t>(l.height()) * 4;
    }
    return n;
}

float levelOfDetail(const MipChain& chain, const UvDerivatives& d) {
    const glm::vec2 size(static_cast<float>(chain.level(0).width()),
                         static_cast<float>(chain.level(0).height()));
    const glm::vec2 dx = d.dx * size, dy = d.dy * size;
    const float rho2 = std::max(dx.x * dx.x + dx.y * dx.y, dy.x * dy.x + dy.y * dy.y);
    if (!(rho2 > 0.0f) || !std::isfinite(rho2)) return -std::numeric_limits<float>::infinity();
    return 0.5f * fastLog2(rho2);
}

glm::vec4 sampleTexture(const MipChain& chain, TextureFilter filter, const glm::vec2& uv,
                        const UvDerivatives& d) {
    switch (filter) {
        case TextureFilter::Nearest:
            return nearest(chain.level(0), uv);
        case TextureFilter::Linear:
            return bilinear(chain.level(0), uv);
        case TextureFilter::Mipmap:
            break;
    }
    const float lod = levelOfDetail(chain, d);
    // Magnified (lod <= 0, GL's c = 0): the mag filter, bilinear on level 0.
    if (!(lod > 0.0f)) return bilinear(chain.level(0), uv);
    const int last = chain.levelCount() - 1;
    const float whole = std::floor(lod);
    const int first = static_cast<int>(whole);
    if (first >= last) return bilinear(chain.level(last), uv);
    // The two levels' 8-bit colours lerped by the fraction in 1/256 steps, as the texels are.
    if (gSamplerModel == SamplerModel::Float) {
        return glm::mix(bilinear(chain.level(first), uv), bilinear(chain.level(first + 1), uv),
                        lod - whole);
    }
    const int weight = std::min(static_cast<int>((lod - whole) * 256.0f), 255);
    const glm::vec4 p = bilinear(chain.level(first), uv), q = bilinear(chain.level(first + 1), uv);
    glm::vec4 out;
    for (int c = 0; c < 4; ++c) {
        out[c] =
            static_cast<float>(samplerLerp8(static_cast<int>(std::lround(p[c] * 255.0f)),
                                            static_cast<int>(std::lround(q[c] * 255.0f)), weight)) /
            255.0f;
    }
    return out;
}

float sampleContrast(const MipChain& chain, TextureFilter filter, const glm::vec2& uv,
                     const UvDerivatives& d) {
    if (filter == TextureFilter::Nearest) return 0.0f;  // one texel: no weights
    const float lod = filter == TextureFilter::Mipmap ? levelOfDetail(chain, d) : 0.0f;
    if (!(lod > 0.0f)) return footprintContrast(chain.level(0), uv);
    const int last = chain.levelCount() - 1;
    const int first = std::min(static_cast<int>(std::floor(lod)), last);
    return std::max(footprintContrast(chain.level(first), uv),
                    footprintContrast(chain.level(std::min(first + 1, last)), uv));
}

void setSamplerModel(SamplerModel m) {
    gSamplerModel = m;
}

SamplerModel samplerModel() {
    return gSamplerModel;
}

}  // namespace phonglab
