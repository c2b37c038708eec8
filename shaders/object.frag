#version 330 core
// The lit object's fragment stage: the chapter's default.frag, summed over the lights.
// Variant defines (set by the renderer): EVALUATE_VERTEX, TERM_VIEW, MISTAKE; TERM_OUTPUT and TERM_LIGHT write one
// term of one light instead of the colour (a float target's test and debug view).
#include "lighting.glsl"
#include "blocks.glsl"

in VertexData {
    vec3 fragPos;
    vec3 normal;
    vec3 lightingColor;
} fsIn;

out vec4 FragColor;

void main() {
#if defined(TERM_OUTPUT)
    LightSource light = lightAt(TERM_LIGHT);
    LightTerms t = lightTerms(light, object.material, fsIn.fragPos, fsIn.normal, frame.viewPos,
                              shadingRules());
    FragColor = vec4(termValue(t, light.color, TERM_OUTPUT), 1.0);
#elif defined(EVALUATE_VERTEX)
    // The light was computed per vertex; only the interpolated result arrives here.
    FragColor = vec4(colorFromVertexLighting(fsIn.lightingColor), 1.0);
#else
    ViewSums sums = lightsViewSums(fsIn.fragPos, fsIn.normal);
    FragColor = vec4(viewColor(TERM_VIEW, sums, object.material.color, frame.normalToWorld), 1.0);
#endif
}
