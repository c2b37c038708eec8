// A real headless GL context for each GL test (Mesa llvmpipe here, the GPU where there is one).
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "platform/headless_context.h"

namespace phonglab::test {

class GlTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (!context_) context_ = std::make_unique<HeadlessContext>();
    }
    static void TearDownTestSuite() { context_.reset(); }
    static inline std::unique_ptr<HeadlessContext> context_;
};

template <typename Param>
class GlTestWithParam : public GlTest, public ::testing::WithParamInterface<Param> {};

// The same on an OpenGL ES 3.0 context: WebGL2's API, what the web page's renderer meets.
class EsGlTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (!context_) context_ = std::make_unique<HeadlessContext>(GlApi::Es3);
    }
    static void TearDownTestSuite() { context_.reset(); }
    static inline std::unique_ptr<HeadlessContext> context_;
};

template <typename Param>
class EsGlTestWithParam : public EsGlTest, public ::testing::WithParamInterface<Param> {};

}  // namespace phonglab::test
