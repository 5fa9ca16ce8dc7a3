// constant/peridynamicProperties gives the horizon either as a length (`horizon`, metres: a fixed
// physical horizon whatever the spacing, for m-convergence) or as a multiple of the spacing
// (`horizonFactor`), not both; each is range-checked with the file and line of the value.

#include "PropertiesError.hpp"

#include <gtest/gtest.h>

using namespace periSlide;

namespace {

PeridynamicProperties read(const std::string& text, double dx)
{
    return PeridynamicProperties::read(Dictionary::parse(text, "constant/peridynamicProperties"), dx);
}

} // namespace

TEST(HorizonKey, AHorizonInMetresIsTheSameAtEverySpacing)
{
    // delta = 1.47 m at m = 2, 3, 4 (the softening study's spacings): the factor is delta / dx.
    for (const double dx : {0.735, 0.49, 0.3675}) {
        const PeridynamicProperties p = read("horizon 1.47;", dx);
        EXPECT_DOUBLE_EQ(p.horizon, 1.47);
        EXPECT_DOUBLE_EQ(p.horizonFactor, 1.47 / dx);
    }
    const PeridynamicProperties f = read("horizonFactor 4;", 0.3675);
    EXPECT_DOUBLE_EQ(f.horizon, 1.47);
    EXPECT_DOUBLE_EQ(read("", 0.49).horizon, 3 * 0.49); // the default factor 3
}

TEST(HorizonKey, BothKeysOrAHorizonBelowOneSpacingAreRefusedAtTheValue)
{
    const std::string both = test::peridynamicPropertiesError("horizonFactor 3;\nhorizon 1.47;\n", 0.49);
    EXPECT_NE(both.find("peridynamicProperties:2"), std::string::npos) << both;
    EXPECT_NE(both.find("not both"), std::string::npos) << both;
    const std::string small = test::peridynamicPropertiesError("m1 3;\nhorizon 0.3;\n", 0.49);
    EXPECT_NE(small.find("peridynamicProperties:2"), std::string::npos) << small;
    EXPECT_NE(small.find("at least one lattice spacing"), std::string::npos) << small;
    const std::string negative = test::peridynamicPropertiesError("horizon -1;\n", 0.49);
    EXPECT_NE(negative.find("peridynamicProperties:1"), std::string::npos) << negative;
    EXPECT_NE(negative.find("horizon"), std::string::npos) << negative;
    EXPECT_TRUE(test::peridynamicPropertiesError("horizon 0.49;\n", 0.49).empty()) << "one spacing is allowed";
}
