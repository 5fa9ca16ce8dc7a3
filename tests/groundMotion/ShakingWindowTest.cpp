// When the run applies the motion (ShakingWindow.hpp) and prepareGroundMotion's warning where the
// run cuts it: a hand-made table whose cut part and its peak are known, and the tutorial's motion
// in a case whose endTime cuts it or not.

#include "GroundMotionTestData.hpp"

#include "core/Dictionary.hpp"
#include "groundMotion/ShakingWindow.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <regex>

using namespace periSlide;
using periSlide::test::TemporaryDirectory;

namespace {

const char* const stages = "stages { geostatic { type geostatic; duration 3; } shaking { type dynamic; groundMotion true; } }\n";

/// 10 s of motion at dt 0.01: 2 m/s^2 until t = 4, 0.49 m/s^2 from then on (the peak of the part
/// after 4 s is 0.49 m/s^2 = 0.04997 g, 24.5 % of the peak).
TimeSeriesTable table()
{
    std::vector<double> t, a;
    for (int i = 0; i <= 1000; ++i) {
        t.push_back(0.01 * i);
        a.push_back(i <= 400 ? 2.0 : 0.49);
    }
    return TimeSeriesTable(t, a);
}

} // namespace

TEST(ShakingWindow, StagesBeforeTheShakingAndItsEnd)
{
    const auto w = shakingWindow(Dictionary::parse(std::string("endTime 38;\n") + stages));
    ASSERT_TRUE(w);
    EXPECT_EQ(w->stage, "shaking");
    EXPECT_EQ(w->start, 3.0);
    EXPECT_EQ(w->end, 38.0);
    EXPECT_TRUE(w->mayStartSooner); // the geostatic stage may end at its tolerance
    // A shaking stage with its own duration ends it; no stages: the whole run shakes from t = 0.
    const auto own = shakingWindow(Dictionary::parse(
        "endTime 38; stages { geostatic { type geostatic; duration 3; } shaking { type dynamic; groundMotion true; duration 5; } "
        "rest { type dynamic; } }"));
    ASSERT_TRUE(own);
    EXPECT_EQ(own->end, 8.0);
    const auto plain = shakingWindow(Dictionary::parse("endTime 12;"));
    ASSERT_TRUE(plain);
    EXPECT_EQ(plain->start, 0.0);
    EXPECT_EQ(plain->end, 12.0);
    // No stage shakes: nothing to warn about.
    EXPECT_FALSE(shakingWindow(Dictionary::parse("endTime 38; stages { geostatic { type geostatic; duration 3; } }")));
}

TEST(ShakingWindow, CutWarningSaysHowMuchIsNeverApplied)
{
    // Shaking from t = 3 to endTime 7: 4 s of the 10 s applied, its last 6 s (t = 4 to 10 of the motion) never.
    const auto w = shakingWindow(Dictionary::parse(std::string("endTime 7;\n") + stages));
    ASSERT_TRUE(w);
    const std::string m = motionCutWarning(*w, table(), 10.0);
    for (const char* s : {"WARNING", "its last 6 s", "t = 4 to 10 s of the motion", "stage 'shaking' at t = 3 s", "endTime 7 of system/controlDict",
                          "0.04997 g", "24.5 %", "but 3 s even if it started at t = 0"})
        EXPECT_NE(m.find(s), std::string::npos) << s << "\n" << m;
    // endTime 13 applies all 10 s; within half a sample of it too; the zero padding after the
    // shaking (endOfShaking 6 of a 10-s table) is not motion.
    EXPECT_EQ(motionCutWarning(*shakingWindow(Dictionary::parse(std::string("endTime 13;\n") + stages)), table(), 10.0), "");
    EXPECT_EQ(motionCutWarning(*shakingWindow(Dictionary::parse(std::string("endTime 12.996;\n") + stages)), table(), 10.0), "");
    EXPECT_EQ(motionCutWarning(*shakingWindow(Dictionary::parse(std::string("endTime 9;\n") + stages)), table(), 6.0), "");
    EXPECT_NE(motionCutWarning(*shakingWindow(Dictionary::parse(std::string("endTime 8.9;\n") + stages)), table(), 6.0), "");
}

TEST(ShakingWindow, PrepareGroundMotionWarnsWhenTheCaseCutsTheMotion)
{
    // The tutorial's 20-s synthetic motion, shaking from t = 3 s.
    auto runIn = [](double endTime, std::string& log) {
        TemporaryDirectory tmp;
        std::filesystem::create_directories(tmp.path() / "system");
        std::filesystem::copy_file(test::sourceDir() / "tutorials/landslide/seismicSlope/system/prepareGroundMotionDict",
                                   tmp.path() / "system/prepareGroundMotionDict");
        tmp.write("system/controlDict", "FoamFile { class dictionary; object controlDict; }\ndeltaT 1.2e-3;\nendTime " +
                                            formatNumber(endTime) + ";\n" + stages);
        const auto out = tmp.path() / "log";
        const std::string cmd = std::string("'") + PREPARE_GROUND_MOTION_EXE + "' -case '" + tmp.path().string() + "' > '" + out.string() + "' 2>&1";
        const int raw = std::system(cmd.c_str());
        log = test::readText(out);
        EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << log;
        // The last sample of the shaking, read back from the table: the motion's own length.
        const TimeSeriesTable t = TimeSeriesTable::read(tmp.path() / "constant/groundMotion");
        double last = 0;
        for (std::size_t i = 0; i < t.times().size(); ++i)
            if (t.values()[i] != 0) last = t.times()[i];
        return last;
    };
    std::string log;
    const double length = runIn(38, log);
    EXPECT_NEAR(length, 20, 0.01);
    EXPECT_EQ(log.find("cuts the motion"), std::string::npos) << log;
    EXPECT_NE(log.find("applied whole by the run"), std::string::npos) << log;

    runIn(15, log); // 12 s of shaking applied: the last (length - 12) s are not
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex("its last ([0-9.]+) s"))) << log;
    EXPECT_NEAR(std::stod(m[1]), length - 12, 0.01) << log;
}
