// `--param NAME=VALUES` of `sweep` and `animate`: a scene flag and the values it takes, as a list
// or a range (a sweep's axis), or as the two ends of a ramp over an animation.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_flags.h"

namespace phonglab {

// One axis of a contact sheet: the flag and its values, as the flag's own text.
struct ParamAxis {
    std::string name;                 // the flag without its dashes: "shininess"
    std::string flag;                 // "--shininess"
    std::vector<std::string> values;  // "2", "4", ... (each one the flag accepts)
};

// The most values one axis may have (a sheet is at most this squared cells).
inline constexpr std::size_t kMaxAxisValues = 64;

// NAME=V1,V2,... or NAME=A:B:STEP (numbers: A, A+STEP, ... up to B), or NAME=all for a flag
// that takes a name (every name, in its list's order). A value that has commas of
// its own (X,Y,Z, a light) is listed with ';' between values instead. Every value is checked by
// applying it to `base`; throws UsageError naming --param, the text and what is accepted.
ParamAxis parseParamAxis(const std::string& text, const Scene& base);

// A parameter that moves over an animation: its flag's value goes from `from` to `to`, component
// by component (a number, or a vector of numbers such as a colour or a position).
struct ParamRamp {
    std::string name;
    std::string flag;
    std::vector<double> from;
    std::vector<double> to;
    // The flag's text at `t` in [0, 1] (0: from, 1: to).
    std::string textAt(double t) const;
};

// NAME=A:B; both ends are checked against `base` as values of the flag. Throws UsageError.
ParamRamp parseParamRamp(const std::string& text, const Scene& base);

// `base` with the flag set to `value`; throws UsageError naming --param when it is refused.
Scene withParam(const Scene& base, const std::string& flag, const std::string& value);

}  // namespace phonglab
