// The uniform blocks every program reads, defined once; src/render/uniform_blocks.h is their
// C++ side, with each offset checked at compile time.
#include "light_types.glsl"

const int MAX_LIGHTS = 8;

// What is the same for every object of a frame (std140: 1232 bytes).
layout(std140) uniform FrameBlock {
    mat4 view;
    mat4 projection;
    mat3 normalToWorld;  // a lighting-space normal to world space, for the normals view
    vec3 viewPos;  // in the lighting space
    int lightCount;
    LightSource lights[MAX_LIGHTS];
    int ledgerPage;  // the pixel ledger's pass: 0 what all lights share, 1 + i light i
    // To 1232 bytes, written out: drivers disagree on whether a block's size counts the
    // padding after its last member (Mesa does, ANGLE in browsers does not).
    int padding0;
    int padding1;
    int padding2;
} frame;
