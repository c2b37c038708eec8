#version 330 core
// The lit object's fragment stage: the chapter's default.frag, summed over the lights.
// Variant defines (set by the renderer): EVALUATE_VERTEX, TERM_VIEW, MISTAKE, ENCODE_SRGB,
// MATERIAL_TERM_COLOURS, MAPS (the lighting maps, maps.glsl); LEDGER (the pixel ledger's figures); TERM_OUTPUT and TERM_LIGHT write one
// term of one light instead of the colour (a float target's test and debug view).
#include "light_sums.glsl"
#include "output.glsl"
#include "maps.glsl"

in vec3 vFragPos;
in vec3 vNormal;
in vec3 vLightingColor;
flat in Material vMaterial;
#if TEX_COORDS
in vec2 vTexCoords;
flat in vec3 vTint;
#endif
#ifdef WIREFRAME
#include "edges.glsl"
in vec3 vBarycentric;
#endif

#if defined(LEDGER)
// The pixel ledger: every figure of one pass, unclamped, in eight float attachments.
layout(location = 0) out vec4 ledger0;
layout(location = 1) out vec4 ledger1;
layout(location = 2) out vec4 ledger2;
layout(location = 3) out vec4 ledger3;
layout(location = 4) out vec4 ledger4;
layout(location = 5) out vec4 ledger5;
layout(location = 6) out vec4 ledger6;
layout(location = 7) out vec4 ledger7;
#else
out vec4 FragColor;
#endif

// The lights' sums, and what the maps add to them: the emission and the uv.
ViewSums mappedViewSums(Material material, vec3 fragPos, vec3 normal, MapTexels texels, vec2 uv,
                        vec3 tint) {
    ViewSums sums = lightsViewSums(material, fragPos, normal);
    sums.emission = texels.emission * tint;
    sums.uv = uv;
    return sums;
}

void main() {
#ifdef WIREFRAME
    if (!ON_TRIANGLE_EDGE(vBarycentric)) discard;
#endif
#if TEX_COORDS
    // The maps first, in uniform control flow (their level of detail needs the quad).
    MapTexels texels = sampleMaps(vTexCoords);
    vec2 uv = vTexCoords;
    vec3 tint = vTint;
#else
    MapTexels texels = MapTexels(vec3(0.0), vec3(0.0), vec3(0.0));
    vec2 uv = vec2(0.0);
    vec3 tint = vec3(1.0);
#endif
    Material material = withMapTexels(vMaterial, texels, tint);
#if defined(LEDGER)
    // The figures src/render/gpu_ledger.cpp reads back, in its order.
    if (frame.ledgerPage == 0) {
        ViewSums sums = mappedViewSums(material, vFragPos, vNormal, texels, uv, tint);
        LightTerms t = lightTerms(lightAt(0), material, vFragPos, vNormal,
                                  frame.viewPos, shadingRules());
        ledger0 = vec4(vFragPos, 1.0);
        ledger1 = vec4(vNormal, 0.0);
        ledger2 = vec4(t.N, 0.0);
        ledger3 = vec4(t.V, 0.0);
        ledger4 = vec4(litColor(sums, material), 0.0);
        // The maps' figures (zero without maps): the uv and the texels as sampled.
        ledger5 = vec4(uv, texels.emission.xy);
        ledger6 = vec4(texels.diffuse, texels.emission.z);
        ledger7 = vec4(texels.specular, 0.0);
    } else {
        int i = frame.ledgerPage - 1;
        LightSource light = lightAt(i);
        LightTerms t = lightTerms(light, material, vFragPos, vNormal,
                                  frame.viewPos, shadingRules());
        ledger0 = vec4(t.L, 0.0);
        ledger1 = vec4(t.R, 0.0);
        ledger2 = vec4(t.H, 0.0);
        ledger3 = vec4(t.distance, t.attenuation, t.spotIntensity, t.NdotL);
        ledger4 = vec4(t.RdotV, t.NdotH, 0.0, 0.0);
        ledger5 = vec4(t.ambient * material.ambientColor, 0.0);
        ledger6 = vec4(t.diffuse * material.diffuseColor, 0.0);
        ledger7 = vec4(t.specular * material.specularColor, 0.0);
    }
#elif defined(TERM_OUTPUT)
    LightSource light = lightAt(TERM_LIGHT);
    LightTerms t = lightTerms(light, material, vFragPos, vNormal, frame.viewPos,
                              shadingRules());
    FragColor = vec4(termValue(t, light.color, lightTermColours[TERM_LIGHT], TERM_OUTPUT), 1.0);
#elif defined(EVALUATE_VERTEX)
    // The light was computed per vertex; only the interpolated result arrives here.
    FragColor = vec4(encodeOutput(colorFromVertexLighting(material, vLightingColor)), 1.0);
#else
    ViewSums sums = mappedViewSums(material, vFragPos, vNormal, texels, uv, tint);
    FragColor =
        vec4(encodeOutput(viewColor(TERM_VIEW, sums, material, frame.normalToWorld)), 1.0);
#endif
}
