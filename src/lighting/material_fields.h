// A material's numbers that the scene stores as the equations read them, one row each.
#pragma once

// Each row makes, where it is expanded:
// - the member of the scene's MaterialSpec (scene/material_spec.h) and of the equations'
//   Material (lighting/light_terms.h), of the same type and default;
// - its kMaterialFields row, so its GLSL struct member (MATERIAL_FIELDS) and its std140 place in
//   the material block (render/uniform_blocks);
// - its schema row (scene/scene_schema.cpp: its key is the member's name): its JSON key, flag,
//   limits, help and panel widget;
// - its copy into the resolved Material and its place in MaterialSpec's == (scene/material_spec).
// So a new material number is its row here and its math (lighting/light_terms.cpp and
// shaders/lighting.glsl). The terms that are a strength or a colour of their own (ambient,
// diffuse, specular) and the object colour are resolved, and written out in both structs.
//
// X(name, FieldType, default, flag, ValueType, lo, hi, Widget, panelLo, panelHi, help, checked)
//   as a row of lighting/light_fields.h, without the kinds.
#define PHONGLAB_MATERIAL_FIELDS(X)                                                        \
    X(shininess, Float, (32.0f), "--shininess", Number, 0, kMaxShininess, LogSlider, 1.0f, \
      1024.0f, "specular exponent", openLow)
