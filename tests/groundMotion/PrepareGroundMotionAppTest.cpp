// prepareGroundMotion end to end: the tutorial's dictionary, a real record, -info, suite mode and
// a typo, checked through what it writes (read back with core's TimeSeriesTable and Dictionary).

#include "GroundMotionTestData.hpp"

#include "core/FoamFile.hpp"
#include "core/TimeSeriesTable.hpp"

#include "core/GnuplotFigure.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>

using namespace periSlide;
using periSlide::test::TemporaryDirectory;

namespace {

struct RunResult {
    int status = -1;
    std::string output;
};

RunResult run(const std::string& arguments, const std::filesystem::path& logDir)
{
    const auto log = logDir / "log.prepareGroundMotion";
    const std::string cmd = std::string("'") + PREPARE_GROUND_MOTION_EXE + "' " + arguments + " > '" + log.string() + "' 2>&1";
    const int raw = std::system(cmd.c_str());
    RunResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.output = test::readText(log);
    return r;
}

double peak(const std::vector<double>& x)
{
    double m = 0;
    for (double v : x) m = std::max(m, std::abs(v));
    return m;
}

/// Velocity and displacement at the table's end time: exact integrals of the piecewise-linear table.
std::pair<double, double> endVelocityAndDisplacement(const TimeSeriesTable& table)
{
    double v = 0, d = 0;
    for (std::size_t i = 1; i < table.times().size(); ++i) {
        const double h = table.times()[i] - table.times()[i - 1], a0 = table.values()[i - 1], a1 = table.values()[i];
        d += v * h + h * h * (2 * a0 + a1) / 6.0;
        v += 0.5 * h * (a0 + a1);
    }
    return {v, d};
}

} // namespace

TEST(PrepareGroundMotionApp, TutorialDictionaryWritesTheSolverInput)
{
    TemporaryDirectory tmp;
    const auto dict = test::sourceDir() / "tutorials/landslide/seismicSlope/system/prepareGroundMotionDict";
    ASSERT_TRUE(std::filesystem::exists(dict)) << dict;
    std::filesystem::create_directories(tmp.path() / "system");
    std::filesystem::copy_file(dict, tmp.path() / "system/prepareGroundMotionDict");
    const RunResult r = run("-case '" + tmp.path().string() + "'", tmp.path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("constant/groundMotion"), std::string::npos) << r.output;

    const TimeSeriesTable table = TimeSeriesTable::read(tmp.path() / "constant/groundMotion");
    // PGA 0.3 g on the solver's series; the file keeps 10 significant digits.
    EXPECT_NEAR(peak(table.values()), 0.3 * 9.80665, 1e-8);
    ASSERT_GT(table.times().size(), 2u);
    EXPECT_NEAR(table.times()[1] - table.times()[0], 1.2e-3, 1e-12);
    EXPECT_GE(table.endTime(), 40.0);
    // A 20 s motion padded with zeros to 40 s, and zero after the table (TimeSeriesTable's rule).
    for (std::size_t i = 0; i < table.times().size(); ++i) {
        if (table.times()[i] > 20.01) {
            ASSERT_EQ(table.values()[i], 0.0) << table.times()[i];
        }
    }
    EXPECT_EQ(table(45.0), 0.0);
    EXPECT_EQ(table.direction, Vector3(1, 0, 0));
    // The ground ends at rest and in place (the filter and resampling after the baseline step must
    // not put a drift back). The exact integrals of the piecewise-linear table; the file keeps 10
    // significant digits (errors <= 1.5e-9 m/s^2 a sample, bounded in the sums by 40 s x 1.5e-9 =
    // 6e-8 m/s and 40^2/2 x 1.5e-9 = 1.2e-6 m, random in practice and far smaller): 1e-6 m/s, 1e-5 m.
    const auto [vEnd, dEnd] = endVelocityAndDisplacement(table);
    std::cout << "tutorial constant/groundMotion at " << table.endTime() << " s: v " << vEnd << " m/s, d " << dEnd << " m\n";
    EXPECT_NEAR(vEnd, 0.0, 1e-6);
    EXPECT_NEAR(dEnd, 0.0, 1e-5);
    EXPECT_NE(table.description.find("body force"), std::string::npos) << table.description;
    EXPECT_NE(table.description.find("frame of the moving base"), std::string::npos);
    EXPECT_NE(table.description.find("zero after"), std::string::npos);
    EXPECT_NE(table.description.find("seed 2"), std::string::npos);
    EXPECT_NE(table.description.find("PGA 0.3 g"), std::string::npos);

    const auto out = tmp.path() / "postProcessing/groundMotion";
    for (const char* f : {"timeHistory", "responseSpectrum", "fourierSpectrum", "summary"})
        EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
    const Dictionary summary = readDictionaryFile(out / "summary");
    EXPECT_NEAR(summary.subDict("intensityMeasures").get<double>("PGA_g"), 0.3, 1e-9);
    // The tutorial's motion stands for a non-pulse record (the paper's RSN 162).
    EXPECT_EQ(summary.subDict("pulse").get<std::string>("class"), "non-pulse");
    if (gnuplotAvailable()) {
        EXPECT_GT(std::filesystem::file_size(out / "groundMotion.png"), 10000u);
    }
}

