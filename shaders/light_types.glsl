// The types and constants every program shares: the light kinds, the mistakes, the term views,
// the material, a light and the shading rules. src/lighting/light_terms.h mirrors the structs,
// src/render/uniform_blocks.h their std140 layout. Apart from lighting.glsl, so that the light
// cubes and the lines, which need only these for the frame block, are not rebuilt when a live
// edit changes the lighting functions.

const int LIGHT_POINT = 0;
const int LIGHT_DIRECTIONAL = 1;
const int LIGHT_SPOT = 2;

// Mistake in src/lighting/mistake.h, in its order.
const int MISTAKE_NONE = 0;
const int MISTAKE_NO_NORMAL_MATRIX = 1;
const int MISTAKE_REVERSED_LIGHT = 2;
const int MISTAKE_MIXED_SPACES = 3;
const int MISTAKE_NO_CLAMP = 4;
const int MISTAKE_UNNORMALIZED = 5;
const int MISTAKE_REFLECT_SIGN = 6;
const int MISTAKE_VIEW_REVERSED = 7;
const int MISTAKE_VIEW_POS_ORIGIN = 8;

// TermView in src/lighting/term_view.h, in its order.
const int VIEW_LIT = 0;
const int VIEW_AMBIENT = 1;
const int VIEW_DIFFUSE = 2;
const int VIEW_SPECULAR = 3;
const int VIEW_N_DOT_L = 4;
const int VIEW_SPEC_BASE = 5;
const int VIEW_NORMALS = 6;
const int VIEW_CLIP = 7;

// The chapter's surface parameters (std140: 32 bytes).
struct Material {
    vec3 color;
    float ambient;
    float diffuse;
    float specular;
    float shininess;
};

// One light in the lighting space, cutoffs as cosines (std140: 80 bytes).
struct LightSource {
    int kind;
    float cosInner;
    float cosOuter;
    vec3 position;
    vec3 direction;
    vec3 color;
    vec3 attenuation;  // constant, linear, quadratic
};

struct ShadingRules {
    bool blinn;
    // Off restores the chapter's formula, which lets highlights leak onto faces turned away
    // from the light (N.L <= 0 while R.V > 0).
    bool specularGuard;
    // The equation-level mistakes change lightTerms; the others the frame's inputs.
    int mistake;
};
