// The scene flags shared by `render`, `bench` and `lab`: declaration, validation, and the way back
// from a Scene to the command line that reproduces it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "scene/scene.h"

namespace phonglab {

// Limits of the scene flags; `--help` and the error messages quote these.
namespace limits {
inline constexpr int kMaxSide = 16384;
inline constexpr double kMaxCoordinate = 1.0e4;
inline constexpr double kMaxLightColor = 10.0;  // over-bright lights are allowed, to a point
inline constexpr double kMaxStrength = 10.0;
inline constexpr double kMaxShininess = 4096.0;
inline constexpr double kMinScale = 1.0e-3;
inline constexpr double kMaxScale = 1.0e3;
inline constexpr double kMaxTime = 1.0e7;  // seconds; beyond this float time loses the path
}  // namespace limits

// The text of each scene flag as given, keyed by flag name ("--size"); absent flags are absent.
struct SceneFlags {
    std::map<std::string, std::string> given;
    bool noLightCube = false;
};

// Declares the scene flags on app, storing what is given into flags.
void addSceneFlags(CLI::App& app, SceneFlags& flags);

// The seed's default scene with the given flags applied. Throws UsageError naming the first bad
// flag, its value and what is accepted.
Scene buildScene(const SceneFlags& flags);

// The scene that a list of scene flags ("--shading", "gouraud", ...) describes, as the command
// line would build it. Throws UsageError for bad values and CLI::ParseError for unknown flags.
Scene sceneFromArgs(const std::vector<std::string>& args);

// `phonglab render -o OUTPUT` followed by every flag whose value differs from the default,
// such that buildScene of those flags gives back `scene` exactly.
std::string renderCommandFor(const Scene& scene, const std::string& output);

}  // namespace phonglab
