// Toon shading for phonglab's custom lighting model: two bands of diffuse light and a hard-edged
// highlight, from the chapter's own terms.
//   phonglab render --custom docs/custom/toon.glsl -o toon.png
vec3 customLight(LightSource light, Material m, vec3 fragPos, vec3 normal, vec3 viewPos,
                 ShadingRules rules) {
    LightTerms t = lightTerms(light, m, fragPos, normal, viewPos, rules);
    // Lit, half lit or in shadow, by the angle to the light.
    float band = t.NdotL > 0.5 ? 1.0 : (t.NdotL > 0.0 ? 0.5 : 0.0);
    // The highlight on or off where the chapter's specular term is strong.
    float highlight = t.specularFactor > 0.25 * m.specular ? m.specular : 0.0;
    return (m.ambient + m.diffuse * band * t.spotIntensity + highlight) *
           (t.attenuation * light.color);
}
