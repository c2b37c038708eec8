// The lighting terms in GLSL; src/lighting/light_terms.cpp mirrors every struct and function
// here (and in light_types.glsl) name for name.

#include "light_types.glsl"

struct LightTerms {
    vec3 N;
    vec3 L;
    vec3 V;
    vec3 R;
    vec3 H;
    float NdotL;
    float RdotV;
    float NdotH;
    float distance;
    float attenuation;
    float spotIntensity;
    float ambientAttenuation;
    float ambientFactor;
    float diffuseFactor;
    float specularFactor;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};

vec3 reflectVector(vec3 incident, vec3 normal) {
    return reflect(incident, normal);
}

float attenuationFactor(vec3 attenuation, float distance) {
    // No falloff is 1 exactly, as the formula gives it; said first, so that a light with none
    // as a constant (lightAt's) folds the distance away (0 * d is not 0 to a compiler).
    if (attenuation == vec3(1.0, 0.0, 0.0)) return 1.0;
    return 1.0 / (attenuation.x + attenuation.y * distance + attenuation.z * (distance * distance));
}

float spotIntensity(LightSource light, vec3 toLight) {
    float theta = dot(toLight, normalize(-light.direction));
    // A hard edge (the two cut-offs the same): lit inside, as the chapter's theta > cutOff.
    if (light.cosInner == light.cosOuter) return theta > light.cosOuter ? 1.0 : 0.0;
    return clamp((theta - light.cosOuter) / (light.cosInner - light.cosOuter), 0.0, 1.0);
}

float specularPower(float cosine, float shininess) {
    return pow(max(cosine, 0.0), shininess);
}

LightTerms lightTerms(LightSource light, Material m, vec3 fragPos, vec3 normal, vec3 viewPos,
                      ShadingRules rules) {
    LightTerms t;
    int mistake = rules.mistake;
    bool normalized = mistake != MISTAKE_UNNORMALIZED;
    t.N = normalized ? normalize(normal) : normal;
    t.V = normalize(mistake == MISTAKE_VIEW_REVERSED ? fragPos - viewPos : viewPos - fragPos);
    float toward = mistake == MISTAKE_REVERSED_LIGHT ? -1.0 : 1.0;
    if (light.kind == LIGHT_DIRECTIONAL) {
        vec3 toLight = toward * -light.direction;
        t.L = normalized ? normalize(toLight) : toLight;
        t.distance = 0.0;
        t.attenuation = 1.0;
    } else {
        vec3 toLight = toward * (light.position - fragPos);
        t.L = normalized ? normalize(toLight) : toLight;
        t.distance = length(light.position - fragPos);
        t.attenuation = attenuationFactor(light.attenuation, t.distance);
    }
    t.spotIntensity = light.kind == LIGHT_SPOT ? spotIntensity(light, t.L) : 1.0;
    t.R = reflectVector(mistake == MISTAKE_REFLECT_SIGN ? t.L : -t.L, t.N);
    t.H = normalize(t.L + t.V);
    t.NdotL = dot(t.N, t.L);
    t.RdotV = dot(t.R, t.V);
    t.NdotH = dot(t.N, t.H);

    bool guarded = rules.specularGuard && t.NdotL <= 0.0;
    float base = rules.blinn ? t.NdotH : t.RdotV;
    // The factors leave the attenuation out: it scales the light's colour instead. Each strength
    // multiplies last and the ambient one is the bare strength, so that with one unattenuated
    // light every expression has the chapter's shape and rounds (fused or not) exactly as it.
    t.ambientFactor = m.ambient;
    float lambert = mistake == MISTAKE_NO_CLAMP ? t.NdotL : max(t.NdotL, 0.0);
    t.diffuseFactor = m.diffuse * (lambert * t.spotIntensity);
    t.specularFactor =
        guarded ? 0.0 : m.specular * (specularPower(base, m.shininess) * t.spotIntensity);
    // Each term's light: its own colour (the light's one colour unless the scene gives the term
    // one) times the attenuation.
    t.ambientAttenuation = light.ambientFalloff == AMBIENT_FALLOFF_NONE ? 1.0
                           : light.ambientFalloff == AMBIENT_FALLOFF_ATTENUATED_AND_CONE
                               ? t.attenuation * t.spotIntensity
                               : t.attenuation;
    t.ambient = t.ambientFactor * (t.ambientAttenuation * light.ambient);
    t.diffuse = t.diffuseFactor * (t.attenuation * light.diffuse);
    t.specular = t.specularFactor * (t.attenuation * light.specular);
    return t;
}

