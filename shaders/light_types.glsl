// The types and constants every program shares: the light kinds, the mistakes, the term views,
// the material, a light and the shading rules. src/lighting/light_terms.h mirrors the structs,
// src/render/uniform_blocks.h their std140 layout. Apart from lighting.glsl, so that the light
// cubes and the lines, which need only these for the frame block, are not rebuilt when a live
// edit changes the lighting functions.

// LIGHT_POINT ..., MISTAKE_NONE ... and VIEW_LIT ...: defined by the renderer from the C++
// tables (kLightKindNames, kMistakes, kTermViews; src/render/shader_constants.h), each the
// row's place in its table.

// The chapter's surface parameters: colour, then the strengths and the shininess of exercise 2.
// Its members come from the C++ table kMaterialFields (src/lighting/light_terms.h), which the
// renderer gives every stage as MATERIAL_FIELDS; the material block's std140 layout is made from
// the same table (src/render/uniform_blocks.h).
struct Material {
    MATERIAL_FIELDS
};

// One light in the lighting space, cutoffs as cosines: kind, cosInner, cosOuter, position,
// direction, color, attenuation (constant, linear, quadratic), and each term's colour (ambient,
// diffuse, specular: the light's one colour unless the scene gives it its own). Its members
// come from the C++ table kLightFields (src/lighting/light_terms.h), given to every stage as
// LIGHT_FIELDS, as the material's; the frame block's layout of it is made from the same table.
struct LightSource {
    LIGHT_FIELDS
};

struct ShadingRules {
    bool blinn;
    // Off restores the chapter's formula, which lets highlights leak onto faces turned away
    // from the light (N.L <= 0 while R.V > 0).
    bool specularGuard;
    // The equation-level mistakes change lightTerms; the others the frame's inputs.
    int mistake;
};
