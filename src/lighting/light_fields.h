// A light's members that the scene stores as the equations read them, one row each.
#pragma once

// Each row makes, where it is expanded:
// - the member of the scene's Light (scene/scene.h) and of the equations' LightSource
//   (lighting/light_terms.h), of the same type and default;
// - its kLightFields row, so its GLSL struct member (LIGHT_FIELDS) and its std140 place in the
//   frame block's lights[] (render/uniform_blocks);
// - its schema row (scene/scene_schema.cpp: its key is the member's name), so its JSON key, its
//   flag, its limits, its help, its panel widget and the kinds of light that have it;
// - its copy from the scene into the lighting frame (scene/lighting_frame.cpp).
// So a new light key of this kind is its row here and its math (lighting/light_terms.cpp and
// shaders/lighting.glsl). The members the frame converts (the position and direction into the
// lighting space, the cutoff's degrees into cosines, the terms' own colours' fallback) are
// written out beside these in Light and LightSource.
//
// X(name, FieldType, default, flag, ValueType, lo, hi, Widget, panelLo, panelHi, kinds, help,
//   checked)
//   default: a parenthesised initializer of the member's type;
//   flag: the command-line flag, "" for none; lo, hi: the schema's limits (scene_schema's
//   constants); panelLo, panelHi: a slider's range (0, 0: the limits); kinds: which kinds of
//   light have it (a mask: scene_schema's kPositioned, ...); checked: how the schema checks it
//   beyond its limits (scene_schema's `plain`, `nonZero`: all-zero is refused, `openLow`: the
//   low limit itself is refused).
#define PHONGLAB_LIGHT_FIELDS(X)                                                               \
    X(color, Vec3, (1.0f, 1.0f, 1.0f), "--light-color", Color, 0, kMaxLightColor, Color, 0, 0, \
      kAllLightKinds, "colour", plain)                                                         \
    X(attenuation, Vec3, (1.0f, 0.0f, 0.0f), "", Vec3, 0, kMaxAttenuation, Drag, 0, 0,         \
      kPositioned, "constant, linear, quadratic: the factor is 1 / (c + l d + q d^2)", nonZero)
