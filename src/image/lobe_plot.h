// The lobe plot as an image: what the lab's inspect panel draws, for `explain --lobe`.
#pragma once

#include "image/image.h"
#include "lighting/lobe.h"

namespace phonglab {

inline constexpr int kLobePlotWidth = 400;
inline constexpr int kLobePlotHeight = 220;

// N up from the bottom centre, the diffuse cosine grey, the specular power orange, L yellow, N
// blue, V a white dot at its angle on the specular curve, where its value is (the colours of
// lighting/vector_colours.h).
Image lobePlot(const Lobe& lobe);

}  // namespace phonglab
