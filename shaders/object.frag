#version 330 core
// The lit object's fragment stage: the chapter's default.frag.
// Variant defines (set by the renderer): GOURAUD, USE_BLINN (true or false).
#include "lighting.glsl"

in VertexData {
    vec3 fragPos;
    vec3 normal;
    vec3 lightingColor;
} fsIn;

uniform vec3 objectColor;
uniform vec3 lightColor;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform PhongParams phong;

out vec4 FragColor;

void main() {
#ifdef GOURAUD
    // The light was computed per vertex; only the interpolated result arrives here.
    FragColor = vec4(fsIn.lightingColor * objectColor, 1.0);
#else
    ShadingVectors v = vectorsAt(fsIn.fragPos, fsIn.normal, lightPos, viewPos);
    FragColor = vec4(lightContribution(phong, v, lightColor, USE_BLINN) * objectColor, 1.0);
#endif
}
