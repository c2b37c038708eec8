// How the renderer issues its draws: phonglab's instanced path, or the chapter's way.
#pragma once

#include <array>
#include <string_view>

namespace phonglab {

enum class RenderPath {
    // Objects that share a mesh are one instanced draw; matrices computed on the CPU in one
    // pass and uploaded in one buffer; objects outside the view culled; nearer objects first.
    Instanced,
    // The chapter's way, kept as the baseline of the benchmarks: one draw per object, in the
    // scene's order, every uniform set by name for every draw, inverse() in the vertex shader.
    Naive,
};
inline constexpr std::array<std::string_view, 2> kRenderPathNames = {"instanced", "naive"};

}  // namespace phonglab
