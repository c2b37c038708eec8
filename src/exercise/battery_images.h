// The learner's program drawn on an exercise's battery: the images `phonglab check` and the
// lab's Exercise section hold to the reference.
#pragma once

#include <vector>

#include "exercise/battery.h"
#include "image/image.h"
#include "render/learner_program.h"
#include "render/scene_renderer.h"

namespace phonglab {

// Needs a current GL context; one image per battery scene, in its order.
std::vector<Image> drawBattery(SceneRenderer& renderer, const LearnerProgram& program,
                               const std::vector<BatteryScene>& battery);

}  // namespace phonglab
