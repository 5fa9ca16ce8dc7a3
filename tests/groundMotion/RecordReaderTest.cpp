// The record readers: every real file of ../shared/data/ground-motions against the NPTS, DT, PGA
// and metadata its SOURCES.md gives; the header variants; malformed files made from a real one.

#include "GroundMotionTestData.hpp"

#include "core/Error.hpp"
#include "groundMotion/GroundMotionSource.hpp"
#include "groundMotion/Integration.hpp"
#include "groundMotion/RecordReader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

using namespace periSlide;
using periSlide::test::TemporaryDirectory;

namespace {

std::string errorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

std::vector<std::string> lines(const std::string& text)
{
    std::vector<std::string> out;
    std::istringstream in(text);
    std::string l;
    while (std::getline(in, l)) out.push_back(l);
    return out;
}

std::string join(const std::vector<std::string>& ls, std::size_t count = std::string::npos)
{
    std::string s;
    for (std::size_t i = 0; i < ls.size() && i < count; ++i) s += ls[i] + "\n";
    return s;
}

} // namespace

TEST(RecordReader, EveryRealRecordMatchesSourcesTable)
{
    SKIP_WITHOUT_RECORDS();
    const auto dir = test::groundMotionDir();
    const auto rows = test::readSources(dir / "SOURCES.md");
    ASSERT_EQ(rows.size(), 12u) << "SOURCES.md lists 12 files";
    int peerFiles = 0;
    for (const auto& row : rows) {
        SCOPED_TRACE(row.file);
        if (row.file == "elCentro.AT2") continue; // not a PEER file: its own test below
        const GroundMotionRecord r = readPeerRecord(dir / row.file);
        ++peerFiles;
        EXPECT_EQ(static_cast<long>(r.values.size()), row.npts);
        EXPECT_DOUBLE_EQ(r.dt, row.dt);
        // SOURCES.md gives PGA = max |value| to 3 decimals: agreement within half a unit of the last.
        EXPECT_NEAR(peakAbsolute(r.values), row.pgaG, 0.0005 + 1e-12);
        EXPECT_EQ(r.units, "G");
        EXPECT_EQ(r.quantity, MotionQuantity::acceleration);
        EXPECT_EQ(r.event + ", " + r.date, row.earthquakeAndDate);
        EXPECT_EQ(r.station, row.station);
        EXPECT_EQ(r.component, row.component);
        EXPECT_EQ(r.format, "PEER NGA-West2");
        // In m/s^2 the PGA is the table's times g.
        EXPECT_NEAR(peakAbsolute(toAccelerogram(r).values), row.pgaG * 9.80665, 0.0005 * 9.80665 + 1e-9);
    }
    EXPECT_EQ(peerFiles, 11);
}

TEST(RecordReader, FilterPolesAfterDtAreKeptAsHeaderNote)
{
    SKIP_WITHOUT_RECORDS();
    const auto r = readPeerRecord(test::groundMotionDir() / "RSN1084_NORTHR_SCS052.AT2");
    EXPECT_NE(r.headerNote.find("4 POLE @    40.00000 HZ"), std::string::npos) << r.headerNote;
    const auto plain = readPeerRecord(test::groundMotionDir() / "RSN753_LOMAP_CLS000.AT2");
    EXPECT_TRUE(plain.headerNote.empty()) << plain.headerNote;
}

