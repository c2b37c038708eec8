// RenderState: the fixed-function state a draw needs (culling, winding, depth, polygon mode and
// offset, blending, scissor), as one value baked into a pipeline and applied in one place.
#pragma once

#include <cstdint>

#include "gl/gl_features.h"

namespace phonglab::gl {

enum class DepthTest : std::uint8_t { Off, Less, LessOrEqual };

struct RenderState {
    bool cullBackFaces = true;
    bool clockwiseFront = false;  // a mirroring model matrix reverses the winding
    DepthTest depth = DepthTest::Less;
    bool depthWrite = true;
    // Triangles drawn as their edges (desktop GL's glPolygonMode); with `offset`, pulled towards
    // the camera so that the surface under them does not hide them.
    bool lines = false;
    bool offset = false;
    bool blend = false;   // premultiplied-alpha "over"
    bool scissor = true;  // the rectangle itself is the draw's (applyScissor)
    friend bool operator==(const RenderState&, const RenderState&) = default;
};

// The one place render state reaches GL. Remembers what it set, so that a draw of many runs
// sets only what changes between them; forget() after other code (ImGui, a blit) touched GL.
class RenderStateApplier {
  public:
    explicit RenderStateApplier(const GlFeatures& features) : features_(features) {}
    void apply(const RenderState& s);
    void forget() { known_ = false; }

  private:
    GlFeatures features_;
    RenderState current_;
    bool known_ = false;
};

// A copy of a whole picture (the panel's texture into its column): no culling, no depth, no
// blending, no scissor.
inline constexpr RenderState kCopyState{.cullBackFaces = false,
                                        .depth = DepthTest::Off,
                                        .depthWrite = false,
                                        .blend = false,
                                        .scissor = false};

// `s` set whole, for code that keeps no applier of its own (a copy between ImGui's draws); the
// renderer sets its state whole again at each draw (SceneRenderer forgets what it knew).
void applyWhole(const RenderState& s, const GlFeatures& features);

// Before a glClear of a whole target: glClear obeys the scissor and the depth mask, which the
// last pipeline may have left on and closed.
void openForClear();

// The window's multisampling on or off (desktop GL, a window with MSAA samples).
void setMultisample(bool on);

}  // namespace phonglab::gl
