#version 330 core
// The specular exercise written with a struct, an array, a matrix, a bool and an int: each
// member and element a row of its own in the line-by-line analysis (tests/gl/line_analysis_test).
out vec4 FragColor;
in vec3 Normal;
in vec3 FragPos;
uniform vec3 lightPos;
uniform vec3 viewPos;
uniform vec3 lightColor;
uniform vec3 objectColor;
struct Light { vec3 position; vec3 color; };
void main() {
    Light l;
    l.position = lightPos;
    l.color = lightColor;
    vec3 dirs[2];
    dirs[0] = normalize(l.position - FragPos);
    dirs[1] = normalize(viewPos - FragPos);
    mat3 m = mat3(1.0);
    vec3 norm = m * normalize(Normal);
    bool lit = dot(norm, dirs[0]) > 0.0;
    int count = 2;
    float diff = lit ? dot(norm, dirs[0]) : 0.0;
    vec3 ambient = 0.1 * l.color;
    vec3 diffuse = diff * l.color;
    vec3 reflectDir = reflect(-dirs[0], norm);
    float spec = pow(max(dot(dirs[1], reflectDir), 0.0), 32);
    vec3 specular = 0.5 * spec * l.color;
    FragColor = vec4((ambient + diffuse + specular) * objectColor * float(count) / 2.0, 1.0);
}
