// The lab's clock and divider, shared by the desktop lab and the web page.
#include "app/lab_controller.h"

#include <algorithm>
#include <cmath>

namespace phonglab {

void advanceLightClock(LabState& state, double dt) {
    LightAnimationState& a = state.animation;
    if (a.playing) a.time = std::fmod(a.time + dt * a.speed, kLightPathPeriod);
    if (a.onPath) {
        state.scene.time = a.time;
    } else {
        state.scene.time.reset();
    }
}

int dividerColumn(const LabState& state) {
    const int w = state.scene.width;
    return std::clamp(static_cast<int>(std::lround(state.split.divider * static_cast<float>(w))), 1,
                      std::max(1, w - 1));
}

PixelRect splitRegion(const LabState& state) {
    const int d = dividerColumn(state);
    return {d, 0, state.scene.width - d, state.scene.height};
}

}  // namespace phonglab
