// The GL reference table: scenes every GL image is checked against the CPU reference with, on
// desktop GL, on an OpenGL ES 3.0 context and in the web page (tests/web).
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace phonglab::test {

struct SceneCase {
    std::string name;
    std::function<void(Scene&)> setup;
};

// Test names and failure messages show the case's name, not its bytes.
inline void PrintTo(const SceneCase& c, std::ostream* os) {
    *os << c.name;
}

// The table, each case on 320x240 with the view the cases were made for.
const std::vector<SceneCase>& referenceCases();
Scene makeScene(const SceneCase& c);
// The case called `name`; throws std::invalid_argument for none.
Scene sceneNamed(const std::string& name);

}  // namespace phonglab::test
