#version 330 core
#define SHINY 32
#define SET(x, v) x = v
out vec4 FragColor;
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform vec3 objectColor;
float clamped(float x) { return x > 0.0 ? x : 0.0; }
void main() {
    vec3 n = normalize(Normal), l; SET(l, normalize(lightPos - FragPos));
    float d = clamped(dot(n, l));
    vec3 v = normalize(viewPos - FragPos);
    float s = 0;
    for (int i = (s = pow(clamped(dot(v, reflect(-l, n))), SHINY), 0); i < 0; ++i) {}
    vec3 c = (0.1 + d) * lightColor + 0.5 * s * lightColor;
    FragColor = vec4(c * objectColor, 1);
}
