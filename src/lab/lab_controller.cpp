// The lab's clock and divider, shared by the desktop lab and the web page.
#include "lab/lab_controller.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "reference/inspect_arrows.h"
#include "reference/side_view.h"
#include "scene/scene_flags.h"
#include "scene/usage_error.h"

namespace phonglab {

void advanceLightClock(LabState& state, double dt) {
    LightAnimationState& a = state.animation;
    if (a.playing) a.time = std::fmod(a.time + dt * a.speed, kLightPathPeriod);
    // The Materials chapter's colour animation runs while the clock plays, on a clock of its own
    // that wraps at its period (sin 2t, sin 0.7t and sin 1.3t all repeat after 20 pi), so the
    // colour never jumps.
    if (a.playing && state.scene.lightColorAnimation) {
        state.scene.colorTime = static_cast<float>(std::fmod(
            static_cast<double>(state.scene.colorTime) + dt * a.speed, kLightColorPeriod));
    }
    if (a.onPath) {
        state.scene.time = a.time;
    } else {
        state.scene.time.reset();
    }
}

void togglePlay(LabState& state) {
    LightAnimationState& a = state.animation;
    a.playing = !a.playing;
    if (a.playing && !state.scene.lightColorAnimation) a.onPath = true;
}

float dividerThroughObjects(const Scene& scene) {
    // Through the middle of the object the split compares, so that both halves show it: the
    // largest on screen (a demo's cube beside a small sphere: the cube), its middle the centre
    // of its bounding box's projection (the built-in meshes fit in [-0.5, 0.5]^3; not the
    // origin's projection, which a turned, stretched object leaves off its middle).
    const float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
    const glm::mat4 toClip = projectionMatrix(scene.camera, aspect) * viewMatrix(scene.camera);
    float best = -1.0f, middle = 0.5f;
    for (const Object& o : scene.objects) {
        const glm::mat4 m = toClip * modelMatrix(o);
        float lo = 2.0f, hi = -2.0f, bottom = 2.0f, top = -2.0f;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec4 p(corner & 1 ? 0.5f : -0.5f, corner & 2 ? 0.5f : -0.5f,
                              corner & 4 ? 0.5f : -0.5f, 1.0f);
            const glm::vec4 c = m * p;
            if (c.w <= 0.0f) continue;  // behind the camera
            const float x = std::clamp(c.x / c.w, -1.0f, 1.0f);
            const float y = std::clamp(c.y / c.w, -1.0f, 1.0f);
            lo = std::min(lo, x);
            hi = std::max(hi, x);
            bottom = std::min(bottom, y);
            top = std::max(top, y);
        }
        if (hi < lo) continue;
        const float area = (hi - lo) * (top - bottom);
        if (area > best) {
            best = area;
            middle = 0.5f * (0.5f * (lo + hi) + 1.0f);
        }
    }
    return std::clamp(middle, 0.05f, 0.95f);
}

void toggleSplit(LabState& state) {
    state.split.on = !state.split.on;
    if (state.split.on) state.split.divider = dividerThroughObjects(state.scene);
}

int dividerColumn(const LabState& state) {
    const int w = state.scene.width;
    return std::clamp(static_cast<int>(std::lround(state.split.divider * static_cast<float>(w))), 1,
                      std::max(1, w - 1));
}

void setDivider(LabState& state, double fraction) {
    state.split.divider = std::clamp(static_cast<float>(fraction), 0.05f, 0.95f);
}

void setDividerAt(LabState& state, double x) {
    if (state.scene.width > 0) setDivider(state, x / static_cast<double>(state.scene.width));
}

PixelRect splitRegion(const LabState& state) {
    const int d = dividerColumn(state);
    return {d, 0, state.scene.width - d, state.scene.height};
}

Inspection inspectOnTheReference(const LabState& state, const MeshSource& meshes, Scene& world) {
    Inspection out;
    if (!state.inspect) return out;
    const auto pixel = pixelOf(state.scene, {state.inspect->object, state.inspect->local});
    if (!pixel) return out;
    const auto [x, y] = *pixel;
    world = state.scene;
    world.shading.space = LightingSpace::World;  // the figures' vectors in world space
    InspectReport r;
    r.x = x;
    r.y = y;
    try {
        r.cpu = referenceLedger(world, x, y, meshes);
    } catch (const std::exception& e) {
        out.referenceError = e.what();
        return out;
    }
    if (r.cpu.hit != SurfaceKind::Object) return out;
    out.report = std::move(r);
    return out;
}

