// Each battery scene through renderImage with the learner's program.
#include "exercise/battery_images.h"

#include "render/render_image.h"

namespace phonglab {

std::vector<Image> drawBattery(SceneRenderer& renderer, const LearnerProgram& program,
                               const std::vector<BatteryScene>& battery) {
    std::vector<Image> out;
    out.reserve(battery.size());
    for (const BatteryScene& b : battery) {
        out.push_back(renderImage(renderer, b.scene, DrawDescription{}.withProgram(program)));
    }
    return out;
}

}  // namespace phonglab
