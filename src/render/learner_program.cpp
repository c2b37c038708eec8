// Building the learner's program and setting the chapter's uniforms.
#include "render/learner_program.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <regex>
#include <sstream>
#include <string_view>

#include <glm/gtc/type_ptr.hpp>

#include "glsl/glsl_printer.h"
#include "glsl/glsl_tree.h"
#include "render/map_texture.h"
#include "render/shader_library.h"
#include "render/vertex_layout.h"
#include "util/regular_file.h"

namespace phonglab {

namespace {

// The GLSL type phonglab sets a chapter uniform as; material.diffuse and .specular are colours
// or maps (either chapter), material.emission a map only (the Materials chapter has no emission
// colour).
struct UniformType {
    const char* name;
    GLenum type;
    GLenum alternative;  // 0: none
    const char* said;
};
constexpr UniformType kUniformTypes[] = {
    {"model", GL_FLOAT_MAT4, 0, "a mat4"},
    {"view", GL_FLOAT_MAT4, 0, "a mat4"},
    {"projection", GL_FLOAT_MAT4, 0, "a mat4"},
    {"lightPos", GL_FLOAT_VEC3, 0, "a vec3"},
    {"viewPos", GL_FLOAT_VEC3, 0, "a vec3"},
    {"lightColor", GL_FLOAT_VEC3, 0, "a vec3"},
    {"objectColor", GL_FLOAT_VEC3, 0, "a vec3"},
    {"time", GL_FLOAT, 0, "a float"},
    {"material.ambient", GL_FLOAT_VEC3, 0, "a vec3"},
    {"material.diffuse", GL_FLOAT_VEC3, GL_SAMPLER_2D,
     "a vec3 (the Materials chapter) or a sampler2D (Lighting maps)"},
    {"material.specular", GL_FLOAT_VEC3, GL_SAMPLER_2D,
     "a vec3 (the Materials chapter) or a sampler2D (Lighting maps)"},
    {"material.shininess", GL_FLOAT, 0, "a float"},
    {"material.emission", GL_SAMPLER_2D, 0,
     "a sampler2D, the emission map (Lighting maps' exercise 3; no emission colour is set)"},
};
// The same uniforms as kChapterUniformNames, in its order: a uniform added there must be given
// its type here.
constexpr bool namesFollowTheChapterList() {
    if (std::size(kUniformTypes) != std::size(kChapterUniformNames)) return false;
    for (std::size_t i = 0; i < std::size(kUniformTypes); ++i) {
        if (std::string_view(kUniformTypes[i].name) != kChapterUniformNames[i]) return false;
    }
    return true;
}
static_assert(namesFollowTheChapterList(), "kUniformTypes follows kChapterUniformNames");

const char* glslTypeName(GLenum type) {
    switch (type) {
        case GL_FLOAT:
            return "float";
        case GL_FLOAT_VEC2:
            return "vec2";
        case GL_FLOAT_VEC3:
            return "vec3";
        case GL_FLOAT_VEC4:
            return "vec4";
        case GL_FLOAT_MAT3:
            return "mat3";
        case GL_FLOAT_MAT4:
            return "mat4";
        case GL_INT:
            return "int";
        case GL_BOOL:
            return "bool";
        case GL_SAMPLER_2D:
            return "sampler2D";
        default:
            return "as another type";
    }
}

// Every light struct's member as the learner's program names it ("light.position",
// "pointLights[2].constant"), with the member, the struct and the element it is.
struct NamedLightMember {
    std::string name;
    const LearnerLightMember* member;
    const LearnerLightStruct* light;
    int element;
};
const std::vector<NamedLightMember>& learnerLightNames() {
    static const std::vector<NamedLightMember> names = [] {
        std::vector<NamedLightMember> out;
        for (const LearnerLightStruct& s : kLearnerLightStructs) {
            for (int i = 0; i < s.count; ++i) {
                const std::string prefix =
                    s.count == 1 ? s.name : std::string(s.name) + "[" + std::to_string(i) + "]";
                for (const LearnerLightMember& m : kLearnerLightMembers) {
                    out.push_back({prefix + "." + m.name, &m, &s, i});
                }
            }
        }
        return out;
    }();
    return names;
}

// "light.*, dirLight.*, pointLights[i].*, spotLight.*": the structs, for a warning's list.
std::string learnerLightStructsText() {
    std::string out;
    for (const LearnerLightStruct& s : kLearnerLightStructs) {
        out += (out.empty() ? "" : ", ") + std::string(s.name) + (s.count == 1 ? "" : "[i]") +
               ".{position, direction, ambient, ...}";
    }
    return out;
}

// The dark light a struct the scene lacks is set from: it adds nothing, and divides by 1.
LightSource darkLight() {
    LightSource l;
    l.ambient = l.diffuse = l.specular = l.color = glm::vec3(0.0f);
    l.attenuation = glm::vec3(1.0f, 0.0f, 0.0f);
    return l;
}

// The GL type phonglab sets a light member as: its field's, or a float for one component.
GLenum memberType(const LearnerLightMember& m) {
    const FieldType t = learnerMemberField(m).type;
    if (m.component >= 0 || t == FieldType::Float) return GL_FLOAT;
    return t == FieldType::Vec3 ? GL_FLOAT_VEC3 : GL_INT;
}

// A chapter uniform declared with a type phonglab does not set it as keeps 0 (GL refuses a
// value of another type): the learner hears of it before a check fails.
std::string typeWarning(const std::string& name, GLenum type) {
    auto warning = [&](const char* said) {
        return "uniform " + name + " is declared " + glslTypeName(type) +
               " in your shader; phonglab " + "sets it as " + said + ": as declared it keeps 0";
    };
    for (const UniformType& u : kUniformTypes) {
        if (name != u.name || type == u.type || (u.alternative != 0 && type == u.alternative)) {
            continue;
        }
        return warning(u.said);
    }
    for (const NamedLightMember& l : learnerLightNames()) {
        const GLenum want = memberType(*l.member);
        if (name != l.name || type == want) continue;
        return warning(want == GL_FLOAT ? "a float" : want == GL_INT ? "an int" : "a vec3");
    }
    return {};
}

}  // namespace

namespace {

// The old way, where the printer cannot print a program (a switch): `#version 330 core` made
// `#version 300 es` with highp precision on a line of its own; no conversion is made.
gl::ShaderStage versionRewritten(gl::ShaderStage s, const std::string& text) {
    static const std::regex version(R"(^[ \t]*#[ \t]*version[ \t]+330([ \t]+core)?[ \t]*$)",
                                    std::regex::multiline);
    std::smatch m;
    if (!std::regex_search(text, m, version)) return s;
    // One line more than the learner's (the precision line under #version): each compiled line
    // says which of the learner's it is, so that a message names the learner's line and quotes
    // the one it points at.
    s.text = m.prefix().str() + "#version 300 es\nprecision highp float; precision highp int;" +
             m.suffix().str();
    const int versionLine =
        1 + static_cast<int>(std::count(text.begin(), text.begin() + m.position(0), '\n'));
    const int lines = 1 + static_cast<int>(std::count(s.text.begin(), s.text.end(), '\n'));
    for (int i = 1; i <= lines; ++i) {
        s.origins.push_back({0, i <= versionLine ? i : i - 1});
    }
    return s;
}

// glslang's messages ("ERROR: mine.frag:20: 'pow' : ...") as a driver's are given: the file and
// line, the message, the learner's line quoted.
std::string glslangMessages(const std::string& log, const std::string& text) {
    std::vector<std::string> lines;
    {
        std::istringstream t(text);
        for (std::string l; std::getline(t, l);) lines.push_back(l);
    }
    static const std::regex message(R"(^(?:ERROR|WARNING): (.*):(\d+): (.*)$)");
    std::istringstream in(log);
    std::string out;
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (!std::regex_match(line, m, message)) continue;
        const std::size_t n = std::stoul(m[2].str());
        out += m[1].str() + ":" + m[2].str() + ": " + m[3].str();
        if (n >= 1 && n <= lines.size()) out += "\n  | " + lines[n - 1];
        out += "\n";
    }
    if (out.empty()) out = log;
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
}

}  // namespace

