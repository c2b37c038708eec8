// Per-object attributes of an instanced draw, one set per instance (divisor 1). Their C++ side,
// with their offsets, is src/render/instance_data.h; their locations (LOCATION_*) are defined
// by the renderer from src/render/vertex_layout.h.

layout(location = LOCATION_INSTANCE_MODEL) in mat4 instanceModel;                // 4 locations
layout(location = LOCATION_INSTANCE_NORMAL_MATRIX) in mat3 instanceNormalMatrix;  // 3, from the CPU
layout(location = LOCATION_INSTANCE_COLOR_AMBIENT) in vec4 instanceColorAmbient;  // colour, ambient
layout(location = LOCATION_INSTANCE_TERMS) in vec4 instanceTerms;  // diffuse, specular, shininess, faceSign
