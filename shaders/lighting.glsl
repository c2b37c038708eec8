// The lighting terms in GLSL; src/lighting/light_terms.cpp mirrors every struct and function
// here name for name.

const int LIGHT_POINT = 0;
const int LIGHT_DIRECTIONAL = 1;
const int LIGHT_SPOT = 2;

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
};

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
    return 1.0 / (attenuation.x + attenuation.y * distance + attenuation.z * (distance * distance));
}

float spotIntensity(LightSource light, vec3 toLight) {
    float theta = dot(toLight, normalize(-light.direction));
    return clamp((theta - light.cosOuter) / (light.cosInner - light.cosOuter), 0.0, 1.0);
}

float specularPower(float cosine, float shininess) {
    return pow(max(cosine, 0.0), shininess);
}

LightTerms lightTerms(LightSource light, Material m, vec3 fragPos, vec3 normal, vec3 viewPos,
                      ShadingRules rules) {
    LightTerms t;
    t.N = normalize(normal);
    t.V = normalize(viewPos - fragPos);
    if (light.kind == LIGHT_DIRECTIONAL) {
        t.L = normalize(-light.direction);
        t.distance = 0.0;
        t.attenuation = 1.0;
    } else {
        t.L = normalize(light.position - fragPos);
        t.distance = length(light.position - fragPos);
        t.attenuation = attenuationFactor(light.attenuation, t.distance);
    }
    t.spotIntensity = light.kind == LIGHT_SPOT ? spotIntensity(light, t.L) : 1.0;
    t.R = reflectVector(-t.L, t.N);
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
    t.diffuseFactor = m.diffuse * (max(t.NdotL, 0.0) * t.spotIntensity);
    t.specularFactor =
        guarded ? 0.0 : m.specular * (specularPower(base, m.shininess) * t.spotIntensity);
    vec3 received = t.attenuation * light.color;
    t.ambient = t.ambientFactor * received;
    t.diffuse = t.diffuseFactor * received;
    t.specular = t.specularFactor * received;
    return t;
}

// (ambient + diffuse + specular) * attenuation * lightColor: what the light adds.
vec3 lightContribution(LightTerms t, vec3 lightColor) {
    return (t.ambientFactor + t.diffuseFactor + t.specularFactor) * (t.attenuation * lightColor);
}

// The terms by number, in the order of Term in light_terms.h.
vec3 termValue(LightTerms t, vec3 lightColor, int term) {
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
    return lightContribution(t, lightColor);
}
