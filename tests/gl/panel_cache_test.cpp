// The panel's picture on a real GL driver, with Dear ImGui's own backend: what a frame shows is
// the panel as drawn, and the window is told to show the view alone only while the column it
// shows is this frame's panel and nothing else.
#include <cmath>
#include <vector>

#include <epoxy/gl.h>
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "app/panel_cache.h"
#include "gl/gl_fixture.h"
#include "gl/gl_object.h"

namespace phonglab {
namespace {

constexpr int kWidth = 520, kHeight = 240;
constexpr float kPanel = 200.0f;

// A window-sized framebuffer of its own, bound as the frame's target, and ImGui with its
// OpenGL 3 backend on the test's context.
class PanelCacheGl : public test::GlTest {
  protected:
    void SetUp() override {
        colour_ = gl::makeTexture();
        glBindTexture(GL_TEXTURE_2D, colour_.id());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kWidth, kHeight, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     nullptr);
        framebuffer_ = gl::makeFramebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_.id(),
                               0);
        ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER),
                  static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        // Opaque, as the lab's panel is: the picture is copied, not blended.
        ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w = 1.0f;
        ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
    }
    void TearDown() override {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui::DestroyContext();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }

    // One frame: the panel (its text `label`) over [0, kPanel), and with `over` a second window
    // reaching into the panel's column, as a tooltip or F1's help does; then the panel cache's
    // answer for a column in the state `column`.
    PanelPresent frame(PanelCache& cache, const char* label, bool over, PanelColumn column) {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(kWidth, kHeight);
        io.DeltaTime = 1.0f / 60.0f;
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(kPanel, kHeight));
        ImGui::Begin("panel", nullptr,
                     ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                         ImGuiWindowFlags_NoBringToFrontOnFocus);
        ImGui::TextUnformatted(label);
        const ImDrawList* panel = ImGui::GetWindowDrawList();
        ImGui::End();
        if (over) {
            ImGui::SetNextWindowPos(ImVec2(kPanel - 60.0f, 80.0f));
            ImGui::SetNextWindowSize(ImVec2(200.0f, 60.0f));
            ImGui::Begin("over", nullptr, ImGuiWindowFlags_NoFocusOnAppearing);
            ImGui::TextUnformatted("over the column");
            ImGui::End();
        }
        ImGui::Render();
        clearTarget();
        if (column == PanelColumn::Copied) cache.showLast(kHeight);
        return cache.render(*ImGui::GetDrawData(), panel, kPanel, column);
    }

    // The test's framebuffer bound and cleared to the view's colour, as the lab's window is.
    void clearTarget() {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
        glViewport(0, 0, kWidth, kHeight);
        glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    }

    // The frame's pixels in the panel's column.
    std::vector<std::uint8_t> columnPixels() {
        std::vector<std::uint8_t> out(static_cast<std::size_t>(kPanel) * kHeight * 4);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
        glReadPixels(0, 0, static_cast<int>(kPanel), kHeight, GL_RGBA, GL_UNSIGNED_BYTE,
                     out.data());
        return out;
    }

    gl::TextureName colour_;
    gl::FramebufferName framebuffer_;
};

// The view alone is shown only while the window shows this very panel and nothing over it: the
// first frame, a changed panel, a window over the column (and the frame after it, which has to
// wipe it from the window), a window that lost its content: each shown whole.
TEST_F(PanelCacheGl, TheViewAloneIsShownOnlyWhileTheWindowShowsThisPanel) {
    PanelCache cache;
    using P = PanelPresent;
    using C = PanelColumn;
    EXPECT_EQ(frame(cache, "one", false, C::KeptByWindow), P::Whole);  // nothing shown yet
    EXPECT_EQ(frame(cache, "one", false, C::KeptByWindow), P::ViewAlone);
    EXPECT_EQ(frame(cache, "one", false, C::KeptByWindow), P::ViewAlone);
    EXPECT_EQ(frame(cache, "two", false, C::KeptByWindow), P::Whole);  // the panel changed
    EXPECT_EQ(frame(cache, "two", false, C::KeptByWindow), P::ViewAlone);
    // A window over the column, the panel unchanged under it: whole while it is there, and
    // once more after, or the window would keep showing it.
    EXPECT_EQ(frame(cache, "two", true, C::KeptByWindow), P::Whole);
    EXPECT_EQ(frame(cache, "two", true, C::KeptByWindow), P::Whole);
    EXPECT_EQ(frame(cache, "two", false, C::KeptByWindow), P::Whole);
    EXPECT_EQ(frame(cache, "two", false, C::KeptByWindow), P::ViewAlone);
    EXPECT_EQ(frame(cache, "two", false, C::LostByWindow), P::Whole);  // exposed
    EXPECT_EQ(frame(cache, "two", false, C::KeptByWindow), P::ViewAlone);
    // Swapping whole every frame (a GPU), always whole.
    EXPECT_EQ(frame(cache, "two", false, C::Copied), P::Whole);
    EXPECT_EQ(frame(cache, "two", false, C::Copied), P::Whole);
}

// What a frame shown whole has in its column is the panel as ImGui's backend draws it, whether
// the picture was copied at the frame's start or at its end (the window lost, or the panel
// changed); and the picture of a changed panel is the new one.
TEST_F(PanelCacheGl, AFrameShownWholeHasThePanelAsDrawn) {
    // The panel drawn by the backend itself, as with --no-panel-cache.
    const auto drawn = [&](const char* label) {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(kWidth, kHeight);
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(kPanel, kHeight));
        ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
        ImGui::TextUnformatted(label);
        ImGui::End();
        ImGui::Render();
        clearTarget();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        return columnPixels();
    };
    // Two frames each, so that ImGui's first-frame layout has settled.
    drawn("one");
    const std::vector<std::uint8_t> one = drawn("one"), two = drawn("two");
    ASSERT_NE(one, two);  // the label shows
    PanelCache cache;
    frame(cache, "one", false, PanelColumn::KeptByWindow);
    EXPECT_EQ(columnPixels(), one);  // the first: copied at its end
    frame(cache, "one", false, PanelColumn::LostByWindow);
    EXPECT_EQ(columnPixels(), one);
    frame(cache, "two", false, PanelColumn::Copied);  // copied at the start, then redrawn
    EXPECT_EQ(columnPixels(), two);
    frame(cache, "two", false, PanelColumn::Copied);
    EXPECT_EQ(columnPixels(), two);
    EXPECT_EQ(cache.redraws(), 2);
}

}  // namespace
}  // namespace phonglab
