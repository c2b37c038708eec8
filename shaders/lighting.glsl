// The Phong lighting terms in GLSL; src/lighting/phong_terms.cpp mirrors them name for name.

struct PhongParams {
    float ambientStrength;
    float diffuseStrength;
    float specularStrength;
    float shininess;
    // Off restores the chapter's formula, which lets highlights leak onto faces turned away
    // from the light (N.L <= 0 while R.V > 0).
    bool specularGuard;
};

// N, L and V at one point, all unit length and in the same space.
struct ShadingVectors {
    vec3 normal;
    vec3 toLight;
    vec3 toViewer;
};

ShadingVectors vectorsAt(vec3 fragPos, vec3 normal, vec3 lightPos, vec3 viewPos) {
    ShadingVectors v;
    v.normal = normalize(normal);
    v.toLight = normalize(lightPos - fragPos);
    v.toViewer = normalize(viewPos - fragPos);
    return v;
}

float ambientFactor(PhongParams p) {
    return p.ambientStrength;
}

float diffuseFactor(PhongParams p, ShadingVectors v) {
    return p.diffuseStrength * max(dot(v.normal, v.toLight), 0.0);
}

vec3 reflectVector(vec3 incident, vec3 normal) {
    return reflect(incident, normal);
}

bool guardBlocks(PhongParams p, ShadingVectors v) {
    return p.specularGuard && dot(v.normal, v.toLight) <= 0.0;
}

float phongSpecularFactor(PhongParams p, ShadingVectors v) {
    if (guardBlocks(p, v)) return 0.0;
    vec3 reflected = reflectVector(-v.toLight, v.normal);
    return p.specularStrength * pow(max(dot(v.toViewer, reflected), 0.0), p.shininess);
}

float blinnSpecularFactor(PhongParams p, ShadingVectors v) {
    if (guardBlocks(p, v)) return 0.0;
    vec3 halfway = normalize(v.toLight + v.toViewer);
    return p.specularStrength * pow(max(dot(v.normal, halfway), 0.0), p.shininess);
}

// (ambient + diffuse + specular) * lightColor, before the object colour.
vec3 lightContribution(PhongParams p, ShadingVectors v, vec3 lightColor, bool useBlinn) {
    float specular = useBlinn ? blinnSpecularFactor(p, v) : phongSpecularFactor(p, v);
    return (ambientFactor(p) + diffuseFactor(p, v) + specular) * lightColor;
}
