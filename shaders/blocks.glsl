// The uniform blocks every program reads, defined once; src/render/uniform_blocks.h is their
// C++ side, with each offset checked at compile time. Needs lighting.glsl first.

const int MAX_LIGHTS = 8;

// What is the same for every object of a frame (std140: 784 bytes).
layout(std140) uniform FrameBlock {
    mat4 view;
    mat4 projection;
    vec3 viewPos;  // in the lighting space
    int lightCount;
    LightSource lights[MAX_LIGHTS];
} frame;

// One object (std140: 144 bytes). The light cube uses it too, with its colour as the material's.
layout(std140) uniform ObjectBlock {
    mat4 model;
    mat3 normalMatrix;  // transpose(inverse(mat3(model))), or of view * model in view space
    Material material;
} object;

#ifdef LIGHT_COUNT
// The object programs are compiled per PipelineKey (src/render/pipeline_key.h): the rules, the
// light count and each light's kind and attenuation are constants here, so that the loop over
// the lights unrolls and each light keeps only the math of its kind. The values in the block
// are still the lights' own; the constants only say which of them cannot matter.
const int lightKinds[LIGHT_COUNT] = int[LIGHT_COUNT](LIGHT_KINDS);
const bool lightAttenuated[LIGHT_COUNT] = bool[LIGHT_COUNT](LIGHT_ATTENUATED);

ShadingRules shadingRules() {
    return ShadingRules(SPECULAR_BLINN, SPECULAR_GUARD);
}

// Light i of the block, with what the key fixes made constant.
LightSource lightAt(int i) {
    LightSource light = frame.lights[i];
    light.kind = lightKinds[i];
    if (!lightAttenuated[i]) light.attenuation = vec3(1.0, 0.0, 0.0);
    return light;
}

// The sum of every light's contribution at a point, before the material colour.
vec3 lightsContribution(vec3 fragPos, vec3 normal) {
    vec3 sum = vec3(0.0);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        LightSource light = lightAt(i);
        LightTerms t =
            lightTerms(light, object.material, fragPos, normal, frame.viewPos, shadingRules());
        sum += lightContribution(t, light.color);
    }
    return sum;
}
#endif
