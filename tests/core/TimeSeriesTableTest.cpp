// The ground-motion table: linear interpolation between rows, zero outside, and the file
// round-trip; rows out of order are an error naming the file.

#include "core/TimeSeriesTable.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

using namespace periSlide;

TEST(TimeSeriesTable, InterpolatesLinearlyAndIsZeroAfterTheEnd)
{
    TimeSeriesTable a({0.0, 1.0, 3.0}, {0.0, 2.0, -2.0});
    EXPECT_DOUBLE_EQ(a(0.5), 1.0);
    EXPECT_DOUBLE_EQ(a(2.0), 0.0);
    EXPECT_DOUBLE_EQ(a(2.5), -1.0);
    EXPECT_DOUBLE_EQ(a(1.0), 2.0);
    EXPECT_DOUBLE_EQ(a(3.5), 0.0);  // the record has ended
    EXPECT_DOUBLE_EQ(a(-0.1), 0.0);
    EXPECT_DOUBLE_EQ(a(0.25), 0.5); // going back in time still finds the right interval
    EXPECT_THROW(TimeSeriesTable({0.0, 0.0}, {1.0, 2.0}), Error);
}

TEST(TimeSeriesTable, FileRoundTrip)
{
    test::TemporaryDirectory dir;
    TimeSeriesTable a({0.0, 0.01, 0.02}, {0.0, 1.25, -3.5});
    a.description = "synthetic test";
    a.write(dir.path() / "groundMotion");
    auto b = TimeSeriesTable::read(dir.path() / "groundMotion");
    EXPECT_EQ(b.times(), a.times());
    EXPECT_EQ(b.values(), a.values());
    EXPECT_EQ(b.direction, Vector3::UnitX());
    EXPECT_EQ(b.description, "synthetic test");

    auto bad = dir.write("bad", "FoamFile { class timeSeriesTable; }\nvalues 2((0 1) (0 2));\n");
    try {
        TimeSeriesTable::read(bad);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad:2:1"), std::string::npos) << e.what();
    }
}

// The ordering check compares neighbours, so that a NaN passed it in a table of one row; a NaN
// direction passed `|norm - 1| > 1e-6` (false for NaN). Both are refused now.
TEST(TimeSeriesTable, NonFiniteRowsAreRefusedEvenInATableOfOneRow)
{
    EXPECT_THROW(TimeSeriesTable({std::nan("")}, {1.0}), Error);
    EXPECT_THROW(TimeSeriesTable({0.0}, {std::nan("")}), Error);
    EXPECT_THROW(TimeSeriesTable({0.0, 1.0}, {0.0, INFINITY}), Error);
    EXPECT_NO_THROW(TimeSeriesTable({0.5}, {1.0}));
}

// From a file, a NaN is refused where the number is read (core/Dictionary), with the file and line.
TEST(TimeSeriesTable, NonFiniteTimeOrDirectionInTheFileIsRefusedWithFileAndLine)
{
    test::TemporaryDirectory dir;
    const auto oneRow = dir.write("oneRow", "FoamFile { class timeSeriesTable; }\nvalues 1((nan 1));\n");
    const auto direction = dir.write("direction", "FoamFile { class timeSeriesTable; }\ndirection (nan 0 0);\nvalues 1((0 1));\n");
    const auto notUnit = dir.write("notUnit", "FoamFile { class timeSeriesTable; }\ndirection (1e200 1e200 0);\nvalues 1((0 1));\n");
    for (const auto& [file, where] : {std::pair{oneRow, "oneRow:2:"}, std::pair{direction, "direction:2:"}, std::pair{notUnit, "notUnit:2:"}}) {
        try {
            TimeSeriesTable::read(file);
            ADD_FAILURE() << file << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
        }
    }
}