// (ambient + diffuse + specular) * attenuation * lightColor: what the light adds.
vec3 lightContribution(LightTerms t, vec3 lightColor) {
    // The ambient dimmed otherwise than the others (a spot's, 5.3's or Multiple lights'): its
    // own product; else one sum, as the chapter writes it.
    if (t.ambientAttenuation != t.attenuation)
        return t.ambientFactor * (t.ambientAttenuation * lightColor) +
               (t.diffuseFactor + t.specularFactor) * (t.attenuation * lightColor);
    return (t.ambientFactor + t.diffuseFactor + t.specularFactor) * (t.attenuation * lightColor);
}

// The terms by number, in the order of Term in light_terms.h; the contribution as addToViewSums
// sums it.
vec3 termValue(LightTerms t, vec3 lightColor, bool termColours, int term) {
    if (term == 0) return t.N;
    if (term == 1) return t.L;
    if (term == 2) return t.V;
    if (term == 3) return t.R;
    if (term == 4) return t.H;
    if (term == 5) return vec3(t.NdotL, 0.0, 0.0);
    if (term == 6) return vec3(t.RdotV, 0.0, 0.0);
    if (term == 7) return vec3(t.NdotH, 0.0, 0.0);
    if (term == 8) return vec3(t.distance, 0.0, 0.0);
    if (term == 9) return vec3(t.attenuation, 0.0, 0.0);
    if (term == 10) return vec3(t.spotIntensity, 0.0, 0.0);
    if (term == 11) return t.ambient;
    if (term == 12) return t.diffuse;
    if (term == 13) return t.specular;
    return termColours ? t.ambient + t.diffuse + t.specular : lightContribution(t, lightColor);
}

// What the lights did at one point, summed, plus light 0's scalars (ViewSums in term_view.h).
struct ViewSums {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    vec3 lit;
    float nDotL0;
    float specBase0;
    vec3 N;
    vec3 emission;  // the emission map's texel: added once to the lit colour, not per light
    vec2 uv;        // the texture coordinates (the uv view)
};

ViewSums emptyViewSums() {
    return ViewSums(vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), 0.0, 0.0, vec3(0.0), vec3(0.0),
                    vec2(0.0));
}

void addToViewSums(inout ViewSums sums, LightTerms t, vec3 lightColor, bool termColours,
                   bool first, ShadingRules rules) {
    sums.ambient += t.ambient;
    sums.diffuse += t.diffuse;
    sums.specular += t.specular;
    // With a term of its own colour, the light adds its three terms; else, exactly as the
    // chapter sums them, their factors times the one colour.
    sums.lit += termColours ? t.ambient + t.diffuse + t.specular : lightContribution(t, lightColor);
    if (first) {
        sums.nDotL0 = t.NdotL;
        sums.specBase0 = rules.blinn ? t.NdotH : t.RdotV;
        sums.N = t.N;
    }
}

vec3 clipView(vec3 lit) {
    return any(greaterThan(lit, vec3(1.0))) ? vec3(1.0, 0.0, 1.0) : lit;
}

// The lit colour (term_view.h's litColor): the lights' sum times the object colour, or with
// MATERIAL_TERM_COLOURS each term's sum times its own colour. A custom lighting function returns
// its sum with the material's colours in when the scene has term colours (custom_light.glsl).
vec3 litColor(ViewSums sums, Material m) {
#ifdef CUSTOM_LIGHTING
    return MATERIAL_TERM_COLOURS ? sums.lit + sums.emission : sums.lit * m.color;
#else
    if (!MATERIAL_TERM_COLOURS) return sums.lit * m.color;
    return sums.ambient * m.ambientColor + sums.diffuse * m.diffuseColor +
           sums.specular * m.specularColor + sums.emission;
#endif
}

vec3 viewColor(int view, ViewSums sums, Material m, mat3 normalToWorld) {
    if (view == VIEW_LIT) return litColor(sums, m);
    if (view == VIEW_AMBIENT) return sums.ambient * m.ambientColor;
    if (view == VIEW_DIFFUSE) return sums.diffuse * m.diffuseColor;
    if (view == VIEW_SPECULAR) return sums.specular * m.specularColor;
    if (view == VIEW_N_DOT_L) return vec3(max(sums.nDotL0, 0.0));
    if (view == VIEW_SPEC_BASE) return vec3(max(sums.specBase0, 0.0));
    if (view == VIEW_NORMALS) return normalToWorld * sums.N * 0.5 + 0.5;
    if (view == VIEW_UV) return vec3(fract(sums.uv), 0.0);
    if (view == VIEW_DIFFUSE_MAP) return m.diffuseColor;
    if (view == VIEW_SPECULAR_MAP) return m.specularColor;
    if (view == VIEW_EMISSION) return sums.emission;
    return clipView(litColor(sums, m));
}
