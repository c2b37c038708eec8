// The page's inspect tool: the left button on the canvas, the picked point, its ledger and arrows.
#include "web/web_lab.h"

namespace phonglab::web {

namespace {

// A ledger's figures by name, in the order the page lists them: the lab panel's (its keys kept
// in order, not sorted).
nlohmann::ordered_json ledgerJson(const PixelLedger& p) {
    nlohmann::ordered_json out = {{"position", vec(p.position)},
                                  {"normal (interpolated)", vec(p.normalInterpolated)},
                                  {"N", vec(p.normal)},
                                  {"colour", vec(p.colorUnclamped)}};
    nlohmann::ordered_json lights = nlohmann::ordered_json::array();
    for (const LightLedger& l : p.lights) {
        nlohmann::ordered_json light = nlohmann::ordered_json::object();
        for (const std::string_view label : kLightLedgerShownOrder) {
            for (const LightLedgerField& f : kLightLedgerFields) {
                if (f.label != label) continue;
                light[std::string(f.label)] = f.vector != nullptr
                                                  ? nlohmann::ordered_json(vec(l.*f.vector))
                                                  : nlohmann::ordered_json(l.*f.scalar);
            }
        }
        lights.push_back(light);
    }
    out["lights"] = lights;
    if (p.maps) {
        out["maps"] = {{"uv", {p.maps->uv.x, p.maps->uv.y}},
                       {"level of detail", p.maps->levelOfDetail},
                       {"diffuse texel", vec(p.maps->texels.diffuse)},
                       {"specular texel", vec(p.maps->texels.specular)},
                       {"emission texel", vec(p.maps->texels.emission)}};
    }
    return out;
}

}  // namespace

}  // namespace phonglab::web

using namespace phonglab;
using namespace phonglab::web;

extern "C" {

// The inspect tool's click (below).
EMSCRIPTEN_KEEPALIVE int pl_pick(int x, int y);

// The left button on the canvas, as the desktop lab's window reads it (lab/view_pointer.h):
// `action` 0 pressed, 1 moved (the button down), 2 released, at (x, y) of the view's pixels.
// Returns 1 when a release was the inspect tool's click and picked a point, 2 when it picked
// nothing, else 0.
EMSCRIPTEN_KEEPALIVE int pl_pointer(int action, double x, double y) {
    const Touch touch;
    WebLab& l = lab();
    const ViewPoint at{x, y};
    if (action == 0) {
        l.pointer.press(l.state, at);
    } else if (action == 1) {
        l.pointer.move(l.state, at);
    } else if (const auto click = l.pointer.release(l.state, at)) {
        if (!l.state.inspectTool) return 0;
        return pl_pick(static_cast<int>(click->x), static_cast<int>(click->y)) == 1 ? 1 : 2;
    }
    return 0;
}

EMSCRIPTEN_KEEPALIVE int pl_pick(int x, int y) {
    const Touch touch;
    WebLab& l = lab();
    try {
        if (const auto p = pickObjectPoint(l.state.scene, x, y)) {
            l.state.inspect = InspectedPoint{p->object, p->local};
            return 1;
        }
    } catch (const std::exception& e) {
        l.drawError = e.what();
    }
    return 0;
}

// The inspected point's pixel ledger now, as the desktop lab's panel shows it: {x, y, cpu, gl,
// max_difference} in world space, the CPU reference's and the GL shader's figures side by side;
// {} when nothing is inspected or the point is out of view. Its arrows are drawn from then on.
EMSCRIPTEN_KEEPALIVE const char* pl_inspect() {
    // No Touch: the ledger changes nothing the status says, and the page asks for it twice a
    // second while a point is inspected.
    WebLab& l = lab();
    l.overlays = {};
    l.arrows.clear();
    const Inspection found = inspectPoint(l.state, builtInMesh, glLedger());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const std::string error = !found.referenceError.empty() ? found.referenceError : found.glError;
    if (!error.empty()) return give(jsonText(nlohmann::json{{"error", error}}));
    if (!found.report) return give("{}");
    const InspectReport& r = *found.report;
    l.overlays.onTop = inspectArrows(r.cpu);
    l.arrows = labelledArrows(r.cpu);
    return give(jsonText(nlohmann::ordered_json{{"x", r.x},
                                                {"y", r.y},
                                                {"cpu", ledgerJson(r.cpu)},
                                                {"gl", ledgerJson(r.gpu)},
                                                {"max_difference", r.maxDifference}}));
}

// The inspected point's arrows on the canvas now, as the desktop lab draws them over its view
// (3 pixels wide, each letter just past its tip, in its colour): [{label, from, tip, at,
// colour}], the canvas's pixels from the top-left; [] when nothing is inspected.
EMSCRIPTEN_KEEPALIVE const char* pl_arrows() {
    const WebLab& l = lab();
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const ScreenArrow& a : screenArrows(l.state.scene, l.arrows)) {
        const glm::vec3 c = vectorColour(a.vector) * 255.0f;
        char colour[8];
        std::snprintf(colour, sizeof colour, "#%02x%02x%02x", static_cast<int>(std::lround(c.x)),
                      static_cast<int>(std::lround(c.y)), static_cast<int>(std::lround(c.z)));
        out.push_back(
            {{"label", std::string(1, kVectorColours[static_cast<std::size_t>(a.vector)].label)},
             {"from", {a.from.x, a.from.y}},
             {"tip", {a.tip.x, a.tip.y}},
             {"at", {a.label.x, a.label.y}},
             {"colour", colour}});
    }
    return give(jsonText(out));
}

}  // extern "C"
