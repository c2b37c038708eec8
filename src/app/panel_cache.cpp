// The panel's texture: compared, redrawn, shown.
#include "app/panel_cache.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <epoxy/gl.h>
#include <imgui_impl_opengl3.h>

#include "gl/render_state.h"

namespace phonglab {

namespace {

template <typename T>
void append(std::vector<std::uint8_t>& out, const T* data, std::size_t count) {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(data);
    out.insert(out.end(), bytes, bytes + count * sizeof(T));
}

// The lists [begin, end) of the frame drawn by ImGui's backend, as a frame of their own.
void drawLists(const ImDrawData& frame, int begin, int end) {
    if (begin >= end) return;
    ImDrawData part = frame;
    part.CmdLists = frame.CmdLists + begin;
    part.CmdListsCount = end - begin;
    part.TotalVtxCount = part.TotalIdxCount = 0;
    for (int i = begin; i < end; ++i) {
        part.TotalVtxCount += frame.CmdLists[i]->VtxBuffer.Size;
        part.TotalIdxCount += frame.CmdLists[i]->IdxBuffer.Size;
    }
    ImGui_ImplOpenGL3_RenderDrawData(&part);
}

// Whether any of the lists [begin, end) draws a vertex left of x (display coordinates).
bool reachesLeftOf(const ImDrawData& frame, int begin, int end, float x) {
    for (int i = begin; i < end; ++i) {
        for (const ImDrawVert& v : frame.CmdLists[i]->VtxBuffer) {
            if (v.pos.x - frame.DisplayPos.x < x) return true;
        }
    }
    return false;
}

}  // namespace

PanelPresent PanelCache::render(ImDrawData& frame, const ImDrawList* panel, float width,
                                PanelColumn column) {
    int at = -1;
    for (int i = 0; i < frame.CmdListsCount; ++i) {
        if (frame.CmdLists[i] == panel) at = i;
    }
    if (at < 0) {
        ImGui_ImplOpenGL3_RenderDrawData(&frame);
        shownAlone_ = false;
        return PanelPresent::Whole;
    }
    drawLists(frame, 0, at);  // whatever lies behind the panel (it is opaque)
    const bool drawnOver = at > 0;
    const bool redrawn = changed(*frame.CmdLists[at], frame, width);
    if (redrawn) redraw(*frame.CmdLists[at], frame, width);
    const bool over = reachesLeftOf(frame, at + 1, frame.CmdListsCount, width);
    const bool whole = column != PanelColumn::KeptByWindow || redrawn || over || !shownAlone_;
    // Else showLast's copy at the frame's start stands (unless lists were drawn over it), or the
    // window's column is this panel already.
    if (redrawn || (column == PanelColumn::Copied ? drawnOver : whole)) {
        showLast(static_cast<int>(std::lround(frame.DisplaySize.y * frame.FramebufferScale.y)));
    }
    drawLists(frame, at + 1, frame.CmdListsCount);  // tooltips, popups, the view's labels
    shownAlone_ = whole ? !over : shownAlone_;
    return whole ? PanelPresent::Whole : PanelPresent::ViewAlone;
}

bool PanelCache::changed(const ImDrawList& panel, const ImDrawData& frame, float width) {
    now_.clear();
    const float size[] = {width,
                          frame.DisplaySize.y,
                          frame.FramebufferScale.x,
                          frame.FramebufferScale.y,
                          frame.DisplayPos.x,
                          frame.DisplayPos.y};
    append(now_, size, 6);
    append(now_, panel.VtxBuffer.Data, static_cast<std::size_t>(panel.VtxBuffer.Size));
    append(now_, panel.IdxBuffer.Data, static_cast<std::size_t>(panel.IdxBuffer.Size));
    for (const ImDrawCmd& c : panel.CmdBuffer) {
        // A callback's effect cannot be compared: such a panel is drawn every frame.
        if (c.UserCallback != nullptr) return true;
        append(now_, &c.ClipRect, 1);
        append(now_, &c.TextureId, 1);
        const unsigned counts[] = {c.VtxOffset, c.IdxOffset, c.ElemCount};
        append(now_, counts, 3);
    }
    const bool same = now_ == last_;
    if (!same) last_.swap(now_);
    return !same;
}

void PanelCache::redraw(ImDrawList& panel, const ImDrawData& frame, float width) {
    const int w = static_cast<int>(std::lround(width * frame.FramebufferScale.x));
    const int h = static_cast<int>(std::lround(frame.DisplaySize.y * frame.FramebufferScale.y));
    if (w <= 0 || h <= 0) return;
    if (!texture_) {
        texture_ = gl::makeTexture();
        framebuffer_ = gl::makeFramebuffer();
    }
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    glBindTexture(GL_TEXTURE_2D, texture_.id());
    if (w != textureWidth_ || h != textureHeight_) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV,
                     nullptr);
        // Nearest: each of the view's pixels is exactly one of the texture's.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_.id(),
                               0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
            throw std::runtime_error("the panel's framebuffer is incomplete");
        }
        textureWidth_ = w;
        textureHeight_ = h;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    gl::openForClear();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    // The panel as a frame of its own, its display the texture: the backend sets the viewport
    // to DisplaySize x FramebufferScale and maps the panel's coordinates onto it.
    ImDrawData one = frame;
    ImDrawList* lists[] = {&panel};
    one.CmdLists = lists;
    one.CmdListsCount = 1;
    one.TotalVtxCount = panel.VtxBuffer.Size;
    one.TotalIdxCount = panel.IdxBuffer.Size;
    one.DisplaySize = ImVec2(width, frame.DisplaySize.y);
    ImGui_ImplOpenGL3_RenderDrawData(&one);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    ++redraws_;
}

