// LabApp: the interactive lab. Its main loop reads top to bottom: poll, update, draw, present.
#pragma once

#include <memory>
#include <string>

#include "render/render_path.h"
#include "scene/scene.h"

namespace phonglab {

struct LabOptions {
    Scene scene;  // the starting scene, from the same flags as `render`
    bool hidePanel = false;
    bool animate = false;  // start the light on its path, playing
    bool msaa = false;     // a 4-sample window; MSAA can then be switched live
    bool vsync = true;
    bool panelCache = true;  // false: the panel's triangles drawn every frame (for comparing)
    // false: the whole window swapped every frame, the panel's picture copied in (for
    // comparing); true: with a software renderer, the view alone shown while the panel stands
    bool partialPresent = true;
    int frames = 0;  // > 0: run this many frames with vsync off, print timings, exit
    RenderPath path = RenderPath::Instanced;
    // Live shaders: the folder the shaders are read from and watched (a copy made by `phonglab
    // shaders --export`); empty: PHONGLAB_SHADER_DIR or the built-in ones, not watched.
    std::string shaderDir;
    std::string custom;  // --custom FILE.glsl, watched too; empty when not given
    int exercise = -1;   // --exercise: the learner's program checked against it (exerciseRows())
};

// Opens the window, runs until Esc or close, returns the exit status. Throws std::runtime_error
// if the window cannot be made (no display).
int runLab(const LabOptions& options);

}  // namespace phonglab
