// Procedural crate maps: planks of value-noise wood grain inside a bevelled steel frame.
#include "image/builtin_maps.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace phonglab {

namespace {

constexpr int kSide = 512;
constexpr int kFrame = 44;  // the steel frame's width in texels
constexpr int kPlanks = 5;  // across the wood between the frame's sides

// A hash of a lattice point in [0, 1]: the same on every machine.
float lattice(int x, int y, int seed) {
    std::uint32_t h = static_cast<std::uint32_t>(x) * 374761393u +
                      static_cast<std::uint32_t>(y) * 668265263u +
                      static_cast<std::uint32_t>(seed) * 2147483647u;
    h = (h ^ (h >> 13)) * 1274126177u;
    h ^= h >> 16;
    return static_cast<float>(h & 0xffffu) / 65535.0f;
}

// Smooth value noise at (x, y) in lattice units.
float noise(float x, float y, int seed) {
    const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
    const float fx = x - static_cast<float>(ix), fy = y - static_cast<float>(iy);
    const float sx = fx * fx * (3.0f - 2.0f * fx), sy = fy * fy * (3.0f - 2.0f * fy);
    const float a = lattice(ix, iy, seed), b = lattice(ix + 1, iy, seed);
    const float c = lattice(ix, iy + 1, seed), d = lattice(ix + 1, iy + 1, seed);
    return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

// What a texel of the crate is: steel (with its distance from the frame's inner edge, for the
// bevel) or wood (with its plank).
struct Part {
    bool steel = false;
    int edge = 0;   // steel: texels to the frame's inner edge
    int plank = 0;  // wood: which plank
};

Part partAt(int x, int y) {
    const int d = std::min({x, y, kSide - 1 - x, kSide - 1 - y});
    // The diagonal brace from corner to corner is steel too.
    const int diagonal = std::abs(x - y);
    if (d < kFrame) return {true, kFrame - d, 0};
    if (diagonal < kFrame / 2) return {true, kFrame / 2 - diagonal, 0};
    const int inner = kSide - 2 * kFrame;
    return {false, 0, std::clamp((x - kFrame) * kPlanks / inner, 0, kPlanks - 1)};
}

std::uint8_t byte(float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

Rgba8 crateTexel(int x, int y) {
    const Part p = partAt(x, y);
    if (p.steel) {
        // Brushed grey steel, darker at its edges (a bevel), with rivets at the corners.
        const float brush =
            0.05f * noise(static_cast<float>(x) * 0.5f, static_cast<float>(y) * 0.02f, 3);
        const float bevel = p.edge < 4 ? 0.75f : 1.0f;
        const float v = (0.42f + brush) * bevel;
        return {byte(v), byte(v * 1.02f), byte(v * 1.06f), 255};
    }
    // Wood: grain along y, each plank its own tone, a dark seam between planks.
    const float u = static_cast<float>(x) / 12.0f, w = static_cast<float>(y) / 90.0f;
    const float grain = noise(u, w, 11 + p.plank) * 0.6f + noise(u * 3.0f, w * 3.0f, 5) * 0.4f;
    const float rings = 0.5f + 0.5f * std::sin((grain * 8.0f + u * 0.7f) * 3.14159265f);
    const float tone = 0.85f + 0.15f * lattice(p.plank, 0, 7);
    const int inner = kSide - 2 * kFrame;
    const int seamAt = (x - kFrame) * kPlanks % inner;
    const float seam = seamAt < kPlanks * 3 ? 0.45f : 1.0f;
    const float r = (0.55f + 0.2f * rings) * tone * seam;
    return {byte(r), byte(r * 0.68f), byte(r * 0.38f), 255};
}

Rgba8 specularTexel(int x, int y) {
    const Part p = partAt(x, y);
    if (!p.steel) {
        // The wood hardly shines: a trace, so that the grain catches a little light.
        const float v =
            0.03f + 0.03f * noise(static_cast<float>(x) / 12.0f, static_cast<float>(y) / 90.0f, 11);
        return {byte(v), byte(v), byte(v), 255};
    }
    const float brush =
        0.1f * noise(static_cast<float>(x) * 0.5f, static_cast<float>(y) * 0.02f, 3);
    const float v = (p.edge < 4 ? 0.6f : 0.85f) + brush;
    return {byte(v), byte(v), byte(v), 255};
}

Rgba8 emissionTexel(int x, int y) {
    const Part p = partAt(x, y);
    if (p.steel) return {0, 0, 0, 255};
    // Thin glowing lines in a circuit's pattern on the wood, fading at their ends.
    const int cell = 32;
    const int cx = (x - kFrame) / cell, cy = (y - kFrame) / cell;
    const int lx = (x - kFrame) % cell, ly = (y - kFrame) % cell;
    const bool across = lattice(cx, cy, 21) > 0.55f && ly >= 14 && ly < 17;
    const bool down = lattice(cx, cy, 23) > 0.6f && lx >= 14 && lx < 17;
    if (!across && !down) return {0, 0, 0, 255};
    const float glow = 0.6f + 0.4f * lattice(cx, cy, 25);
    return {byte(0.1f * glow), byte(glow), byte(0.35f * glow), 255};
}

// The chapter's second exercise: the specular map inverted, so the wood shines and the steel
// does not (what a learner's 1.0 - texel gives).
Rgba8 invertedSpecularTexel(int x, int y) {
    const Rgba8 t = specularTexel(x, y);
    return {static_cast<std::uint8_t>(255 - t.r), static_cast<std::uint8_t>(255 - t.g),
            static_cast<std::uint8_t>(255 - t.b), 255};
}

// The chapter's third exercise: a specular map in colour: the steel's highlight copper, its
// bevel blue, the wood's a trace of green; each channel its own, so that a shader reading one
// channel for all three shows.
Rgba8 colouredSpecularTexel(int x, int y) {
    const Part p = partAt(x, y);
    const float v = static_cast<float>(specularTexel(x, y).r) / 255.0f;
    if (!p.steel) return {byte(v * 0.3f), byte(v * 1.6f), byte(v * 0.5f), 255};
    if (p.edge < 4) return {byte(v * 0.3f), byte(v * 0.6f), byte(v * 1.1f), 255};
    return {byte(v * 1.05f), byte(v * 0.62f), byte(v * 0.32f), 255};
}

// What a shader that reads the coloured map's red channel for all three makes of it (a slip the
// check names).
Rgba8 colouredSpecularRedTexel(int x, int y) {
    const std::uint8_t r = colouredSpecularTexel(x, y).r;
    return {r, r, r, 255};
}

Image make(Rgba8 (*texel)(int, int)) {
    Image img(kSide, kSide);
    for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) img.at(x, y) = texel(x, y);
    }
    return img;
}

}  // namespace

std::optional<Image> builtinMap(std::string_view name) {
    if (name == "crate") return make(&crateTexel);
    if (name == "crate-specular") return make(&specularTexel);
    if (name == "crate-emission") return make(&emissionTexel);
    if (name == "crate-specular-inverted") return make(&invertedSpecularTexel);
    if (name == "crate-specular-colour") return make(&colouredSpecularTexel);
    if (name == "crate-specular-colour-red") return make(&colouredSpecularRedTexel);
    return std::nullopt;
}

std::string_view builtinInversionOf(std::string_view name) {
    return name == "crate-specular-inverted" ? "crate-specular" : "";
}

}  // namespace phonglab