TEST(PrepareGroundMotionApp, RealRecordProcessedAndScaled)
{
    SKIP_WITHOUT_RECORDS();
    TemporaryDirectory tmp;
    const auto record = test::groundMotionDir() / "RSN1044_NORTHR_NWH360.AT2";
    tmp.write("system/prepareGroundMotionDict",
              "FoamFile { version 2.0; format ascii; class dictionary; object prepareGroundMotionDict; }\n"
              "motion record;\nrecord { file \"" + record.string() + "\"; }\n"
              "direction (0 0 1);\n"
              "processing { taper 0.05; baseline polynomial; baselineOrder 4;\n"
              "  filter { type bandPass; lowCorner 0.1; highCorner 20; order 4; }\n"
              "  deltaT controlDict; scaleTo PGA; targetPGA 0.4; endTime 60; }\n"
              "analysis { plot false; }\n");
    tmp.write("system/controlDict", "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
                                    "deltaT 0.005;\n");
    const RunResult r = run("-case '" + tmp.path().string() + "'", tmp.path());
    ASSERT_EQ(r.status, 0) << r.output;
    const TimeSeriesTable table = TimeSeriesTable::read(tmp.path() / "constant/groundMotion");
    EXPECT_NEAR(peak(table.values()), 0.4 * 9.80665, 1e-8);
    EXPECT_NEAR(table.times()[1], 0.005, 1e-12); // from controlDict
    EXPECT_EQ(table.direction, Vector3(0, 0, 1));
    EXPECT_NE(table.description.find("RSN1044_NORTHR_NWH360.AT2"), std::string::npos);
    EXPECT_NE(table.description.find("Newhall - Fire Sta"), std::string::npos);
    EXPECT_NE(table.description.find("polynomial"), std::string::npos);
    // At rest and in place at 60 s (no drift put back after the baseline step); file precision as in the tutorial test (60 s: 9e-8 m/s, 2.7e-6 m worst case).
    const auto [vEnd, dEnd] = endVelocityAndDisplacement(table);
    std::cout << "RSN1044 constant/groundMotion at " << table.endTime() << " s: v " << vEnd << " m/s, d " << dEnd << " m\n";
    EXPECT_NEAR(vEnd, 0.0, 1e-6);
    EXPECT_NEAR(dEnd, 0.0, 1e-5);
}

TEST(PrepareGroundMotionApp, OrientationPartnerGivesThePulseOfThePair)
{
    SKIP_WITHOUT_RECORDS();
    TemporaryDirectory tmp;
    const auto dir = test::groundMotionDir();
    tmp.write("system/prepareGroundMotionDict",
              "FoamFile { version 2.0; format ascii; class dictionary; object prepareGroundMotionDict; }\n"
              "motion record;\nrecord { file \"" + (dir / "RSN753_LOMAP_CLS000.AT2").string() + "\"; orientationPartner \"" +
                  (dir / "RSN753_LOMAP_CLS090.AT2").string() + "\"; }\n"
              "direction (1 0 0);\nprocessing { scaleTo PGA; targetPGA 0.3; }\nanalysis { plot false; }\n");
    const RunResult r = run("-case '" + tmp.path().string() + "'", tmp.path());
    ASSERT_EQ(r.status, 0) << r.output;
    const Dictionary summary = readDictionaryFile(tmp.path() / "postProcessing/groundMotion/summary");
    ASSERT_TRUE(summary.found("pulseStrongestOrientation")) << r.output;
    const Dictionary& o = summary.subDict("pulseStrongestOrientation");
    EXPECT_EQ(o.get<std::string>("partner"), "RSN753_LOMAP_CLS090.AT2");
    // Table 3 lists RSN 753 as non-pulse (PulseClassifier.RealRecordPairs checks the pairs).
    EXPECT_EQ(o.get<std::string>("class"), "non-pulse");
    const double angle = o.get<double>("angleDeg");
    EXPECT_GE(angle, 0.0);
    EXPECT_LT(angle, 180.0);
}