void PanelCache::showLast(int framebufferHeight) {
    if (textureWidth_ == 0 || textureHeight_ != framebufferHeight) return;
    if (!copierVertices_) {
        // One triangle over the viewport, each fragment its texel: no blending (the panel is
        // opaque), no filtering. In llvmpipe this costs about 0.7 ms at 360x1080 where a
        // glBlitFramebuffer of the same pixels costs 1.2 ms (both measured in a bare window);
        // it also draws into a multisampled window, which a blit cannot.
        const gl::ShaderStage stages[] = {
            {GL_VERTEX_SHADER,
             "#version 330 core\n"
             "void main() {\n"
             "    vec2 p = vec2(gl_VertexID & 1, gl_VertexID >> 1) * 4.0 - 1.0;\n"
             "    gl_Position = vec4(p, 0.0, 1.0);\n"
             "}\n",
             {"panel copy (vertex)"},
             {},
             {}},
            {GL_FRAGMENT_SHADER,
             "#version 330 core\n"
             "uniform sampler2D panel;\n"
             "out vec4 colour;\n"
             "void main() { colour = texelFetch(panel, ivec2(gl_FragCoord.xy), 0); }\n",
             {"panel copy (fragment)"},
             {},
             {}},
        };
        const char* const loose[] = {"panel"};  // a sampler: texture unit 0, its default
        copier_ = gl::ShaderProgram::buildWithLooseUniforms(stages, loose);
        copierVertices_ = gl::makeVertexArray();
        features_ = gl::queryFeatures();
    }
    // The lab's draws set their own state (the renderer forgets what it knew, ImGui's backend
    // sets all of its own): only what GL keeps between them is put back.
    GLint viewport[4], program = 0, vertexArray = 0, texture = 0, unit = 0;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    glViewport(0, 0, textureWidth_, textureHeight_);  // the panel's column, the whole height
    gl::applyWhole(gl::kCopyState, features_);
    copier_.use();
    glBindVertexArray(copierVertices_.id());
    glBindTexture(GL_TEXTURE_2D, texture_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture));
    glActiveTexture(static_cast<GLenum>(unit));
    glBindVertexArray(static_cast<GLuint>(vertexArray));
    glUseProgram(static_cast<GLuint>(program));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

}  // namespace phonglab
