// The custom lighting model's function (--lighting-model custom, --shading custom). This is the
// built-in copy: the chapter's model, so that custom and phong give the same image. Replace it
// with --custom FILE.glsl; the interface is in docs/CUSTOM_LIGHTING.md.
//
// What `light` adds at a point, before the surface's colour multiplies it (with
// MATERIAL_TERM_COLOURS true, the colour: no colour multiplies it after). The inputs are
// lightTerms' own: the light (in the lighting space), the material, the point and its normal (as
// interpolated: not normalized), the camera's position and the shading rules.
vec3 customLight(LightSource light, Material m, vec3 fragPos, vec3 normal, vec3 viewPos,
                 ShadingRules rules) {
    LightTerms t = lightTerms(light, m, fragPos, normal, viewPos, rules);
    // With the Materials chapter's term colours in the scene, the function returns the colour
    // itself: each term times the material's colour for it.
    if (MATERIAL_TERM_COLOURS) {
        return t.ambient * m.ambientColor + t.diffuse * m.diffuseColor +
               t.specular * m.specularColor;
    }
    return lightContribution(t, light.color);
}
