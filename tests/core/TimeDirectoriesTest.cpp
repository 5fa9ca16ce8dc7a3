// Time directories: listed numerically (not alphabetically), selected as -time/-latestTime/-noZero
// say, and named with timePrecision significant digits.

#include "core/TimeDirectories.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

using namespace periSlide;

namespace {
std::vector<std::string> names(const std::vector<TimeDirectory>& ts)
{
    std::vector<std::string> out;
    for (const auto& t : ts) out.push_back(t.name);
    return out;
}
} // namespace

TEST(TimeDirectories, TimeNamesUseTimePrecision)
{
    EXPECT_EQ(timeName(0.0), "0");
    EXPECT_EQ(timeName(0.6), "0.6");
    EXPECT_EQ(timeName(1.2e-3 * 500), "0.6");
    EXPECT_EQ(timeName(1.2e-3 * 500 * 3), "1.8");
    EXPECT_EQ(timeName(38.4), "38.4");
    EXPECT_EQ(timeName(1.0 / 3.0, 3), "0.333");
    EXPECT_EQ(timeName(123456.7, 6), "123457");
    EXPECT_EQ(timeName(0.0012), "0.0012");
}

TEST(TimeDirectories, ListedInNumericOrderIgnoringOtherFolders)
{
    test::TemporaryDirectory dir;
    for (auto n : {"0", "10", "2", "0.5", "1e-3", "constant", "system", "VTK", "postProcessing"})
        std::filesystem::create_directory(dir.path() / n);
    dir.write("3", "a file, not a folder");
    EXPECT_EQ(names(listTimeDirectories(dir.path())), (std::vector<std::string>{"0", "1e-3", "0.5", "2", "10"}));
}

TEST(TimeDirectories, SelectionByRangesLatestAndNoZero)
{
    std::vector<TimeDirectory> all{{0, "0"}, {0.5, "0.5"}, {1, "1"}, {1.5, "1.5"}, {2, "2"}, {3, "3"}};
    TimeSelectOptions o;
    EXPECT_EQ(names(selectTimes(all, o)).size(), 6u);
    o.times = TimeSelection::parse("0.5:2");
    EXPECT_EQ(names(selectTimes(all, o)), (std::vector<std::string>{"0.5", "1", "1.5", "2"}));
    o.times = TimeSelection::parse(":1,3");
    EXPECT_EQ(names(selectTimes(all, o)), (std::vector<std::string>{"0", "0.5", "1", "3"}));
    o.times = TimeSelection::parse("1.5:");
    EXPECT_EQ(names(selectTimes(all, o)), (std::vector<std::string>{"1.5", "2", "3"}));
    o.noZero = true;
    o.times = TimeSelection::parse(":1");
    EXPECT_EQ(names(selectTimes(all, o)), (std::vector<std::string>{"0.5", "1"}));
    TimeSelectOptions latest;
    latest.latestTime = true;
    EXPECT_EQ(names(selectTimes(all, latest)), (std::vector<std::string>{"3"}));
    EXPECT_THROW(TimeSelection::parse("2:1"), Error);
    EXPECT_THROW(TimeSelection::parse("abc"), Error);
}

namespace {
// The gravity slope's old write times, 556 steps of 0.9 ms apart (0.5004, 1.0008, ...), in a case
// whose postProcessing/pdFoam/timeInfo gives that step (or none: `withStep` false).
struct OldGravitySlope {
    test::TemporaryDirectory dir;
    explicit OldGravitySlope(bool withStep)
    {
        std::filesystem::create_directory(dir.path() / "0");
        for (int k = 1; k <= 10; ++k) std::filesystem::create_directory(dir.path() / timeName(k * 556 * 9e-4));
        if (withStep) dir.write("postProcessing/pdFoam/timeInfo", "deltaT 9e-4;\nendTime 5;\n");
    }
    std::vector<std::string> select(const std::string& spec, bool noZero = false) const
    {
        TimeSelectOptions o;
        o.times = TimeSelection::parse(spec);
        o.noZero = noZero;
        return names(selectCaseTimes(dir.path(), o));
    }
};

std::string selectionError(const std::filesystem::path& root, const std::string& spec)
{
    TimeSelectOptions o;
    o.times = TimeSelection::parse(spec);
    try {
        selectCaseTimes(root, o);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}
} // namespace

TEST(TimeDirectories, TimeSelectsWithinHalfTheCaseStep)
{
    // Half a step is 0.45 ms: 0.5004 is 0.5 (0.4 ms off), 1.0008 is not 1 (0.8 ms off), and the
    // range 0.5:2 reaches 1.5012 but not 2.0016.
    OldGravitySlope slope(true);
    EXPECT_EQ(slope.select("0.5"), (std::vector<std::string>{"0.5004"}));
    EXPECT_EQ(slope.select("0.5:2"), (std::vector<std::string>{"0.5004", "1.0008", "1.5012"}));
    EXPECT_EQ(slope.select("0.5, 5.0042"), (std::vector<std::string>{"0.5004", "5.004"}));
    EXPECT_EQ(slope.select(":1"), (std::vector<std::string>{"0", "0.5004"}));
    EXPECT_EQ(slope.select(":1.0004"), (std::vector<std::string>{"0", "0.5004", "1.0008"}));
    EXPECT_EQ(slope.select("4.5:", true), (std::vector<std::string>{"4.5036", "5.004"}));
    const std::string error = selectionError(slope.dir.path(), "1");
    EXPECT_NE(error.find("tolerance half a step, 0.00045 s"), std::string::npos) << error;
    EXPECT_NE(error.find("it has 0 0.5004 1.0008 1.5012 2.0016"), std::string::npos) << error;
}

TEST(TimeDirectories, WithoutTheStepTheToleranceIsRelative)
{
    // 1e-6 of the time asked for: 5.004000001 is 5.004, 0.5 is not 0.5004.
    OldGravitySlope slope(false);
    EXPECT_EQ(slope.select("5.004000001"), (std::vector<std::string>{"5.004"}));
    const std::string error = selectionError(slope.dir.path(), "0.5");
    EXPECT_NE(error.find("-time selects no time directory"), std::string::npos) << error;
    EXPECT_NE(error.find("tolerance 1e-6 relative"), std::string::npos) << error;
    EXPECT_NE(error.find("it has 0 0.5004 1.0008 1.5012 2.0016 2.502 3.0024 3.5028 4.0032 4.5036 5.004"), std::string::npos) << error;
}

TEST(TimeDirectories, ALatestTimeOfACaseWithoutTimesIsAnError)
{
    test::TemporaryDirectory dir;
    std::filesystem::create_directory(dir.path() / "constant");
    TimeSelectOptions o;
    EXPECT_TRUE(selectCaseTimes(dir.path(), o).empty()); // no selection asked: nothing, no error
    o.latestTime = true;
    try {
        selectCaseTimes(dir.path(), o);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("it has none"), std::string::npos) << e.what();
    }
}
