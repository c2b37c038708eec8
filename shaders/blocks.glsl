// The uniform blocks every program reads, defined once; src/render/uniform_blocks.h is their
// C++ side, with each offset checked at compile time. Needs lighting.glsl first.

const int MAX_LIGHTS = 8;

// What is the same for every object of a frame (std140: 800 bytes).
layout(std140) uniform FrameBlock {
    mat4 view;
    mat4 projection;
    vec3 viewPos;  // in the lighting space
    int lightCount;
    int blinn;
    int specularGuard;
    LightSource lights[MAX_LIGHTS];
} frame;

// One object (std140: 144 bytes). The light cube uses it too, with its colour as the material's.
layout(std140) uniform ObjectBlock {
    mat4 model;
    mat3 normalMatrix;  // transpose(inverse(mat3(model))), or of view * model in view space
    Material material;
} object;

ShadingRules shadingRules() {
    return ShadingRules(frame.blinn != 0, frame.specularGuard != 0);
}

// The sum of every light's contribution at a point, before the material colour.
vec3 lightsContribution(vec3 fragPos, vec3 normal) {
    vec3 sum = vec3(0.0);
    for (int i = 0; i < frame.lightCount; ++i) {
        LightTerms t = lightTerms(frame.lights[i], object.material, fragPos, normal,
                                  frame.viewPos, shadingRules());
        sum += lightContribution(t, frame.lights[i].color);
    }
    return sum;
}
