// Per-object attributes of an instanced draw, one set per instance (divisor 1). Their C++ side,
// with the same locations and offsets, is src/render/instance_data.h.

layout(location = 2) in mat4 instanceModel;         // locations 2 to 5
layout(location = 6) in mat3 instanceNormalMatrix;  // locations 6 to 8, computed on the CPU
layout(location = 9) in vec4 instanceColorAmbient;  // material colour, ambient strength
layout(location = 10) in vec4 instanceTerms;        // diffuse, specular, shininess, faceSign
