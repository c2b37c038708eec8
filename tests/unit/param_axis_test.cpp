// --param lists, ranges and ramps: what they expand to and what they refuse.
#include "scene/param_axis.h"

#include <gtest/gtest.h>

#include "scene/usage_error.h"

namespace phonglab {
namespace {

using Values = std::vector<std::string>;

std::string refusal(const std::string& text) {
    try {
        (void)parseParamAxis(text, Scene{});
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

TEST(ParamAxis, AListIsTheValuesInOrder) {
    const ParamAxis a = parseParamAxis("shininess=2,4,8,256", Scene{});
    EXPECT_EQ(a.name, "shininess");
    EXPECT_EQ(a.flag, "--shininess");
    EXPECT_EQ(a.values, (Values{"2", "4", "8", "256"}));
    EXPECT_EQ(parseParamAxis("--shading=phong,gouraud", Scene{}).values,
              (Values{"phong", "gouraud"}));
}

TEST(ParamAxis, ARangeCountsFromAByStepUpToBWithoutDrift) {
    EXPECT_EQ(parseParamAxis("specular=0.1:0.5:0.1", Scene{}).values,
              (Values{"0.1", "0.2", "0.3", "0.4", "0.5"}));
    EXPECT_EQ(parseParamAxis("shininess=2:9:3", Scene{}).values, (Values{"2", "5", "8"}));
    EXPECT_EQ(parseParamAxis("ambient=1:1:1", Scene{}).values, (Values{"1"}));
}

TEST(ParamAxis, ValuesWithCommasOfTheirOwnAreSeparatedBySemicolons) {
    EXPECT_EQ(parseParamAxis("light-pos=1,0,2;0,1,2", Scene{}).values, (Values{"1,0,2", "0,1,2"}));
    EXPECT_EQ(parseParamAxis("light=point:position=1,1,1;directional", Scene{}).values,
              (Values{"point:position=1,1,1", "directional"}));
}

TEST(ParamAxis, EachValueIsCheckedByItsFlag) {
    EXPECT_NE(refusal("shininess=2,-1").find("--shininess \"-1\""), std::string::npos)
        << refusal("shininess=2,-1");
    EXPECT_NE(refusal("shading=phong,toon").find("--shading"), std::string::npos);
    EXPECT_NE(refusal("light-pos=1,0,2;1,0").find("--light-pos"), std::string::npos);
}

TEST(ParamAxis, BadShapesAreRefusedNamingParam) {
    for (const std::string bad :
         {"shininess", "=2", "shininess=", "shininess=2,,4", "shininess=8:2:1", "shininess=1:8:0",
          "shininess=1:8:x", "no-such=1", "no-light-cube=1", "shininess=1:1000:1"}) {
        const std::string message = refusal(bad);
        EXPECT_EQ(message.rfind("--param", 0), 0u) << bad << ": " << message;
    }
    EXPECT_NE(refusal("no-such=1").find("shininess"), std::string::npos)
        << "the message lists the names there are";
}

TEST(ParamRamp, GoesFromAToBComponentByComponentAndHitsTheEndsExactly) {
    const ParamRamp s = parseParamRamp("shininess=2:258", Scene{});
    EXPECT_EQ(s.textAt(0.0), "2");
    EXPECT_EQ(s.textAt(0.5), "130");
    EXPECT_EQ(s.textAt(1.0), "258");
    const ParamRamp c = parseParamRamp("light-color=1,1,1:1,0.2,0", Scene{});
    EXPECT_EQ(c.textAt(0.5), "1,0.6,0.5");
    EXPECT_EQ(c.textAt(1.0), "1,0.2,0");
}

TEST(ParamRamp, RefusesWhatCannotBeInterpolatedAndBadEnds) {
    for (const std::string bad : {"mesh=cube:sphere", "shading=phong:gouraud", "shininess=2",
                                  "shininess=2:3:4", "shininess=2:-1", "light-pos=1,0,0:1,0"}) {
        EXPECT_THROW((void)parseParamRamp(bad, Scene{}), UsageError) << bad;
    }
}

}  // namespace
}  // namespace phonglab
