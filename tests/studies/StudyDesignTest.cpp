// The designs against combinations written out by hand, and the sample design's draws against its
// definition (distinct, a subset of full, reproducible from the seed).

#include "studies/StudyDesign.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace periSlide;

namespace {

StudyDesign design(const std::string& text) { return StudyDesign::read(Dictionary::parse(text)); }

using Combos = std::vector<std::vector<std::size_t>>;

} // namespace

TEST(StudyDesign, FullIsEveryCombinationWithTheFirstFactorSlowest)
{
    const Combos expected = {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0, 1, 1}, {0, 2, 0}, {0, 2, 1},
                             {1, 0, 0}, {1, 0, 1}, {1, 1, 0}, {1, 1, 1}, {1, 2, 0}, {1, 2, 1}};
    EXPECT_EQ(design("design full;").combinations({2, 3, 2}), expected);
    EXPECT_EQ(design("").combinations({2, 3, 2}), expected); // full is the default
}

TEST(StudyDesign, ZipPairsTheLevelsInOrder)
{
    EXPECT_EQ(design("design zip;").combinations({3, 3}), (Combos{{0, 0}, {1, 1}, {2, 2}}));
}

TEST(StudyDesign, ZipOfFactorsWithDifferentLevelCountsIsAnError)
{
    try {
        design("design zip;").combinations({3, 2});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("as many levels (they have 3, 2)"), std::string::npos) << e.what();
        EXPECT_EQ(e.where().line, 1);
    }
}

TEST(StudyDesign, SampleDrawsDistinctCombinationsOfFullReproducibly)
{
    const StudyDesign d = design("design sample; sampleCoeffs { count 7; seed 3; }");
    const Combos full = design("").combinations({4, 5});
    const Combos s = d.combinations({4, 5});
    ASSERT_EQ(s.size(), 7u);
    std::set<std::vector<std::size_t>> seen(s.begin(), s.end());
    EXPECT_EQ(seen.size(), 7u);
    for (const auto& c : s) EXPECT_NE(std::find(full.begin(), full.end(), c), full.end());
    EXPECT_TRUE(std::is_sorted(s.begin(), s.end())) << "in the order of full";
    EXPECT_EQ(d.combinations({4, 5}), s);
    EXPECT_NE(design("design sample; sampleCoeffs { count 7; seed 4; }").combinations({4, 5}), s);
    // All of them: the sample is the full design.
    EXPECT_EQ(design("design sample; sampleCoeffs { count 20; }").combinations({4, 5}), full);
}

TEST(StudyDesign, SampleOfMoreThanThereAreIsAnError)
{
    EXPECT_THROW(design("design sample; sampleCoeffs { count 21; }").combinations({4, 5}), InputError);
    EXPECT_THROW(design("design sample; sampleCoeffs { count 0; }"), InputError);
    EXPECT_THROW(design("design sample;"), InputError); // no sampleCoeffs
    EXPECT_THROW(design("design full; sampleCoeffs { count 2; }"), InputError);
    EXPECT_THROW(design("design fractional;"), InputError);
}
