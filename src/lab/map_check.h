// The lab's check of the maps the panel asks for, the same on both faces.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "lab/lab_state.h"

namespace phonglab {

// Why material `material`'s map in slot `slot` cannot be read from `source` ("material 0's
// specular map PATH: reason"), or "" when it can (it is read now, and kept).
std::string mapProblem(std::size_t material, std::size_t slot, const std::string& source);

// The maps the panel asked for, read now: one that cannot be read (no such file, not an image,
// not opened on the page) is not drawn, its slot keeps its last good source, and
// state.mapError says why until the next change of the maps.
class MapCheck {
  public:
    void check(LabState& state);
    // The maps of `scene` taken as good (a scene opened whole, already read).
    void accept(const Scene& scene);

  private:
    std::vector<std::array<std::string, 3>> good_;
};

}  // namespace phonglab