TEST(RecordReader, ElCentroIsRefusedAsPeerButReadsAsValueList)
{
    SKIP_WITHOUT_RECORDS();
    const auto file = test::groundMotionDir() / "elCentro.AT2";
    // Decision: elCentro.AT2 is not a PEER file (SOURCES.md); reading it as one is refused with a
    // message that names the file, line 1, and the way to read it anyway.
    const std::string msg = errorOf([&] { readPeerRecord(file); });
    EXPECT_NE(msg.find("elCentro.AT2:1:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not a PEER"), std::string::npos) << msg;
    EXPECT_NE(msg.find("valueList"), std::string::npos) << msg;
    // Through format auto (what a dictionary or -info does) the same refusal.
    EXPECT_NE(errorOf([&] { readGroundMotionFile(file); }).find("not a PEER"), std::string::npos);
    // As a value list (4 header lines, DT 0.02 s, g) it reads with SOURCES.md's NPTS and PGA.
    const auto r = readValueListRecord(file, 4, 0.02, "g");
    EXPECT_EQ(r.values.size(), 1559u);
    EXPECT_NEAR(peakAbsolute(r.values), 0.319, 0.0005 + 1e-12);
}

TEST(RecordReader, MalformedFilesFailWithFileAndLine)
{
    SKIP_WITHOUT_RECORDS();
    const std::string original = test::readText(test::groundMotionDir() / "RSN753_LOMAP_CLS000.AT2");
    const auto ls = lines(original);
    TemporaryDirectory tmp;

    // Truncated: the last 100 lines dropped.
    const auto truncated = tmp.write("truncated.AT2", join(ls, ls.size() - 100));
    std::string msg = errorOf([&] { readPeerRecord(truncated); });
    EXPECT_NE(msg.find("truncated.AT2:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("NPTS=7995"), std::string::npos) << msg;
    EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;

    // NPTS disagreeing with the values.
    auto wrong = ls;
    wrong[3] = std::regex_replace(wrong[3], std::regex("7995"), "7990");
    msg = errorOf([&] { readPeerRecord(tmp.write("npts.AT2", join(wrong))); });
    EXPECT_NE(msg.find("npts.AT2:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("NPTS=7990 but the file has 7995 values"), std::string::npos) << msg;

    // A letter among the numbers, on line 100 (0-based 99), second value.
    auto letter = ls;
    letter[99].replace(letter[99].find('E', 20), 1, "X");
    msg = errorOf([&] { readPeerRecord(tmp.write("letter.AT2", join(letter))); });
    EXPECT_NE(msg.find("letter.AT2:100:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected a number"), std::string::npos) << msg;

    // Empty file, and a blank one.
    msg = errorOf([&] { readPeerRecord(tmp.write("empty.AT2", "")); });
    EXPECT_NE(msg.find("empty.AT2:1:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("empty file"), std::string::npos) << msg;
    EXPECT_NE(errorOf([&] { readPeerRecord(tmp.write("blank.AT2", "\n  \n")); }).find("empty file"), std::string::npos);

    // No DT on line 4.
    auto noDt = ls;
    noDt[3] = "NPTS=   7995,";
    msg = errorOf([&] { readPeerRecord(tmp.write("nodt.AT2", join(noDt))); });
    EXPECT_NE(msg.find("nodt.AT2:4:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("no DT"), std::string::npos) << msg;

    // Header only.
    msg = errorOf([&] { readPeerRecord(tmp.write("header.AT2", join(ls, 4))); });
    EXPECT_NE(msg.find("no values"), std::string::npos) << msg;

    // The errors are InputErrors (an application turns them into a message and exit 1).
    EXPECT_THROW(readPeerRecord(truncated), InputError);
}

TEST(RecordReader, CrlfAndLfReadTheSame)
{
    const std::string lf = "PEER NGA STRONG MOTION DATABASE RECORD\nEvent-01, 1/2/2000, Some Station, 90\n"
                           "ACCELERATION TIME SERIES IN UNITS OF G\nNPTS=      7, DT=   .0100 SEC\n"
                           "   .1000000E-01  -.2000000E-01   .3000000E-01   .4000000E-01   .5000000E-01\n"
                           "  -.6000000E-01   .7000000E-01\n";
    std::string crlf;
    for (char c : lf) crlf += (c == '\n') ? std::string("\r\n") : std::string(1, c);
    TemporaryDirectory tmp;
    const auto a = readPeerRecord(tmp.write("lf.AT2", lf));
    const auto b = readPeerRecord(tmp.write("crlf.AT2", crlf));
    ASSERT_EQ(a.values.size(), 7u);
    EXPECT_EQ(a.values, b.values);
    EXPECT_EQ(b.component, "90");
    EXPECT_DOUBLE_EQ(b.values[6], 0.07);
    EXPECT_DOUBLE_EQ(b.dt, 0.01);
}

TEST(RecordReader, FortranDExponentInDtAndValues)
{
    // Fortran writes double precision as 0.1D-01; line 4's pattern took it, the values did not.
    const std::string text = "PEER NGA STRONG MOTION DATABASE RECORD\nEvent-01, 1/2/2000, Some Station, 90\n"
                             "ACCELERATION TIME SERIES IN UNITS OF G\nNPTS=      4, DT=   .1000D-01 SEC\n"
                             "   .1000000D-01  -.2000000d+00   3.0D0   .4000000E-01\n";
    TemporaryDirectory tmp;
    const auto r = readPeerRecord(tmp.write("d.AT2", text));
    EXPECT_DOUBLE_EQ(r.dt, 0.01);
    EXPECT_EQ(r.values, (std::vector<double>{0.01, -0.2, 3.0, 0.04}));
    // A D that is not an exponent is still not a number.
    EXPECT_NE(errorOf([&] { readPeerRecord(tmp.write("bad.AT2", std::regex_replace(text, std::regex("3.0D0"), "3.0D"))); })
                  .find("bad.AT2:5:"),
              std::string::npos);
}

TEST(RecordReader, OlderPeaHeaderAndNptsDtLine)
{
    // The pre-NGA PEER layout: banner with "PROCESSING BY PACIFIC ENGINEERING", "TIME HISTORY",
    // and line 4 as "n dt NPTS, DT".
    const std::string text = "PEER STRONG MOTION DATABASE RECORD. PROCESSING BY PACIFIC ENGINEERING.\n"
                             "IMPERIAL VALLEY 10/15/79 2316, EL CENTRO ARRAY #6, 230\n"
                             "ACCELERATION TIME HISTORY IN UNITS OF G\n"
                             "    6    0.01000    NPTS, DT\n"
                             "  .1E-01 .2E-01 .3E-01 .4E-01\n  .5E-01 .6E-01\n";
    TemporaryDirectory tmp;
    const auto r = readPeerRecord(tmp.write("old.AT2", text));
    EXPECT_EQ(r.format, "PEER (PEA)");
    EXPECT_EQ(r.values.size(), 6u);
    EXPECT_DOUBLE_EQ(r.dt, 0.01);
    EXPECT_EQ(r.event, "IMPERIAL VALLEY");
    EXPECT_EQ(r.date, "10/15/79 2316");
    EXPECT_EQ(r.station, "EL CENTRO ARRAY #6");
    EXPECT_EQ(r.component, "230");
}

TEST(RecordReader, VelocityRecordInCmPerSecondDifferentiates)
{
    // VT2 with v = 3 t cm/s: the acceleration is 0.03 m/s^2 everywhere.
    std::string text = "PEER NGA STRONG MOTION DATABASE RECORD\nE, 1/1/2000, S, 0\n"
                       "VELOCITY TIME SERIES IN UNITS OF CM/S\nNPTS=     50, DT=   .0200 SEC,\n";
    for (int i = 0; i < 50; ++i) text += std::to_string(3.0 * 0.02 * i) + (i % 5 == 4 ? "\n" : " ");
    TemporaryDirectory tmp;
    const auto r = readPeerRecord(tmp.write("v.VT2", text));
    EXPECT_EQ(r.quantity, MotionQuantity::velocity);
    const auto a = toAccelerogram(r);
    for (double x : a.values) EXPECT_NEAR(x, 0.03, 1e-9);
}

TEST(RecordReader, TwoColumnFileWithUnitsKey)
{
    TemporaryDirectory tmp;
    const auto f = tmp.write("motion.txt", "# t a\n0 10\n0.01 -20 // a comment\n\n0.02 30\n");
    const auto r = readGroundMotionFile(f, "auto", "cm/s^2");
    EXPECT_EQ(r.format, "two-column");
    EXPECT_DOUBLE_EQ(r.dt, 0.01);
    const auto a = toAccelerogram(r);
    ASSERT_EQ(a.size(), 3u);
    EXPECT_DOUBLE_EQ(a.values[1], -0.2);
    // Units are required for such files, and checked.
    EXPECT_NE(errorOf([&] { readGroundMotionFile(f); }).find("units"), std::string::npos);
    EXPECT_NE(errorOf([&] { readGroundMotionFile(f, "auto", "furlongs"); }).find("furlongs"), std::string::npos);
    // Uneven times are refused.
    const auto uneven = tmp.write("uneven.txt", "0 1\n0.01 2\n0.03 3\n");
    EXPECT_NE(errorOf([&] { readGroundMotionFile(uneven, "twoColumn", "g"); }).find("evenly spaced"), std::string::npos);
}

TEST(RecordReader, MalformedTwoColumnFilesNameTheirLine)
{
    // Each error of a two-column file names the file, the offending line (1-based, counting
    // comments and blank lines, not always line 1) and what was found (an uneven step as the step
    // found there, not the mean step).
    TemporaryDirectory tmp;
    const std::string head = "# time (s)  acceleration (g)\n0.00 0.1\n\n0.01 0.2 // comment\n";
    struct Case {
        const char* name;
        std::string text;
        std::string where, what;
    };
    const Case cases[] = {
        {"letter.txt", head + "0.02 0.3\n0.03 0.x4\n", "letter.txt:6:6", "'0.x4'"},
        {"oneColumn.txt", head + "0.02\n", "oneColumn.txt:5:", "found 1"},
        {"threeColumns.txt", head + "0.02 0.3 7\n", "threeColumns.txt:5:", "found 3"},
        {"uneven.txt", head + "0.02 0.3\n0.04 0.4\n0.05 0.5\n", "uneven.txt:6:", "is 0.02 s, the first rows' step is 0.01 s"},
        {"backwards.txt", head + "0.02 0.3\n0.015 0.4\n", "backwards.txt:6:", "0.015 s follows 0.02 s (line 5)"},
        {"oneRow.txt", "# only one\n0 1\n", "oneRow.txt:2:", "at least two rows, found 1"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const auto f = tmp.write(c.name, c.text);
        try {
            (void)readTwoColumnRecord(f, "g");
            ADD_FAILURE() << "expected an InputError";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(c.where), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(c.what), std::string::npos) << e.what();
        }
    }
    // The well-formed head reads, with dt from its times.
    const auto good = readTwoColumnRecord(tmp.write("good.txt", head + "0.02 0.3\n"), "g");
    EXPECT_EQ(good.values, (std::vector<double>{0.1, 0.2, 0.3}));
    EXPECT_DOUBLE_EQ(good.dt, 0.01);
}

TEST(Units, FactorsToSI)
{
    EXPECT_DOUBLE_EQ(unitFactorToSI("G", MotionQuantity::acceleration), 9.80665); // standard gravity
    EXPECT_DOUBLE_EQ(unitFactorToSI("gal", MotionQuantity::acceleration), 0.01);
    EXPECT_DOUBLE_EQ(unitFactorToSI("cm/s/s", MotionQuantity::acceleration), 0.01);
    EXPECT_DOUBLE_EQ(unitFactorToSI("CM/S", MotionQuantity::velocity), 0.01);
    EXPECT_DOUBLE_EQ(unitFactorToSI("cm", MotionQuantity::displacement), 0.01);
    EXPECT_THROW(unitFactorToSI("cm", MotionQuantity::acceleration), Error);
}
