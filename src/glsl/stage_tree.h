// One stage's glslang tree, kept alive for the walks of src/glsl (the assignments, the printer):
// only src/glsl includes this, the rest of phonglab sees glsl_tree.h and glsl_printer.h.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ShaderLang.h>

#include "glsl/glsl_tree.h"

namespace phonglab::glsl {

struct StageTree::Parsed {
    std::unique_ptr<glslang::TShader> shader;
    glslang::TIntermediate* intermediate() const { return shader->getIntermediate(); }
    TIntermNode* root() const {
        glslang::TIntermediate* i = intermediate();
        return i != nullptr ? i->getTreeRoot() : nullptr;
    }
};

// glslang allocates from a pool of the thread's, which a TShader sets as it parses and frees
// with itself: a walk of a kept tree (its traverser's path, the types it copies) runs in a pool
// of its own, which this sets for its lifetime.
class PoolScope {
  public:
    PoolScope() : previous_(&glslang::GetThreadPoolAllocator()) {
        glslang::SetThreadPoolAllocator(&pool_);
    }
    ~PoolScope() { glslang::SetThreadPoolAllocator(previous_); }
    PoolScope(const PoolScope&) = delete;
    PoolScope& operator=(const PoolScope&) = delete;

  private:
    glslang::TPoolAllocator pool_;
    glslang::TPoolAllocator* previous_;
};

// The GLSL spelling of a type without its array sizes: "float", "vec3", "mat3", a struct's name.
std::string typeName(const glslang::TType& t);

// A function's name without glslang's mangled parameter list: "calcLight(vf3;" is "calcLight".
std::string functionName(const glslang::TIntermAggregate& f);

}  // namespace phonglab::glsl
