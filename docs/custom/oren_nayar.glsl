// Oren-Nayar diffuse (the qualitative model of Oren and Nayar, 1994) in place of Lambert's, for
// rough surfaces such as clay, with the chapter's specular term kept.
//   phonglab render --custom docs/custom/oren_nayar.glsl --mesh sphere -o clay.png
const float ROUGHNESS = 0.8;  // sigma, the slopes' standard deviation in radians; 0 is Lambert

vec3 customLight(LightSource light, Material m, vec3 fragPos, vec3 normal, vec3 viewPos,
                 ShadingRules rules) {
    LightTerms t = lightTerms(light, m, fragPos, normal, viewPos, rules);
    float s2 = ROUGHNESS * ROUGHNESS;
    float a = 1.0 - 0.5 * s2 / (s2 + 0.33);
    float b = 0.45 * s2 / (s2 + 0.09);
    float cosI = clamp(dot(t.N, t.L), 0.0, 1.0);
    float cosR = clamp(dot(t.N, t.V), 0.0, 1.0);
    float thetaI = acos(cosI);
    float thetaR = acos(cosR);
    float alpha = max(thetaI, thetaR);
    float beta = min(thetaI, thetaR);
    // The cosine of the azimuth between L and V around N (0 when either is along N).
    vec3 li = t.L - t.N * cosI;
    vec3 vr = t.V - t.N * cosR;
    float lenProduct = length(li) * length(vr);
    float cosPhi = lenProduct > 1e-6 ? dot(li, vr) / lenProduct : 0.0;
    float orenNayar = cosI * (a + b * max(cosPhi, 0.0) * sin(alpha) * tan(beta));
    return (t.ambientFactor + m.diffuse * orenNayar * t.spotIntensity + t.specularFactor) *
           (t.attenuation * light.color);
}
