// The learner's own vertex and fragment shaders, with the chapter's interface: attributes aPos
// and aNormal, uniforms set by the chapter's names when the program declares them.
#pragma once

#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gl/shader_program.h"
#include "glsl/glsl_printer.h"
#include "lighting/learner_lights.h"
#include "scene/scene.h"

namespace phonglab {

// The uniforms phonglab sets, by the chapter's names: light 0 is the chapter's light, object
// colour the object's material colour, all in world space as the chapter passes them. The
// Materials chapter's structs too: `uniform Material material;` (each term's colour, the
// strength in: strength x object colour for a term given as a strength) and `uniform Light
// light;` (light 0: its members as lighting/light_terms.h's kLearnerLightMembers make them), and
// Multiple lights' dirLight, pointLights[i] and spotLight (kLearnerLightStructs).
struct ChapterUniforms {
    glm::mat4 model{1.0f};
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 lightPos{0.0f};
    glm::vec3 viewPos{0.0f};
    glm::vec3 lightColor{1.0f};
    glm::vec3 objectColor{1.0f};
    float time = 0.0f;  // seconds (exercise 1)
    glm::vec3 materialAmbient{0.0f}, materialDiffuse{0.0f}, materialSpecular{0.0f};
    float materialShininess = 32.0f;
    // The scene's lights as the equations see them, in world space: the light structs'
    // members come from them.
    std::vector<LightSource> lights;
};

// The names, in ChapterUniforms' order, and their places in that list; `light`'s members are
// kLearnerLightStructs' with kLearnerLightMembers.
inline constexpr const char* kChapterUniformNames[] = {"model",
                                                       "view",
                                                       "projection",
                                                       "lightPos",
                                                       "viewPos",
                                                       "lightColor",
                                                       "objectColor",
                                                       "time",
                                                       "material.ambient",
                                                       "material.diffuse",
                                                       "material.specular",
                                                       "material.shininess",
                                                       "material.emission"};
enum ChapterUniform : int {
    kModelUniform,
    kViewUniform,
    kProjectionUniform,
    kLightPosUniform,
    kViewPosUniform,
    kLightColorUniform,
    kObjectColorUniform,
    kTimeUniform,
    kMaterialAmbientUniform,
    kMaterialDiffuseUniform,
    kMaterialSpecularUniform,
    kMaterialShininessUniform,
    kMaterialEmissionUniform,
    kChapterUniformCount
};
static_assert(kChapterUniformCount == std::size(kChapterUniformNames));
// The light structs the learner's program may declare: lighting/learner_lights.h's. One the
// scene lacks is set dark (no colour, an attenuation of 1), so that a loop over more point lights
// than the scene has adds nothing.
static_assert(kLearnerPointLights == static_cast<int>(kMaxLights));

// Which terms' material colours the program declares as vec3s (the Materials chapter's
// material.ambient, .diffuse and .specular, each with its strength in it).
struct MaterialColours {
    bool ambient = false, diffuse = false, specular = false;
};

class LearnerProgram {
  public:
    // Reads and builds both files (a current GL context is needed). `es`: the context is GLSL ES
    // (the web page), where `#version 330 core` is rewritten to `#version 300 es`. Throws
    // InputFileError for a file that cannot be read and gl::ShaderCompileError, naming
    // file:line:column and quoting the line, for one that does not compile or link; a program
    // without the input aPos is an error of the same kind.
    static LearnerProgram build(const LearnerShaderFiles& files, bool es = false);
    // The same from the texts (the web page's editors); `files` names them in the messages.
    static LearnerProgram fromSource(const LearnerShaderFiles& files, const std::string& vertexText,
                                     const std::string& fragmentText, bool es = false);

    // The same from stages made otherwise (the line-by-line trace's, printed from the learner's
    // tree): `vertexText` and `fragmentText` are the learner's, for the hints.
    static LearnerProgram fromStages(const LearnerShaderFiles& files, const gl::ShaderStage& vertex,
                                     const gl::ShaderStage& fragment, const std::string& vertexText,
                                     const std::string& fragmentText);

    // Uses the program and sets the uniforms it declares (the others are left).
    void use() const;
    void setObject(const ChapterUniforms& u) const;  // every uniform; call after use()
    // Uses the program and sets an int uniform of phonglab's own (the trace's _plBase), which
    // keeps its value through the draws that use the program.
    void setInt(const char* name, int value) const;
    void setVec3(const char* name, const glm::vec3& value) const;  // the trace's _plCorner

    // "uniform ambientStrength is declared but phonglab does not set it (it sets model, ...)"
    const std::vector<std::string>& warnings() const { return warnings_; }
    // The maps the program samples (mapBit()s): its sampler2D material.diffuse, .specular and
    // .emission.
    std::uint8_t samplers() const { return samplers_; }
    // No material colour, map or light term of the later chapters' structs: the strengths and
    // the shininess are the program's own constants (the Basic Lighting chapter's).
    bool ownStrengths() const {
        if (locations_[kMaterialAmbientUniform] >= 0 || locations_[kMaterialDiffuseUniform] >= 0 ||
            locations_[kMaterialSpecularUniform] >= 0 ||
            locations_[kMaterialShininessUniform] >= 0) {
            return false;
        }
        for (const LightMemberLocation& l : lightMembers_) {
            const std::string_view f = l.member->field;
            if (f == "ambient" || f == "diffuse" || f == "specular") return false;
        }
        return true;
    }
    MaterialColours materialColours() const {
        return {
            locations_[kMaterialAmbientUniform] >= 0,
            locations_[kMaterialDiffuseUniform] >= 0 && (samplers_ & mapBit(MapSlot::Diffuse)) == 0,
            locations_[kMaterialSpecularUniform] >= 0 &&
                (samplers_ & mapBit(MapSlot::Specular)) == 0};
    }
    // Each source's text, for the hints that read it (`view *` in a view-space exercise).
    const std::string& vertexText() const { return vertexText_; }
    const std::string& fragmentText() const { return fragmentText_; }

  private:
    gl::ShaderProgram program_;
    GLint locations_[std::size(kChapterUniformNames)] = {};
    // The light structs' members the program declares, with where it has them.
    struct LightMemberLocation {
        GLint location;
        const LearnerLightMember* member;
        const LearnerLightStruct* light;
        int element;
    };
    std::vector<LightMemberLocation> lightMembers_;
    std::vector<std::string> warnings_;
    std::uint8_t samplers_ = 0;
    std::string vertexText_, fragmentText_;
};

// A learner's shader as the context compiles it: in an ES context (the web page) printed from
// glslang's tree as GLSL ES 3.00 with highp precision and every implicit conversion written out
// (src/glsl), each line's origin the learner's line, whose text a message quotes; a program
// glslang refuses is a ShaderCompileError with its messages (file:line, the line quoted).
// Otherwise unchanged.
gl::ShaderStage learnerStage(GLenum type, const std::string& path, const std::string& text,
                             bool es);
// A stage printed from the learner's tree (src/glsl): each line's origin the learner's line it
// came from, a message quoting `learnerText`.
gl::ShaderStage printedLearnerStage(GLenum type, const std::string& path,
                                    const glsl::PrintedStage& printed,
                                    const std::string& learnerText);

}  // namespace phonglab