gl::ShaderStage learnerStage(GLenum type, const std::string& path, const std::string& text,
                             bool es) {
    gl::ShaderStage s;
    s.type = type;
    s.text = text;
    s.sourceNames = {path};
    if (!es) return s;
    // GLSL ES makes no implicit conversion (pow(x, 32) has no overload there): the stage is
    // printed from glslang's tree with every conversion written out, each line keeping the
    // learner's, whose text the driver's messages quote.
    const glsl::StageTree tree = glsl::StageTree::parse(
        type == GL_VERTEX_SHADER ? glsl::Stage::Vertex : glsl::Stage::Fragment, path, text);
    if (!tree.ok()) {
        throw gl::ShaderCompileError(
            std::string("the ") + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
            " shader does not compile:\n" + glslangMessages(tree.log(), text));
    }
    const glsl::PrintedStage p = glsl::printStage(tree, {glsl::Dialect::Es300, false, false});
    if (!p.ok) return versionRewritten(s, text);
    return printedLearnerStage(type, path, p, text);
}

gl::ShaderStage printedLearnerStage(GLenum type, const std::string& path,
                                    const glsl::PrintedStage& printed,
                                    const std::string& learnerText) {
    gl::ShaderStage s;
    s.type = type;
    s.text = printed.text;
    s.sourceNames = {path};
    // phonglab's own lines (a probe's helpers, main's wrapper) say the learner's line before.
    int last = 1;
    for (int line : printed.origins) {
        last = line > 0 ? line : last;
        s.origins.push_back({0, last});
    }
    s.quotedText = learnerText;
    return s;
}

