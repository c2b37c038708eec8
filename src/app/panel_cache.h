// The panel drawn once into a texture and shown from there while it does not change: rasterized
// in software (llvmpipe), its thousands of text and widget triangles cost ~8 ms a frame at
// 1920x1080, a copy of its pixels a fraction of one. What changes is seen exactly: the panel's
// vertices, indices and commands are compared byte for byte with the last drawn ones. Where the
// window can show part of its back buffer (presentPart), even the copy is left out: while the
// panel does not change, only the view is shown, and the window keeps the panel it shows.
#pragma once

#include <cstdint>
#include <vector>

#include <imgui.h>

#include "gl/gl_features.h"
#include "gl/gl_object.h"
#include "gl/shader_program.h"

namespace phonglab {

// What the window has to show at the end of a frame.
enum class PanelPresent {
    Whole,      // the whole back buffer (a swap)
    ViewAlone,  // all but the panel's column, which the window still shows as it is
};

// The panel's column at the end of a frame, before the panel is drawn.
enum class PanelColumn {
    Copied,        // showLast copied the picture at the frame's start (the window shows all)
    KeptByWindow,  // not copied: the window shows the back buffer but for the column, which
                   // it still shows as last shown
    LostByWindow,  // not copied, and the window's content was lost (exposed)
};

class PanelCache {
  public:
    // At the start of a frame, right after the window is cleared: the last panel drawn, copied
    // into its column of the bound default framebuffer (`framebufferHeight` pixels high), when
    // there is one of that height.
    void showLast(int framebufferHeight);
    // At the end of the frame: ImGui's lists before and after `panel` as ImGui's backend draws
    // them; `panel` (an opaque window over [0, width) and the display's height) drawn into the
    // texture again and shown only when its draw data changed (or a list behind it was drawn
    // over the copy). With no panel (hidden), everything is drawn as it is.
    //
    // `column`: whether showLast copied the picture at the frame's start, or the window can show
    // the back buffer but for the panel's column (presentPart) and showLast was not called.
    // ViewAlone is returned while the column the window shows is this frame's panel and nothing
    // else: not when the panel changed, the window lost its content, a list (a tooltip, a popup)
    // reaches into the column now, or one did in the last frame shown whole.
    PanelPresent render(ImDrawData& frame, const ImDrawList* panel, float width,
                        PanelColumn column);

    // How many frames drew the panel's triangles, for the tests and the stats.
    long redraws() const { return redraws_; }

  private:
    bool changed(const ImDrawList& panel, const ImDrawData& frame, float width);
    void redraw(ImDrawList& panel, const ImDrawData& frame, float width);

    gl::TextureName texture_;
    gl::FramebufferName framebuffer_;
    int textureWidth_ = 0, textureHeight_ = 0;
    std::vector<std::uint8_t> last_;  // the drawn panel's data
    std::vector<std::uint8_t> now_;   // this frame's, compared with last_
    // Draws the texture over the panel's column; made with the first copy (GL's context is
    // current by then, not when the lab's members are made).
    gl::ShaderProgram copier_;
    gl::VertexArrayName copierVertices_;
    gl::GlFeatures features_;  // the context's, asked when the copier is built
    long redraws_ = 0;
    bool shownAlone_ = false;  // the window's column shows the panel's picture and nothing else
};

}  // namespace phonglab