std::vector<ScreenArrow> screenArrows(const Scene& s, const std::vector<LabelledArrow>& arrows) {
    const float aspect = static_cast<float>(s.width) / static_cast<float>(std::max(1, s.height));
    const glm::mat4 toClip = projectionMatrix(s.camera, aspect) * viewMatrix(s.camera);
    auto screen = [&](const glm::vec3& p) -> std::optional<glm::vec2> {
        const glm::vec4 c = toClip * glm::vec4(p, 1.0f);
        if (c.w <= 0.0f) return std::nullopt;
        return glm::vec2((c.x / c.w + 1.0f) * 0.5f * static_cast<float>(s.width),
                         (1.0f - c.y / c.w) * 0.5f * static_cast<float>(s.height));
    };
    std::vector<ScreenArrow> out;
    for (const LabelledArrow& a : arrows) {
        const auto from = screen(a.from), tip = screen(a.tip);
        if (!from || !tip) continue;
        const glm::vec2 d = *tip - *from;
        const float len = std::max(1.0f, glm::length(d));
        out.push_back({a.vector, *from, *tip, *tip + d / len * 10.0f});
    }
    return out;
}

void toggleSideView(LabState& state, const PixelLedger* cpu) {
    state.noteDemo.reset();
    state.noteBefore.reset();
    if (state.sideViewFrom) {
        state.scene.camera = *state.sideViewFrom;
        state.scene.viewer.reset();
        state.sideViewFrom.reset();
        for (const LabState::HeldLight& h : state.sideViewHeldLights) {
            if (h.index >= state.scene.lights.size()) continue;
            Light& l = state.scene.lights[h.index];
            l.position = h.position;
            l.direction = h.direction;
            l.followCamera = true;
        }
        state.sideViewHeldLights.clear();
        state.lastNote = "back to your view";
        return;
    }
    if (cpu == nullptr || cpu->lights.empty()) {
        state.lastNote = "the side view needs an inspected point: I, then a click on an object";
        return;
    }
    const Scene& s = state.scene;
    state.sideViewFrom = s.camera;
    // The flashlight stays where the camera was, lighting as it did.
    state.sideViewHeldLights.clear();
    for (std::size_t i = 0; i < state.scene.lights.size(); ++i) {
        const Light& l = state.scene.lights[i];
        if (!l.followCamera) continue;
        state.sideViewHeldLights.push_back({i, l.position, l.direction});
        holdLight(state.scene, i);
    }
    const glm::vec3 eye = viewerPosition(s);
    const float aspect = static_cast<float>(s.width) / static_cast<float>(std::max(1, s.height));
    state.scene.camera = sideViewCamera(s.camera, labelledArrows(*cpu), aspect);
    state.scene.viewer = eye;
    state.lastNote =
        "side view of the arrows: the lighting still sees the point from your camera (the "
        "viewer, where V points); O or the button again to go back";
}

std::string refusedAsDrawn(const LabState& state) {
    auto refusal = [](const Scene& scene) -> std::string {
        try {
            validateScene(scene);
        } catch (const UsageError& e) {
            // Gouraud with maps: what the lab draws instead of refusing.
            const std::string why = e.what();
            const bool mapsUnder = scene.shading.evaluate == Evaluate::Vertex &&
                                   why.rfind("--evaluate: ", 0) == 0 &&
                                   std::any_of(scene.materials.begin(), scene.materials.end(),
                                               [](const MaterialSpec& m) { return mapBits(m); });
            return why + (mapsUnder ? " (drawn here per vertex, without the maps)" : "");
        }
        return {};
    };
    std::string out = refusal(state.scene);
    if (state.split.on) {
        Scene right = state.scene;
        right.shading = state.split.right;
        if (const std::string r = refusal(right); !r.empty() && r != out) {
            out += (out.empty() ? "" : "; ") + std::string("the split's right half: ") + r;
        }
    }
    return out.empty() ? out : "render refuses this scene: " + out;
}

}  // namespace phonglab
