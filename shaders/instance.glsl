// Per-object attributes of an instanced draw, one set per instance (divisor 1). Their C++ side,
// with their offsets, is src/render/instance_data.h; their locations (LOCATION_*) are defined
// by the renderer from src/render/vertex_layout.h.

layout(location = LOCATION_INSTANCE_MODEL) in mat4 instanceModel;                // 4 locations
layout(location = LOCATION_INSTANCE_NORMAL_MATRIX) in mat3 instanceNormalMatrix;  // 3, from the CPU
layout(location = LOCATION_INSTANCE_TINT_SIGN) in vec4 instanceTintSign;  // tint (a cube: colour), face sign
layout(location = LOCATION_INSTANCE_MATERIAL) in float instanceMaterial;  // into the material block
