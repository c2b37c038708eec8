// Each exercise's starter shaders (exercises/, embedded) and the README beside them: what
// `phonglab exercise start` writes and the web page's editors start from.
#pragma once

#include <string>
#include <string_view>

#include "exercise/exercise.h"

namespace phonglab {

struct ExerciseStarter {
    std::string_view vertex;  // the texts
    std::string_view fragment;
};
// The row's starter files; throws std::logic_error for a file the build did not embed.
ExerciseStarter exerciseStarter(Exercise e);

// The README for the starters written as `vert` and `frag`: what to write (the row's task), the
// chapter's interface, and the commands that check and show it.
std::string starterReadme(Exercise e, const std::string& vert, const std::string& frag);

}  // namespace phonglab
