// Strict number parsing: the whole text, finite, no locale.
#include <gtest/gtest.h>

#include "scene/value_parsing.h"

namespace phonglab {
namespace {

TEST(ValueParsing, FiniteNumbers) {
    EXPECT_EQ(parseFinite("0.5"), 0.5);
    EXPECT_EQ(parseFinite("+2"), 2.0);
    EXPECT_EQ(parseFinite("-1e-3"), -1e-3);
    for (const char* bad :
         {"", "+", "nan", "inf", "-inf", "1e999", "1,5", "0.5 ", " 0.5", "1x", "++1"}) {
        EXPECT_FALSE(parseFinite(bad).has_value()) << "'" << bad << "'";
    }
}

TEST(ValueParsing, Lists) {
    const auto v = parseFiniteList("1,-2.5,3", 3);
    ASSERT_TRUE(v.has_value());
    EXPECT_EQ((*v)[1], -2.5);
    EXPECT_FALSE(parseFiniteList("1,2", 3).has_value());
    EXPECT_FALSE(parseFiniteList("1,2,3,", 3).has_value());
    EXPECT_FALSE(parseFiniteList(",1,2", 3).has_value());
    EXPECT_FALSE(parseFiniteList("1;2;3", 3).has_value());
}

TEST(ValueParsing, WholeNumbersAndSizes) {
    EXPECT_EQ(parseWholeNumber("42", 1, 100), 42);
    EXPECT_FALSE(parseWholeNumber("0", 1, 100).has_value());
    EXPECT_FALSE(parseWholeNumber("101", 1, 100).has_value());
    EXPECT_FALSE(parseWholeNumber("4.0", 1, 100).has_value());
    EXPECT_FALSE(parseWholeNumber("99999999999999999999", 1, 100).has_value());
    const auto s = parseSize("1920x1080");
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(s->width, 1920);
    EXPECT_EQ(s->height, 1080);
    EXPECT_FALSE(parseSize("1920X1080").has_value());
    EXPECT_FALSE(parseSize("x1080").has_value());
    EXPECT_FALSE(parseSize("1920x").has_value());
}

}  // namespace
}  // namespace phonglab
