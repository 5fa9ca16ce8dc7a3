// Write times named with too few digits would share a folder: the solver raises timePrecision to
// the least that tells them apart (as OpenFOAM does). The expected precisions are worked out by
// hand from the times' decimal expansions.

#include "peridynamics/WriteTimeNames.hpp"

#include "core/Dictionary.hpp"

#include <gtest/gtest.h>

using namespace periSlide;

namespace {
SolverSettings settings(const std::string& text) { return SolverSettings::read(Dictionary::parse(text, "system/controlDict")); }
} // namespace

TEST(WriteTimeNames, EnoughDigitsAreKeptAsTheyAre)
{
    // 0.005, 0.01, ..., 0.03: 0.015 needs two significant digits.
    const auto s = settings("endTime 0.03; writeControl timeStep; writeInterval 5;");
    const auto p = distinctTimeNamePrecision(s, 1e-3, 2);
    EXPECT_EQ(p.precision, 2);
    EXPECT_TRUE(p.note.empty());
    EXPECT_EQ(distinctTimeNamePrecision(s, 1e-3, 6).precision, 6);
}

TEST(WriteTimeNames, TooFewDigitsAreRaisedToTheLeastThatTellsTheTimesApart)
{
    const auto s = settings("endTime 0.03; writeControl timeStep; writeInterval 5;");
    const auto p = distinctTimeNamePrecision(s, 1e-3, 1);
    EXPECT_EQ(p.precision, 2); // at one digit 0.015 -> 0.01 or 0.02, a neighbour's name
    EXPECT_NE(p.note.find("timePrecision raised from 1 to 2"), std::string::npos) << p.note;
    // 100 s written every 1e-4 s: 99.9999 and 100.0001 need 7 digits (6 gives 100 for both).
    const auto longRun = settings("endTime 100.001; writeControl runTime; writeInterval 1e-4;");
    EXPECT_EQ(distinctTimeNamePrecision(longRun, 1e-4, 6).precision, 7);
}

TEST(WriteTimeNames, TheLastShortStepIsAWriteTimeToo)
{
    // Steps of 0.4 s, written every step: 0.4, 0.8 and the end after a short last step. At one
    // digit an end at 1.01 is "1", apart from "0.8"; an end at 0.81 is "0.8" too: two digits.
    EXPECT_EQ(distinctTimeNamePrecision(settings("endTime 1.01; writeControl timeStep; writeInterval 1;"), 0.4, 1).precision, 1);
    EXPECT_EQ(distinctTimeNamePrecision(settings("endTime 0.81; writeControl timeStep; writeInterval 1;"), 0.4, 1).precision, 2);
}
