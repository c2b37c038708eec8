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

// One light in the lighting space, cutoffs as cosines (std140: 128 bytes). ambient, diffuse and
// specular are each term's colour: the light's one colour unless the scene gives it its own.
struct LightSource {
    int kind;
    float cosInner;
    float cosOuter;
    vec3 position;
    vec3 direction;
    vec3 color;
    vec3 attenuation;  // constant, linear, quadratic
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

struct ShadingRules {
    bool blinn;
    // Off restores the chapter's formula, which lets highlights leak onto faces turned away
    // from the light (N.L <= 0 while R.V > 0).
    bool specularGuard;
    // The equation-level mistakes change lightTerms; the others the frame's inputs.
    int mistake;
};
