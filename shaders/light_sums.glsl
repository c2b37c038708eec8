// What the lights do at a point, summed over the frame's lights: the object programs' lighting,
// from the terms of lighting.glsl (or customLight) and the lights of the frame block.
#include "lighting.glsl"
#include "blocks.glsl"

// Every material of the scene (std140; src/render/uniform_blocks.h lays it out from the same
// table as the struct). An object names its material by index and a tint, per instance or in
// the naive path's uniforms, so a material's parameters are nowhere else.
layout(std140) uniform MaterialBlock {
    Material materials[MAX_MATERIALS];
} materialBlock;

// Material `index`, its colours multiplied by a grid copy's tint (1 for other objects).
Material materialOf(float index, vec3 tint) {
    Material m = materialBlock.materials[int(index)];
    m.color *= tint;
    m.ambientColor *= tint;
    m.diffuseColor *= tint;
    m.specularColor *= tint;
    return m;
}

#ifdef LIGHT_COUNT
// The object programs are compiled per PipelineKey (src/render/pipeline_key.h): the rules, the
// light count and each light's kind and attenuation are constants here, so that the loop over
// the lights unrolls and each light keeps only the math of its kind. The values in the block
// are still the lights' own; the constants only say which of them cannot matter.
const int lightKinds[LIGHT_COUNT] = int[LIGHT_COUNT](LIGHT_KINDS);
const bool lightAttenuated[LIGHT_COUNT] = bool[LIGHT_COUNT](LIGHT_ATTENUATED);
const bool lightTermColours[LIGHT_COUNT] = bool[LIGHT_COUNT](LIGHT_TERM_COLOURS);

ShadingRules shadingRules() {
    return ShadingRules(SPECULAR_BLINN, SPECULAR_GUARD, MISTAKE);
}

// Light i of the block, with what the key fixes made constant.
LightSource lightAt(int i) {
    LightSource light = frame.lights[i];
    light.kind = lightKinds[i];
    if (!lightAttenuated[i]) light.attenuation = vec3(1.0, 0.0, 0.0);
    return light;
}

// customLight, the custom lighting model's function: the built-in copy of the chapter's, or the
// file given with --custom. The renderer leaves this include out of the other programs.
#ifdef CUSTOM_LIGHTING
#include "custom_light.glsl"
#endif
// What every light does at a point, summed (its `lit` is the sum of the lights'
// contributions, before the material colour; with CUSTOM_LIGHTING, the sum of customLight's).
ViewSums lightsViewSums(Material material, vec3 fragPos, vec3 normal) {
    ViewSums sums = emptyViewSums();
#ifdef CUSTOM_LIGHTING
    vec3 custom = vec3(0.0);
#endif
    // Light by light, written out (FOR_EACH_LIGHT, from the key): each index a constant.
#ifdef CUSTOM_LIGHTING
#define ADD_CUSTOM(light) custom += customLight(light, material, fragPos, normal, frame.viewPos, shadingRules());
#else
#define ADD_CUSTOM(light)
#endif
#define ADD_LIGHT(i) { LightSource light = lightAt(i); LightTerms t = lightTerms(light, material, fragPos, normal, frame.viewPos, shadingRules()); addToViewSums(sums, t, light.color, lightTermColours[i], i == 0, shadingRules()); ADD_CUSTOM(light) }
    FOR_EACH_LIGHT(ADD_LIGHT)
#undef ADD_LIGHT
#undef ADD_CUSTOM
#ifdef CUSTOM_LIGHTING
    // The term views still show the chapter's terms; the lit and clip views show yours.
    sums.lit = custom;
#endif
    return sums;
}

// Vertex evaluation: what a vertex passes on. The lit and clip views carry the lights' sum
// (the material colour multiplies it per fragment, as the chapter's Gouraud shader does); the
// other views their own colour, so each is interpolated as the colour is.
vec3 vertexLighting(Material material, vec3 fragPos, vec3 normal) {
    ViewSums sums = lightsViewSums(material, fragPos, normal);
    if (TERM_VIEW == VIEW_LIT || TERM_VIEW == VIEW_CLIP) {
        // The material's term colours multiply per term, so at the vertex.
        return MATERIAL_TERM_COLOURS ? litColor(sums, material) : sums.lit;
    }
    return viewColor(TERM_VIEW, sums, material, frame.normalToWorld);
}

// Per fragment, from what the vertices passed on.
vec3 colorFromVertexLighting(Material material, vec3 lighting) {
    vec3 lit = MATERIAL_TERM_COLOURS ? lighting : lighting * material.color;
    if (TERM_VIEW == VIEW_LIT) return lit;
    if (TERM_VIEW == VIEW_CLIP) return clipView(lit);
    return lighting;
}
#endif
