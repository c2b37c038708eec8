// The scene flags shared by `render`, `bench` and `lab`, declared on CLI11 from the schema's
// flag list: a scene file first, then the flags on top.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/mesh_library.h"
#include "scene/scene.h"
#include "scene/scene_flags.h"

namespace phonglab {

struct SceneArgs {
    std::string sceneFile;  // --scene, empty when not given
    GivenFlags given;
};

// Declares --scene and every scene flag on app, storing what is given into args; the flags in
// `except` are left to the command (animate's --time is a range).
void addSceneFlags(CLI::App& app, SceneArgs& args, const std::vector<std::string>& except = {});

// The default scene, or the --scene file's, with the flags applied. Throws UsageError.
Scene buildScene(const SceneArgs& args);

// Makes every mesh the scene names now, so that a bad OBJ file is reported (exit 2) before any
// GL work; the reader's warnings go to stderr, one line each.
void loadMeshes(MeshLibrary& meshes, const Scene& scene);

}  // namespace phonglab
