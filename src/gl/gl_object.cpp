// glGen* wrappers.
#include "gl/gl_object.h"

namespace phonglab::gl {

namespace {
template <typename Name, typename Gen>
Name generate(Gen gen) {
    GLuint id = 0;
    gen(1, &id);
    return Name(id);
}
}  // namespace

BufferName makeBuffer() {
    return generate<BufferName>([](GLsizei n, GLuint* ids) { glGenBuffers(n, ids); });
}
VertexArrayName makeVertexArray() {
    return generate<VertexArrayName>([](GLsizei n, GLuint* ids) { glGenVertexArrays(n, ids); });
}
RenderbufferName makeRenderbuffer() {
    return generate<RenderbufferName>([](GLsizei n, GLuint* ids) { glGenRenderbuffers(n, ids); });
}
FramebufferName makeFramebuffer() {
    return generate<FramebufferName>([](GLsizei n, GLuint* ids) { glGenFramebuffers(n, ids); });
}
TextureName makeTexture() {
    return generate<TextureName>([](GLsizei n, GLuint* ids) { glGenTextures(n, ids); });
}
QueryName makeQuery() {
    return generate<QueryName>([](GLsizei n, GLuint* ids) { glGenQueries(n, ids); });
}

}  // namespace phonglab::gl
