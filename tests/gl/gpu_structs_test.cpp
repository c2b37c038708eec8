// The GPU structs, declared in C++ (render/uniform_blocks.h, render/instance_data.h) and in
// GLSL: every member the driver reports for every block of every kind of program is in the C++
// list with its offset and type, and every member of the list is in the driver's; the instance
// attributes are where the C++ table says.
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl/gl_api.h"
#include "gl/gl_error.h"
#include "gl_fixture.h"
#include "render/instance_data.h"
#include "render/scene_renderer.h"
#include "render/uniform_blocks.h"

namespace phonglab {
namespace {

class GpuStructs : public test::GlTest {};

struct Member {
    std::size_t offset;
    GLenum type;
    friend bool operator==(const Member&, const Member&) = default;
};

GLenum glType(std140::MemberType t) {
    switch (t) {
        case std140::MemberType::Int:
            return GL_INT;
        case std140::MemberType::Float:
            return GL_FLOAT;
        case std140::MemberType::Vec3:
            return GL_FLOAT_VEC3;
        case std140::MemberType::Mat3:
            return GL_FLOAT_MAT3;
        case std140::MemberType::Mat4:
            return GL_FLOAT_MAT4;
        default:
            return 0;
    }
}

// The C++ list, as GL names its members: "FrameBlock.lights[3].color".
void expand(const std::string& prefix, const std140::BlockMember* members, std::size_t n,
            std::size_t base, std::map<std::string, Member>& out) {
    for (std::size_t i = 0; i < n; ++i) {
        const std140::BlockMember& m = members[i];
        if (m.type == std140::MemberType::Padding) continue;
        if (m.type != std140::MemberType::Struct) {
            out[prefix + m.name] = {base + m.offset, glType(m.type)};
            continue;
        }
        for (std::size_t k = 0; k < m.count; ++k) {
            expand(prefix + m.name + "[" + std::to_string(k) + "].", m.members, m.memberCount,
                   base + m.offset + k * m.size, out);
        }
    }
}

// What the linked program says of block `name`: each active member's offset and type.
std::map<std::string, Member> driverMembers(GLuint program, const char* name, GLint& size) {
    std::map<std::string, Member> out;
    const GLuint block = glGetUniformBlockIndex(program, name);
    if (block == GL_INVALID_INDEX) return out;
    glGetActiveUniformBlockiv(program, block, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    GLint count = 0;
    glGetActiveUniformBlockiv(program, block, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &count);
    std::vector<GLint> indices(static_cast<std::size_t>(count));
    glGetActiveUniformBlockiv(program, block, GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES,
                              indices.data());
    for (const GLint index : indices) {
        const auto u = static_cast<GLuint>(index);
        char text[256];
        GLsizei length = 0;
        glGetActiveUniformName(program, u, sizeof text, &length, text);
        GLint offset = -1, type = 0, arraySize = 0;
        glGetActiveUniformsiv(program, 1, &u, GL_UNIFORM_OFFSET, &offset);
        glGetActiveUniformsiv(program, 1, &u, GL_UNIFORM_TYPE, &type);
        glGetActiveUniformsiv(program, 1, &u, GL_UNIFORM_SIZE, &arraySize);
        EXPECT_EQ(arraySize, 1) << text << ": an array of a basic type, which the list cannot say";
        out[std::string(text, static_cast<std::size_t>(length))] = {
            static_cast<std::size_t>(offset), static_cast<GLenum>(type)};
    }
    return out;
}

TEST_F(GpuStructs, EveryBlockMemberOfEveryProgramIsTheCppListsAndBack) {
    SceneRenderer renderer;
    PipelineKey vertex;
    vertex.evaluate = Evaluate::Vertex;
    PipelineKey ledger;
    ledger.ledger = true;
    struct Program {
        std::string what;
        gl::ShaderProgram* program;
        bool object;
    };
    const std::vector<Program> programs = {
        {"object", &renderer.objectProgram(PipelineKey{}), true},
        {"object (Gouraud)", &renderer.objectProgram(vertex), true},
        {"object (ledger)", &renderer.objectProgram(ledger), true},
        {"light cube", &renderer.lightCubeProgram(), false},
        {"edges", &renderer.lightCubeProgram(true), false},
        {"lines", &renderer.lineProgram(), false}};
    for (const std140::BlockLayout& block : std140::kBlocks) {
        std::map<std::string, Member> cpp;
        expand(std::string(block.name) + ".", block.members, block.memberCount, 0, cpp);
        // FrameBlock: 8 lights of 7 members and the rest; MaterialBlock: 256 materials of 5.
        ASSERT_GT(cpp.size(), 40u) << block.name;
        for (const auto& [what, program, object] : programs) {
            if (block.objectsOnly && !object) continue;
            GLint size = 0;
            const auto driver = driverMembers(program->id(), block.name, size);
            ASSERT_FALSE(driver.empty()) << what << " reads no " << block.name;
            EXPECT_EQ(static_cast<std::size_t>(size), block.size) << what;
            for (const auto& [name, m] : driver) {
                const auto it = cpp.find(name);
                if (it == cpp.end()) {
                    ADD_FAILURE() << what << ": " << name << " is in GLSL only";
                    continue;
                }
                EXPECT_EQ(m, it->second) << what << ": " << name << " at offset " << m.offset
                                         << " type 0x" << std::hex << m.type;
            }
            // std140 blocks keep every member active, used or not.
            for (const auto& [name, m] : cpp) {
                EXPECT_TRUE(driver.count(name) == 1) << what << ": " << name << " is in C++ only";
            }
        }
    }
}

TEST_F(GpuStructs, TheInstanceAttributesAreWhereTheCppTableSays) {
    SceneRenderer renderer;
    for (gl::ShaderProgram* p :
         {&renderer.objectProgram(PipelineKey{}), &renderer.lightCubeProgram()}) {
        const GLuint id = p->id();
        EXPECT_EQ(glGetAttribLocation(id, "instanceTintSign"), 10);
        if (p == &renderer.lightCubeProgram()) continue;  // reads only the model and the colour
        EXPECT_EQ(glGetAttribLocation(id, "instanceModel"), 3);
        EXPECT_EQ(glGetAttribLocation(id, "instanceNormalMatrix"), 7);
        EXPECT_EQ(glGetAttribLocation(id, "instanceMaterial"), 11);
    }
    EXPECT_EQ(glGetAttribLocation(renderer.lightCubeProgram().id(), "instanceModel"), 3);
    // The table's columns: a mat4 is four vec4 locations, a mat3 three vec3 ones.
    EXPECT_EQ(kInstanceAttributes[0].location, 3u);
    EXPECT_EQ(kInstanceAttributes[4].location, 7u);
    EXPECT_EQ(kInstanceAttributes[4].components, 3);
    EXPECT_EQ(kInstanceAttributes[8].location, 11u);
    EXPECT_EQ(kInstanceAttributes[8].components, 1);  // the material's index
    for (std::size_t i = 1; i < kInstanceAttributes.size(); ++i) {
        const InstanceAttribute& a = kInstanceAttributes[i - 1];
        EXPECT_EQ(kInstanceAttributes[i].location, a.location + 1);
        EXPECT_EQ(kInstanceAttributes[i].offset, a.offset + a.components * sizeof(float));
    }
    EXPECT_EQ(kInstanceAttributes.back().offset + sizeof(float), sizeof(InstanceData));
}

// Every uniform the naive path sets by name is active in the default variant, so a misspelt
// name in the C++ list would fail here instead of doing nothing.
TEST_F(GpuStructs, EveryUniformTheNaivePathSetsByNameExists) {
    RendererOptions o;
    o.path = RenderPath::Naive;
    SceneRenderer renderer(ShaderLibrary::fromEnvironment(), o);
    PipelineKey key;
    key.naive = true;
    const GLuint object = renderer.objectProgram(key).id();
    for (const char* name :
         {"model", "view", "projection", "materialIndex", "tintSign", "useNormalMatrix"}) {
        EXPECT_GE(glGetUniformLocation(object, name), 0) << name;
    }
    const GLuint cube = renderer.lightCubeProgram().id();
    for (const char* name : {"model", "view", "projection", "color"}) {
        EXPECT_GE(glGetUniformLocation(cube, name), 0) << name;
    }
}

TEST_F(GpuStructs, ABlockTheProgramLacksIsAnError) {
    SceneRenderer renderer;
    gl::ShaderProgram& p = renderer.lightCubeProgram();
    EXPECT_THROW(p.bindBlock("NoSuchBlock", 3, 16), gl::GlError);
    EXPECT_THROW(p.bindBlock("FrameBlock", 0, sizeof(std140::FrameBlock) + 16), gl::GlError);
}

}  // namespace
}  // namespace phonglab