LearnerProgram LearnerProgram::build(const LearnerShaderFiles& files, bool es) {
    return fromSource(files, readRegularFile(files.vertex, kMaxShaderFileBytes, "a shader file"),
                      readRegularFile(files.fragment, kMaxShaderFileBytes, "a shader file"), es);
}

LearnerProgram LearnerProgram::fromSource(const LearnerShaderFiles& files,
                                          const std::string& vertexText,
                                          const std::string& fragmentText, bool es) {
    return fromStages(files, learnerStage(GL_VERTEX_SHADER, files.vertex, vertexText, es),
                      learnerStage(GL_FRAGMENT_SHADER, files.fragment, fragmentText, es),
                      vertexText, fragmentText);
}

LearnerProgram LearnerProgram::fromStages(const LearnerShaderFiles& files,
                                          const gl::ShaderStage& vertex,
                                          const gl::ShaderStage& fragment,
                                          const std::string& vertexText,
                                          const std::string& fragmentText) {
    LearnerProgram p;
    p.vertexText_ = vertexText;
    p.fragmentText_ = fragmentText;
    const gl::ShaderStage stages[] = {vertex, fragment};
    const gl::ShaderProgram::AttributeBinding attributes[] = {{"aPos", location::kPosition},
                                                              {"aNormal", location::kNormal},
                                                              {"aTexCoords", location::kTexCoord}};
    p.program_ = gl::ShaderProgram::buildOpen(stages, attributes);
    const GLuint id = p.program_.id();
    const GLint aPos = glGetAttribLocation(id, "aPos");
    if (aPos < 0) {
        throw gl::ShaderCompileError(files.vertex +
                                     ": the vertex shader has no input aPos (the chapter's "
                                     "`layout (location = 0) in vec3 aPos;`, used)");
    }
    if (aPos != static_cast<GLint>(location::kPosition)) {
        throw gl::ShaderCompileError(files.vertex + ": aPos is at location " +
                                     std::to_string(aPos) + "; phonglab's meshes give it at 0");
    }
    const GLint aNormal = glGetAttribLocation(id, "aNormal");
    if (aNormal >= 0 && aNormal != static_cast<GLint>(location::kNormal)) {
        throw gl::ShaderCompileError(files.vertex + ": aNormal is at location " +
                                     std::to_string(aNormal) + "; phonglab's meshes give it at 1");
    }
    const GLint aTexCoords = glGetAttribLocation(id, "aTexCoords");
    if (aTexCoords >= 0 && aTexCoords != static_cast<GLint>(location::kTexCoord)) {
        throw gl::ShaderCompileError(files.vertex + ": aTexCoords is at location " +
                                     std::to_string(aTexCoords) +
                                     "; phonglab's meshes give it at 2");
    }
    for (std::size_t i = 0; i < std::size(kChapterUniformNames); ++i) {
        p.locations_[i] = glGetUniformLocation(id, kChapterUniformNames[i]);
    }
    for (const NamedLightMember& l : learnerLightNames()) {
        const GLint at = glGetUniformLocation(id, l.name.c_str());
        if (at >= 0) p.lightMembers_.push_back({at, l.member, l.light, l.element});
    }
    // material.diffuse and .specular are colours in the Materials chapter and maps (sampler2D)
    // in the Lighting maps chapter: which, the program says. A map is given the unit phonglab
    // binds the material's map of that name to (render/map_texture.h).
    GLint count = 0;
    glGetProgramiv(id, GL_ACTIVE_UNIFORMS, &count);
    for (GLuint u = 0; u < static_cast<GLuint>(count); ++u) {
        char name[256] = {};
        GLsizei length = 0;
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(id, u, sizeof name, &length, &size, &type, name);
        const std::string n(name, static_cast<std::size_t>(length));
        if (const std::string w = typeWarning(n, type); !w.empty()) p.warnings_.push_back(w);
        if (type != GL_SAMPLER_2D) continue;
        const std::pair<const char*, MapSlot> maps[] = {{"material.diffuse", MapSlot::Diffuse},
                                                        {"material.specular", MapSlot::Specular},
                                                        {"material.emission", MapSlot::Emission}};
        bool known = false;
        for (const auto& [uniform, slot] : maps) {
            if (n != uniform) continue;
            known = true;
            p.samplers_ |= mapBit(slot);
            p.use();
            glUniform1i(glGetUniformLocation(id, uniform), mapUnit(slot));
        }
        if (!known) {
            p.warnings_.push_back("sampler " + n +
                                  " is not one phonglab binds (it binds material.diffuse, "
                                  "material.specular and material.emission); it reads unit 0");
        }
    }
    std::string set;
    for (const char* n : kChapterUniformNames) set += (set.empty() ? "" : ", ") + std::string(n);
    set += ", " + learnerLightStructsText();
    for (const std::string& name : p.program_.looseUniformNames()) {
        bool known = false;
        for (const char* n : kChapterUniformNames) known = known || name == n;
        for (const NamedLightMember& l : learnerLightNames()) known = known || name == l.name;
        if (!known) {
            p.warnings_.push_back("uniform " + name +
                                  " is declared but phonglab does not set it (it sets " + set +
                                  "); it keeps its initial value, 0 unless it has an initializer");
        }
    }
    return p;
}