TEST(PrepareGroundMotionApp, InfoPrintsOneLinePerRecordAndFlagsBadOnes)
{
    SKIP_WITHOUT_RECORDS();
    TemporaryDirectory tmp;
    const auto dir = test::groundMotionDir();
    const RunResult ok = run("-info '" + (dir / "Rinaldi228.AT2").string() + "' '" + (dir / "RSN753_LOMAP_CLS000.AT2").string() + "'",
                             tmp.path());
    ASSERT_EQ(ok.status, 0) << ok.output;
    EXPECT_NE(ok.output.find("Rinaldi228.AT2 | Northridge-01, 1/17/1994, Rinaldi Receiving Sta, 228 | 1991 0.01 | 0.874"),
              std::string::npos)
        << ok.output;
    EXPECT_NE(ok.output.find("RSN753_LOMAP_CLS000.AT2 | Loma Prieta"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(tmp.path() / "constant")); // no case touched
    const RunResult bad = run("-info '" + (dir / "elCentro.AT2").string() + "'", tmp.path());
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.output.find("elCentro.AT2 | ERROR"), std::string::npos) << bad.output;
}

TEST(PrepareGroundMotionApp, SuiteOfPulseLikeAndNonPulseSyntheticMotions)
{
    TemporaryDirectory tmp;
    const std::string dict =
        "FoamFile { version 2.0; format ascii; class dictionary; object prepareGroundMotionDict; }\n"
        "direction (1 0 0);\n"
        "processing { scaleTo PGA; targetPGA 0.2; }\n"
        "analysis { plot false; pulseIdentification false; }\n"
        "suite\n{\n"
        "    pulseLike { model pulse; count 3; firstSeed 5; duration 15; deltaT 0.01; background 0.1; frequency (0.4 1.0); }\n"
        "    nonPulse  { model stochastic; count 2; duration 15; deltaT 0.01; }\n"
        "}\n";
    tmp.write("system/prepareGroundMotionDict", dict);
    const RunResult r = run("-case '" + tmp.path().string() + "'", tmp.path());
    ASSERT_EQ(r.status, 0) << r.output;
    std::set<std::string> frequencies;
    for (const std::string name : {"pulseLike-seed5", "pulseLike-seed6", "pulseLike-seed7", "nonPulse-seed1", "nonPulse-seed2"}) {
        SCOPED_TRACE(name);
        const TimeSeriesTable t = TimeSeriesTable::read(tmp.path() / "constant/groundMotions" / name);
        EXPECT_NEAR(peak(t.values()), 0.2 * 9.80665, 1e-8);
        EXPECT_TRUE(std::filesystem::exists(tmp.path() / "postProcessing/groundMotion" / name / "summary"));
        const auto at = t.description.find("fP ");
        if (name.rfind("pulseLike", 0) == 0) {
            ASSERT_NE(at, std::string::npos) << t.description;
            const double fP = std::stod(t.description.substr(at + 3));
            EXPECT_GE(fP, 0.4);
            EXPECT_LE(fP, 1.0);
            frequencies.insert(t.description.substr(at, 12));
        }
    }
    EXPECT_EQ(frequencies.size(), 3u); // each seed drew its own pulse frequency
    const std::string summary = test::readText(tmp.path() / "postProcessing/groundMotion/suiteSummary");
    EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 6); // header + 5 members
    // The same dictionary again gives the same files, bit for bit.
    const std::string first = test::readText(tmp.path() / "constant/groundMotions/pulseLike-seed6");
    TemporaryDirectory again;
    again.write("system/prepareGroundMotionDict", dict);
    ASSERT_EQ(run("-case '" + again.path().string() + "'", again.path()).status, 0);
    EXPECT_EQ(test::readText(again.path() / "constant/groundMotions/pulseLike-seed6"), first);
}

