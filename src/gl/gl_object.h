// GlObject: a move-only owner of one GL name, deleted when it goes out of scope.
#pragma once

#include <utility>

#include "gl/gl_api.h"

namespace phonglab::gl {

// Traits supplies `static void destroy(GLuint)`. A GL name of 0 means "nothing owned".
template <typename Traits>
class GlObject {
  public:
    GlObject() = default;
    explicit GlObject(GLuint id) noexcept : id_(id) {}
    ~GlObject() { reset(); }

    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;
    GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }

    GLuint id() const noexcept { return id_; }
    explicit operator bool() const noexcept { return id_ != 0; }

    void reset() noexcept {
        if (id_ != 0) Traits::destroy(id_);
        id_ = 0;
    }

  private:
    GLuint id_ = 0;
};

struct BufferTraits {
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct RenderbufferTraits {
    static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
struct FramebufferTraits {
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct ShaderTraits {
    static void destroy(GLuint id) { glDeleteShader(id); }
};
struct ProgramTraits {
    static void destroy(GLuint id) { glDeleteProgram(id); }
};
struct QueryTraits {
    static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};
struct TextureTraits {
    static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};

using BufferName = GlObject<BufferTraits>;
using VertexArrayName = GlObject<VertexArrayTraits>;
using RenderbufferName = GlObject<RenderbufferTraits>;
using FramebufferName = GlObject<FramebufferTraits>;
using ShaderName = GlObject<ShaderTraits>;
using ProgramName = GlObject<ProgramTraits>;
using QueryName = GlObject<QueryTraits>;
using TextureName = GlObject<TextureTraits>;

// glGen* for one object, wrapped so callers never hold a raw name.
BufferName makeBuffer();
VertexArrayName makeVertexArray();
RenderbufferName makeRenderbuffer();
FramebufferName makeFramebuffer();
QueryName makeQuery();
TextureName makeTexture();

}  // namespace phonglab::gl
