// An exercise's battery: the scenes its learner's program is drawn in and graded on.
#pragma once

#include <string>
#include <vector>

#include "exercise/exercise.h"
#include "scene/scene.h"

namespace phonglab {

// One scene of an exercise's battery: its flags say it (the `phonglab render` line of it).
struct BatteryScene {
    std::string name;
    std::vector<std::string> flags;  // scene flags, the exercise's shading included
    Scene scene;                     // sceneFromArgs(flags)
};
// At least 12 scenes (cube and sphere; rotations, non-uniform scales, translations;
// several cameras; lights in front, beside and behind faces, grazing) at 320x240, each of the eight
// mistakes visible in at least three of them (for the exercises that have the terms it breaks).
// The Materials exercises add a table material each, the Maps exercises the row's maps.
std::vector<BatteryScene> exerciseBattery(Exercise e);
// The exercise's own scene: its battery's first (the chapter's view, its maps, its lights), at
// the default size: where `lab --exercise NAME` starts without a scene of the learner's.
std::vector<std::string> exerciseSceneFlags(Exercise e);

}  // namespace phonglab