TEST(PrepareGroundMotionApp, PulseClassDoesNotDependOnTheTargetPga)
{
    // The class is that of the motion as read, not as scaled (scaled to a small PGA, a pulse of
    // PGV 0.5 m/s would fail the PGV >= 30 cm/s check): the same at 0.02 g (scaled PGV ~0.1 m/s)
    // and 0.5 g.
    for (const char* target : {"0.02", "0.5"}) {
        SCOPED_TRACE(target);
        TemporaryDirectory tmp;
        tmp.write("system/prepareGroundMotionDict",
                  std::string("FoamFile { version 2.0; format ascii; class dictionary; object prepareGroundMotionDict; }\n"
                              "motion synthetic;\nsynthetic { model pulse; amplitude 0.5; frequency 0.5; gamma 1.5; peakTime 5;"
                              " background 0.1; seed 4; duration 20; deltaT 0.01; }\n"
                              "direction (1 0 0);\nprocessing { scaleTo PGA; targetPGA ") +
                      target + "; }\nanalysis { plot false; }\n");
        const RunResult r = run("-case '" + tmp.path().string() + "'", tmp.path());
        ASSERT_EQ(r.status, 0) << r.output;
        const Dictionary summary = readDictionaryFile(tmp.path() / "postProcessing/groundMotion/summary");
        EXPECT_EQ(summary.subDict("pulse").get<std::string>("class"), "pulse-like") << r.output;
        EXPECT_TRUE(std::filesystem::exists(tmp.path() / "postProcessing/groundMotion/pulseDecomposition"));
    }
}

TEST(PrepareGroundMotionApp, SuiteMembersOfTheWrongClassAreFlaggedOrSkipped)
{
    // A pulse group that asks for non-pulse members: every member is of the wrong class (Baker
    // PI of an MP pulse with little background is ~1), flagged by default, left out with skip.
    TemporaryDirectory tmp;
    tmp.write("system/prepareGroundMotionDict",
              "FoamFile { version 2.0; format ascii; class dictionary; object prepareGroundMotionDict; }\n"
              "direction (1 0 0);\nprocessing { scaleTo PGA; targetPGA 0.2; }\nanalysis { plot false; pulseIdentification false; }\n"
              "suite\n{\n"
              "    flagged { model pulse; count 1; duration 15; deltaT 0.01; gamma 1.5; expectedClass non-pulse; }\n"
              "    skipped { model pulse; count 1; duration 15; deltaT 0.01; gamma 1.5; expectedClass non-pulse; classMismatch skip; }\n"
              "    bad { model stochastic; count 0; }\n"
              "}\n");
    RunResult r = run("-case '" + tmp.path().string() + "'", tmp.path());
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("prepareGroundMotionDict:9:"), std::string::npos) << r.output; // count 0, on line 9
    EXPECT_NE(r.output.find("keyword 'count'"), std::string::npos) << r.output;
    tmp.write("system/prepareGroundMotionDict", test::readText(tmp.path() / "system/prepareGroundMotionDict").replace(
                                                    test::readText(tmp.path() / "system/prepareGroundMotionDict").find("    bad"),
                                                    std::string("    bad { model stochastic; count 0; }\n").size(), ""));
    r = run("-case '" + tmp.path().string() + "'", tmp.path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(tmp.path() / "constant/groundMotions/flagged-seed1"));
    EXPECT_FALSE(std::filesystem::exists(tmp.path() / "constant/groundMotions/skipped-seed1"));
    EXPECT_NE(r.output.find("skipped-seed1: class mismatch: pulse-like"), std::string::npos) << r.output;
    const std::string summary = test::readText(tmp.path() / "postProcessing/groundMotion/suiteSummary");
    EXPECT_NE(summary.find("flagged-seed1"), std::string::npos) << summary;
    EXPECT_NE(summary.find("class mismatch: pulse-like"), std::string::npos) << summary;
    EXPECT_EQ(summary.find("skipped-seed1"), std::string::npos) << summary;
    // replace draws the next seeds; a group that can never be satisfied stops after 10 x count
    // seeds with an error at the group.
    TemporaryDirectory other;
    other.write("system/prepareGroundMotionDict",
                "FoamFile { version 2.0; format ascii; class dictionary; object prepareGroundMotionDict; }\n"
                "direction (1 0 0);\nanalysis { plot false; }\nsuite\n{\n"
                "    hopeless { model pulse; count 1; duration 10; deltaT 0.01; gamma 1.5; expectedClass non-pulse; classMismatch replace; }\n"
                "}\n");
    r = run("-case '" + other.path().string() + "'", other.path());
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("hopeless-seed10: class mismatch"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("only 0 of 1 members are non-pulse in 10 seeds"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("prepareGroundMotionDict:6:"), std::string::npos) << r.output;
}

