// Each exercise's starter shaders (exercises/, embedded): what `phonglab exercise start` writes
// and the web page's editors start from.
#pragma once

#include <string_view>

#include "reference/exercise_check.h"

namespace phonglab {

struct ExerciseStarter {
    std::string_view vertex;  // the texts
    std::string_view fragment;
};
ExerciseStarter exerciseStarter(Exercise e);

}  // namespace phonglab