void LearnerProgram::use() const {
    program_.use();
}

void LearnerProgram::setInt(const char* name, int value) const {
    program_.use();
    glUniform1i(glGetUniformLocation(program_.id(), name), value);
}

void LearnerProgram::setVec3(const char* name, const glm::vec3& value) const {
    program_.use();
    glUniform3f(glGetUniformLocation(program_.id(), name), value.x, value.y, value.z);
}

void LearnerProgram::setObject(const ChapterUniforms& u) const {
    auto mat = [&](int i, const glm::mat4& m) {
        if (locations_[i] >= 0) glUniformMatrix4fv(locations_[i], 1, GL_FALSE, glm::value_ptr(m));
    };
    auto vec = [&](int i, const glm::vec3& v) {
        if (locations_[i] >= 0) glUniform3fv(locations_[i], 1, glm::value_ptr(v));
    };
    mat(kModelUniform, u.model);
    mat(kViewUniform, u.view);
    mat(kProjectionUniform, u.projection);
    vec(kLightPosUniform, u.lightPos);
    vec(kViewPosUniform, u.viewPos);
    vec(kLightColorUniform, u.lightColor);
    vec(kObjectColorUniform, u.objectColor);
    if (locations_[kTimeUniform] >= 0) glUniform1f(locations_[kTimeUniform], u.time);
    vec(kMaterialAmbientUniform, u.materialAmbient);
    // The maps' samplers were given their units when built.
    if ((samplers_ & mapBit(MapSlot::Diffuse)) == 0) {
        vec(kMaterialDiffuseUniform, u.materialDiffuse);
    }
    if ((samplers_ & mapBit(MapSlot::Specular)) == 0) {
        vec(kMaterialSpecularUniform, u.materialSpecular);
    }
    if (locations_[kMaterialShininessUniform] >= 0) {
        glUniform1f(locations_[kMaterialShininessUniform], u.materialShininess);
    }
    // The light structs' members from their lights' fields (kLearnerLightMembers).
    static const LightSource dark = darkLight();
    LightKind kinds[kMaxLights] = {};
    const std::size_t count = std::min(u.lights.size(), kMaxLights);
    for (std::size_t i = 0; i < count; ++i) kinds[i] = u.lights[i].kind;
    for (const LightMemberLocation& l : lightMembers_) {
        const std::optional<std::size_t> at =
            learnerLightIndex(*l.light, l.element, std::span<const LightKind>(kinds, count));
        const auto* bytes = reinterpret_cast<const unsigned char*>(at ? &u.lights[*at] : &dark);
        const ShaderField& f = learnerMemberField(*l.member);
        float v[3] = {};
        std::memcpy(v, bytes + f.offset, fieldSize(f.type));
        if (l.member->component >= 0) {
            glUniform1f(l.location, v[l.member->component]);
        } else if (f.type == FieldType::Vec3) {
            glUniform3fv(l.location, 1, v);
        } else if (f.type == FieldType::Float) {
            glUniform1f(l.location, v[0]);
        } else {
            std::int32_t i = 0;
            std::memcpy(&i, bytes + f.offset, sizeof i);
            glUniform1i(l.location, i);
        }
    }
}

}  // namespace phonglab