TEST(PrepareGroundMotionApp, SuiteOfRecords)
{
    SKIP_WITHOUT_RECORDS();
    TemporaryDirectory tmp;
    const auto dir = test::groundMotionDir();
    tmp.write("system/prepareGroundMotionDict",
              "FoamFile { version 2.0; format ascii; class dictionary; object prepareGroundMotionDict; }\n"
              "direction (1 0 0);\nprocessing { baseline mean; scaleTo PGA; targetPGA 0.5; }\n"
              "analysis { plot false; }\n"
              "suite { records (\"" + (dir / "Rinaldi228.AT2").string() + "\" \"" + (dir / "RSN1044_NORTHR_NWH360.AT2").string() +
                  "\"); }\n");
    const RunResult r = run("-case '" + tmp.path().string() + "'", tmp.path());
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* name : {"Rinaldi228", "RSN1044_NORTHR_NWH360"}) {
        const TimeSeriesTable t = TimeSeriesTable::read(tmp.path() / "constant/groundMotions" / name);
        EXPECT_NEAR(peak(t.values()), 0.5 * 9.80665, 1e-8) << name;
    }
}

TEST(PrepareGroundMotionApp, TypoInTheDictionaryIsAnError)
{
    TemporaryDirectory tmp;
    tmp.write("system/prepareGroundMotionDict",
              "FoamFile { version 2.0; format ascii; class dictionary; object prepareGroundMotionDict; }\n"
              "motion synthetic;\nsynthetic { model stochastic; seed 1; }\ndirection (1 0 0);\n"
              "processing { scaleTo PGA; targetPGA 0.3; tapper 0.05; }\n");
    const RunResult r = run("-case '" + tmp.path().string() + "'", tmp.path());
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("tapper"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("prepareGroundMotionDict:5:"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(tmp.path() / "constant/groundMotion"));
}

TEST(PrepareGroundMotionApp, BadAnalysisSettingsAndPartnerStepNameTheirLine)
{
    // analysis.damping and periods are validated, and a partner of another time step is refused:
    // each is exit 1 with file:line and the key.
    const std::string head = "FoamFile { version 2.0; format ascii; class dictionary; object prepareGroundMotionDict; }\n"
                             "motion synthetic;\nsynthetic { model stochastic; duration 5; deltaT 0.01; }\ndirection (1 0 0);\n";
    struct Case {
        std::string analysis, what;
    };
    const Case cases[] = {{"analysis\n{\n    damping 1.5;\n}\n", "damping"},
                          {"analysis\n{\n    periods (0 10 100);\n}\n", "periods"},
                          {"analysis\n{\n    periods (1 0.5 10);\n}\n", "periods"},
                          {"analysis\n{\n    periods (0.01 10 2.5);\n}\n", "periods"}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.analysis);
        TemporaryDirectory tmp;
        tmp.write("system/prepareGroundMotionDict", head + c.analysis);
        const RunResult r = run("-case '" + tmp.path().string() + "'", tmp.path());
        EXPECT_EQ(r.status, 1);
        EXPECT_NE(r.output.find("prepareGroundMotionDict:7:"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find(c.what), std::string::npos) << r.output;
        EXPECT_FALSE(std::filesystem::exists(tmp.path() / "constant/groundMotion"));
    }
    // Two PEER files of different steps (a sine of 1 Hz, 800 samples each).
    TemporaryDirectory tmp;
    auto peer = [&](const std::string& name, double dt) {
        std::string text = "PEER NGA STRONG MOTION DATABASE RECORD\nTest, 1/1/2000, Station, 0\n"
                           "ACCELERATION TIME SERIES IN UNITS OF G\nNPTS=    800, DT=   " + std::to_string(dt) + " SEC,\n";
        for (int i = 0; i < 800; ++i) text += std::to_string(0.1 * std::sin(2 * 3.141592653589793 * dt * i)) + (i % 5 == 4 ? "\n" : " ");
        tmp.write(name, text);
    };
    peer("a.AT2", 0.01);
    peer("b.AT2", 0.02);
    tmp.write("system/prepareGroundMotionDict",
              "FoamFile { version 2.0; format ascii; class dictionary; object prepareGroundMotionDict; }\n"
              "motion record;\nrecord\n{\n    file \"a.AT2\";\n    orientationPartner \"b.AT2\";\n}\n"
              "direction (1 0 0);\nanalysis { plot false; }\n");
    const RunResult r = run("-case '" + tmp.path().string() + "'", tmp.path());
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("prepareGroundMotionDict:6:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("another time step"), std::string::npos) << r.output;
}
