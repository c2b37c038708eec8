// UniformBuffer<T>: one std140 block's GL buffer, bound to its binding point, filled from T.
#pragma once

#include <algorithm>
#include <cstddef>
#include <type_traits>

#include "gl/gl_object.h"

namespace phonglab::gl {

template <typename Block>
class UniformBuffer {
    static_assert(std::is_trivially_copyable_v<Block>, "a std140 block is plain bytes");

  public:
    explicit UniformBuffer(GLuint binding) : buffer_(makeBuffer()), binding_(binding) {
        glBindBuffer(GL_UNIFORM_BUFFER, buffer_.id());
        glBufferData(GL_UNIFORM_BUFFER, sizeof(Block), nullptr, GL_DYNAMIC_DRAW);
        glBindBuffer(GL_UNIFORM_BUFFER, 0);
    }

    // Uploads the block and binds the buffer to its binding point for the draws that follow.
    void upload(const Block& block) const { upload(block, sizeof(Block)); }

    // Uploads the first `bytes` of the block (the rest keeps what it had) and binds it.
    void upload(const Block& block, std::size_t bytes) const {
        glBindBuffer(GL_UNIFORM_BUFFER, buffer_.id());
        glBufferSubData(GL_UNIFORM_BUFFER, 0,
                        static_cast<GLsizeiptr>(std::min(bytes, sizeof(Block))), &block);
        glBindBufferBase(GL_UNIFORM_BUFFER, binding_, buffer_.id());
    }

    GLuint binding() const { return binding_; }

  private:
    BufferName buffer_;
    GLuint binding_;
};

}  // namespace phonglab::gl
