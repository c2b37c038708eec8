// The shaders' named constants come from the C++ tables: each row's name in the shader's
// spelling, its value its place.
#include "render/shader_constants.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "lighting/mistake.h"
#include "lighting/term_view.h"

namespace phonglab {
namespace {

bool has(const std::vector<std::string>& d, const std::string& s) {
    return std::find(d.begin(), d.end(), s) != d.end();
}

TEST(ShaderConstants, EveryRowOfTheTablesIsADefineAtItsPlace) {
    EXPECT_EQ(constantName("VIEW_", "n-dot-l"), "VIEW_N_DOT_L");
    const std::vector<std::string> d = commonShaderDefines();
    EXPECT_TRUE(has(d, "LIGHT_POINT 0"));
    EXPECT_TRUE(has(d, "LIGHT_SPOT 2"));
    EXPECT_TRUE(has(d, "LOCATION_NORMAL 1"));
    for (std::size_t i = 0; i < kMistakeNames.size(); ++i) {
        EXPECT_TRUE(has(d, constantName("MISTAKE_", kMistakeNames[i]) + " " + std::to_string(i)));
    }
    for (std::size_t i = 0; i < kTermViewNames.size(); ++i) {
        EXPECT_TRUE(has(d, constantName("VIEW_", kTermViewNames[i]) + " " + std::to_string(i)));
    }
    EXPECT_TRUE(has(d, "MISTAKE_VIEW_POS_ORIGIN 8"));
    EXPECT_TRUE(has(d, "VIEW_CLIP 7"));
}

}  // namespace
}  // namespace phonglab
