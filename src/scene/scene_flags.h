// The scene on the command line: the flags made from the schema, applying them to a scene, and
// the way back from a scene to the command that reproduces it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/parameter.h"
#include "scene/scene.h"

namespace phonglab {

// One scene flag as the command line declares it.
struct SceneFlagInfo {
    std::string flag;         // "--ambient"
    std::string shape;        // "F", "X,Y,Z", "on|off"; empty for a flag that takes no value
    std::string help;         // with the range and the default
    bool repeatable = false;  // --light: every occurrence counts
    // The schema row behind the flag; null for --light, --shading and --no-light-cube, which
    // have their own syntax.
    const ParamSpec* spec = nullptr;
};
const std::vector<SceneFlagInfo>& sceneFlags();

// Every occurrence of each scene flag given, in the order given; a flag without a value has
// empty strings.
using GivenFlags = std::map<std::string, std::vector<std::string>>;

// `base` with the flags applied: --light (the lights are exactly those), then --shading (the
// shorthand), then each flag (the last occurrence wins, but every one is checked). Throws
// UsageError naming the flag, the value and what is accepted.
Scene applyFlags(Scene base, const GivenFlags& flags);

// The same without validateScene: each value checked on its own, not the scene as a whole.
Scene applyFlagValues(Scene base, const GivenFlags& flags);

// The value `flag` has in `scene` as its text ("0.5", "1,2,3", one per light for --light);
// empty for a flag without a value of its own (--shading, --no-light-cube), and for a light
// flag that light 0's kind does not have.
std::vector<std::string> flagValues(const Scene& scene, const std::string& flag);

// Checks what no single value can: camera and target, material indices, list sizes. Throws
// UsageError; `where` prefixes the message (a file name, or empty for the command line).
void validateScene(const Scene& scene, const std::string& where = {});

// A light from `kind:key=value:...` (the --light syntax); `index` is for the messages.
Light parseLightSpec(const std::string& text, std::size_t index);
std::string lightSpecText(const Light& light);

// The scene a list of arguments ("--shading", "gouraud", ...) describes on top of `base` (the
// default scene), for tests and tools. Throws UsageError, also for an unknown flag.
Scene sceneFromArgs(const std::vector<std::string>& args, const Scene& base = Scene{});

// The scene's flags, only those that differ from the default, such that applyFlags of them
// gives back `scene` exactly; nullopt when flags cannot say it (several objects or materials).
std::optional<std::vector<std::string>> flagsFor(const Scene& scene);
// `phonglab render -o OUTPUT` and flagsFor(scene), or nullopt.
std::optional<std::string> renderCommandFor(const Scene& scene, const std::string& output);

}  // namespace phonglab
