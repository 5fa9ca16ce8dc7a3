// pdFoam on a small case directory, run as the executable users run: a run 0 -> T at once and a
// run 0 -> T/2 resumed (startFrom latestTime) to T write bit-identical restart states and fields,
// with and without purging of write times and restarts; bad input stops with a message naming the
// file and key.

#include "TemporaryDirectory.hpp"
#include "core/AtomicFile.hpp"
#include "particles/ParticleCloud.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>

using namespace periSlide;

namespace {

void writeCase(const test::TemporaryDirectory& dir, const std::string& endTime, const std::string& extra = "")
{
    ParticleCloud c;
    c.nDim = 2;
    c.dx = 0.5;
    for (int j = 0; j < 12; ++j)
        for (int i = 0; i < 40; ++i) {
            c.positions.emplace_back((i + 0.5) * c.dx, (j + 0.5) * c.dx, 0);
            c.volumes.push_back(c.dx * c.dx);
            c.material.push_back(0);
            c.globalId.push_back(static_cast<label>(c.globalId.size()));
            if (j < 2) c.sets["base"].push_back(static_cast<label>(c.positions.size() - 1));
            if (i == 0) c.sets["left"].push_back(static_cast<label>(c.positions.size() - 1));
        }
    c.materialNames = {"soil"};
    writeParticleCloud(Case(dir.path()), c);
    dir.write("constant/materialProperties", "model linearElastic; rho 2500; E 30e6; nu 0.25;\n");
    dir.write("constant/peridynamicProperties", "horizonFactor 3; m1 3; m2 3;\n");
    dir.write("constant/g", "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n");
    dir.write("constant/groundMotion", "direction (1 0 0);\nunits \"m/s^2\";\ndescription \"test pulse\";\n"
                                       "values 4 ((0 0) (0.05 2) (0.1 -2) (0.15 0));\n");
    dir.write("system/controlDict",
              "writeFormat binary;\nwritePrecision 8;\ntimePrecision 6;\ndeltaT 2e-3;\nendTime " + endTime +
                  ";\nwriteControl timeStep;\nwriteInterval 50;\nlogInterval 50;\nstartFrom latestTime;\n"
                  "stages { geostatic { type geostatic; duration 0.1; resetDisplacement true; }\n"
                  "         shaking { type dynamic; groundMotion true; } }\n"
                  "boundaryConditions { base { set base; type fixed; } left { set left; type roller; normal (1 0 0); } }\n"
                  "rigidGround { point (0 0 0); normal (0 1 0); friction 0.5; }\n" + extra);
}

int runPdFoam(const std::filesystem::path& caseDir, const std::string& logName)
{
    const auto exe = test::binaryDir() / "bin" / "pdFoam";
    const std::string cmd = exe.string() + " -case " + caseDir.string() + " > " + (caseDir / logName).string() + " 2>&1";
    return std::system(cmd.c_str());
}

std::string log(const std::filesystem::path& caseDir, const std::string& name) { return readFileToString(caseDir / name); }

std::vector<std::string> timeNames(const std::filesystem::path& caseDir)
{
    std::vector<std::string> names;
    for (const auto& t : Case(caseDir).times()) names.push_back(t.name);
    return names;
}

} // namespace

TEST(PdFoam, ResumedRunIsBitIdentical)
{
    test::TemporaryDirectory straight, resumed;
    writeCase(straight, "0.4");
    ASSERT_EQ(runPdFoam(straight.path(), "log.pdFoam"), 0) << log(straight.path(), "log.pdFoam");
    writeCase(resumed, "0.2");
    ASSERT_EQ(runPdFoam(resumed.path(), "log.first"), 0) << log(resumed.path(), "log.first");
    writeCase(resumed, "0.4");
    ASSERT_EQ(runPdFoam(resumed.path(), "log.second"), 0) << log(resumed.path(), "log.second");
    EXPECT_NE(log(resumed.path(), "log.second").find("Resuming from"), std::string::npos);
    for (const char* f : {"D", "U", "sigma", "damage", "restart/x", "restart/v", "restart/a", "restart/bondStress"}) {
        const auto a = straight.path() / "0.4" / f, b = resumed.path() / "0.4" / f;
        ASSERT_TRUE(std::filesystem::exists(a) && std::filesystem::exists(b)) << f;
        EXPECT_EQ(readFileToString(a), readFileToString(b)) << f << " differs between the straight and the resumed run";
    }
    const std::string out = log(straight.path(), "log.pdFoam");
    EXPECT_NE(out.find("bond updates per second"), std::string::npos);
    // The progress line every logInterval (50) steps: step 100 is t = 100 x 2e-3 s, with the stage,
    // the kinetic energy, the largest speed and the expected time to finish.
    const auto at = out.find("t = 0.2  step 100  stage ");
    ASSERT_NE(at, std::string::npos) << out;
    const std::string line = out.substr(at, out.find('\n', at) - at);
    for (const char* part : {"kinetic energy ", " J  max |U| ", " m/s  ETA ", " s"})
        EXPECT_NE(line.find(part), std::string::npos) << line;
    EXPECT_NE(out.find("a = 0 after t = 0.15 s"), std::string::npos) << "the log says what happens after the record";
}

TEST(PdFoam, PurgedAndResumedRunIsBitIdentical)
{
    // purgeWrite 2, a restart every 100 steps (every second write time of 50), D and U only: write
    // times at 0.1 s apart, restarts at 0.2, 0.4 and each run's end. The straight run 0 -> 0.4 keeps
    // 0.3 (D U) and 0.4 (every field and the restart). The run 0 -> 0.3 keeps 0.2 (its restart
    // purged once 0.3's was complete) and 0.3; resumed from 0.3 to 0.4, 0.3's restart goes, and
    // 0.2, written by the earlier run, stays (as OpenFOAM, a run purges its own write times only).
    const std::string disk = "purgeWrite 2;\nrestartInterval 100;\nwriteFields (D U);\n";
    auto files = [](const std::filesystem::path& dir) {
        std::set<std::string> names;
        for (const auto& e : std::filesystem::directory_iterator(dir)) names.insert(e.path().filename().string());
        return names;
    };
    using Names = std::vector<std::string>;
    using Files = std::set<std::string>;
    // (failed: particleFailure is on by default; uniform/time: the marker of a complete write time)
    const Files all{"D", "U", "sigma", "damage", "failed", "restart", "uniform"};
    test::TemporaryDirectory straight, resumed;
    writeCase(straight, "0.4", disk);
    ASSERT_EQ(runPdFoam(straight.path(), "log.pdFoam"), 0) << log(straight.path(), "log.pdFoam");
    EXPECT_NE(log(straight.path(), "log.pdFoam")
                  .find("Writing D U every 50 steps (every field at the end), restart/ every 100 steps and at the end; "
                        "keeping the newest 2 write times and the newest restart\n"),
              std::string::npos)
        << log(straight.path(), "log.pdFoam");
    EXPECT_EQ(timeNames(straight.path()), (Names{"0.3", "0.4"})) << log(straight.path(), "log.pdFoam");
    EXPECT_EQ(files(straight.path() / "0.3"), (Files{"D", "U", "uniform"}));
    EXPECT_EQ(files(straight.path() / "0.4"), all);

    writeCase(resumed, "0.3", disk);
    ASSERT_EQ(runPdFoam(resumed.path(), "log.first"), 0) << log(resumed.path(), "log.first");
    EXPECT_EQ(timeNames(resumed.path()), (Names{"0.2", "0.3"})) << log(resumed.path(), "log.first");
    EXPECT_EQ(files(resumed.path() / "0.2"), (Files{"D", "U", "uniform"}));
    EXPECT_EQ(files(resumed.path() / "0.3"), all);
    writeCase(resumed, "0.4", disk);
    ASSERT_EQ(runPdFoam(resumed.path(), "log.second"), 0) << log(resumed.path(), "log.second");
    EXPECT_NE(log(resumed.path(), "log.second").find("Resuming from"), std::string::npos);
    EXPECT_EQ(timeNames(resumed.path()), (Names{"0.2", "0.3", "0.4"})) << log(resumed.path(), "log.second");
    EXPECT_EQ(files(resumed.path() / "0.3"), (Files{"D", "U", "sigma", "damage", "failed", "uniform"}));
    EXPECT_EQ(files(resumed.path() / "0.4"), all);
    for (const char* f : {"D", "U", "sigma", "damage", "restart/x", "restart/v", "restart/a", "restart/bondStress",
                          "restart/bondInternal", "restart/bondIntact", "restart/counters", "restart/restartProperties", "uniform/time"}) {
        const auto a = straight.path() / "0.4" / f, b = resumed.path() / "0.4" / f;
        EXPECT_EQ(readFileToString(a), readFileToString(b)) << f << " differs between the straight and the resumed run";
    }
}

TEST(PdFoam, BadDiskControlIsReportedAtItsLine)
{
    // Appended to writeCase's controlDict, the key's line is the number of lines before it plus one.
    struct Bad {
        std::string entry, expected;
    };
    for (const Bad& bad : std::vector<Bad>{
             {"writeFields (D stress);\n", "writeFields: this case has no field 'stress'; it writes: D U sigma damage failed"},
             {"purgeWrite -1;\n", "keyword 'purgeWrite' in"},
             {"restartInterval 75;\n", "restartInterval 75 must be a whole multiple of writeInterval 50 (50, 100, 150, ...)"},
             {"purgeRestarts 2;\n", "purgeRestarts"},
         }) {
        test::TemporaryDirectory dir;
        writeCase(dir, "0.1", bad.entry);
        const std::string text = readFileToString(dir.path() / "system/controlDict");
        const auto line = std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find(bad.entry)), '\n') + 1;
        EXPECT_NE(runPdFoam(dir.path(), "log"), 0) << bad.entry;
        const std::string out = log(dir.path(), "log");
        EXPECT_NE(out.find("controlDict:" + std::to_string(line) + ":"), std::string::npos) << bad.entry << out;
        EXPECT_NE(out.find(bad.expected), std::string::npos) << bad.entry << out;
        EXPECT_TRUE(timeNames(dir.path()).empty()) << bad.entry << "nothing written";
    }
}

TEST(PdFoam, TypoInControlDictIsReported)
{
    test::TemporaryDirectory dir;
    writeCase(dir, "0.1", "writeIntervall 3;\n");
    EXPECT_NE(runPdFoam(dir.path(), "log"), 0);
    const std::string out = log(dir.path(), "log");
    EXPECT_NE(out.find("writeIntervall"), std::string::npos) << out;
}

TEST(PdFoam, DeltaTAboveTheStabilityBoundIsRefused)
{
    test::TemporaryDirectory dir;
    writeCase(dir, "0.1");
    dir.write("system/controlDict", readFileToString(dir.path() / "system/controlDict") + "deltaT 0.05;\n");
    EXPECT_NE(runPdFoam(dir.path(), "log"), 0);
    EXPECT_NE(log(dir.path(), "log").find("above the stable time step"), std::string::npos) << log(dir.path(), "log");
}

TEST(PdFoam, ThreeDimensionalCaseRuns)
{
    // The same solver code for 3D: a small cube on a fixed base under gravity writes its fields.
    test::TemporaryDirectory dir;
    ParticleCloud c;
    c.nDim = 3;
    c.dx = 0.5;
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 6; ++j)
            for (int i = 0; i < 6; ++i) {
                c.positions.emplace_back((i + 0.5) * c.dx, (j + 0.5) * c.dx, (k + 0.5) * c.dx);
                c.volumes.push_back(c.dx * c.dx * c.dx);
                c.material.push_back(0);
                c.globalId.push_back(static_cast<label>(c.globalId.size()));
                if (k == 0) c.sets["base"].push_back(static_cast<label>(c.positions.size() - 1));
            }
    c.materialNames = {"soil"};
    writeParticleCloud(Case(dir.path()), c);
    dir.write("constant/materialProperties", "model linearElastic; rho 2500; E 30e6; nu 0.25;\n");
    dir.write("constant/peridynamicProperties", "horizonFactor 3;\n");
    dir.write("constant/g", "value (0 0 -9.81);\n");
    dir.write("system/controlDict", "endTime 0.02;\nwriteControl runTime;\nwriteInterval 0.01;\n"
                                    "boundaryConditions { base { set base; type fixed; } }\n");
    ASSERT_EQ(runPdFoam(dir.path(), "log"), 0) << log(dir.path(), "log");
    const auto times = Case(dir.path()).times();
    ASSERT_FALSE(times.empty()) << log(dir.path(), "log");
    for (const char* f : {"D", "U", "sigma", "damage"})
        EXPECT_TRUE(std::filesystem::exists(dir.path() / times.back().name / f)) << f;
}

TEST(PdFoam, WithContactAndBondFailureAResumedRunIsBitIdentical)
{
    // Contact on (system/controlDict) and bonds that break (a small critical stretch under the
    // pulse, about 2000 of them, stretched: no pair comes into contact here; ContactTests resumes
    // runs in contact): the run resumed half-way writes the same restart state, the per-bond
    // contact distances with it, and the log names the contact and the time-step bound it enters.
    const std::string contact = "contact { type shortRange; friction 0.5; }\n";
    const std::string failure = "horizonFactor 3; m1 3; m2 3;\nbondFailure { type criticalStretch; criticalStretch 2e-4; }\n";
    test::TemporaryDirectory straight, resumed;
    writeCase(straight, "0.4", contact);
    straight.write("constant/peridynamicProperties", failure);
    ASSERT_EQ(runPdFoam(straight.path(), "log.pdFoam"), 0) << log(straight.path(), "log.pdFoam");
    writeCase(resumed, "0.2", contact);
    resumed.write("constant/peridynamicProperties", failure);
    ASSERT_EQ(runPdFoam(resumed.path(), "log.first"), 0) << log(resumed.path(), "log.first");
    writeCase(resumed, "0.4", contact);
    resumed.write("constant/peridynamicProperties", failure);
    ASSERT_EQ(runPdFoam(resumed.path(), "log.second"), 0) << log(resumed.path(), "log.second");
    for (const char* f : {"restart/x", "restart/v", "restart/a", "restart/bondIntact", "restart/contactDistance"}) {
        const auto a = straight.path() / "0.4" / f, b = resumed.path() / "0.4" / f;
        ASSERT_TRUE(std::filesystem::exists(a) && std::filesystem::exists(b)) << f;
        EXPECT_TRUE(readFileToString(a) == readFileToString(b)) << f << " differs between the straight and the resumed run";
    }
    const std::string out = log(straight.path(), "log.pdFoam");
    EXPECT_NE(out.find("short-range contact between unbonded particles"), std::string::npos) << out;
    EXPECT_NE(out.find("with the contact springs' bound"), std::string::npos) << out;
    const auto at = out.rfind("broken bonds ");
    ASSERT_NE(at, std::string::npos) << out;
    EXPECT_NE(std::stol(out.substr(at + 13)), 0) << "the test needs broken bonds: " << out.substr(at, 60);
}

TEST(PdFoam, BadContactSettingsAreReportedAtTheirLine)
{
    test::TemporaryDirectory dir;
    writeCase(dir, "0.1", "contact\n{\n    type shortRange;\n    friction -0.2;\n}\n");
    EXPECT_NE(runPdFoam(dir.path(), "log"), 0);
    const std::string out = log(dir.path(), "log");
    EXPECT_NE(out.find("controlDict:"), std::string::npos) << out;
    EXPECT_NE(out.find("keyword 'friction'"), std::string::npos) << out;
    EXPECT_NE(out.find("must be >= 0 (contact: the Coulomb friction coefficient; 0: frictionless), not -0.2"), std::string::npos) << out;
    EXPECT_TRUE(timeNames(dir.path()).empty()) << "nothing written";
}

TEST(PdFoam, BaseExcitationOfTwoHalfRecordsIsTheWholeRecord)
{
    // baseExcitation components with two tables of half the record each, along x: a_b is their
    // sum, the whole record, and halving is exact in floating point (as is the interpolation of
    // halved values and the sum of two halves), so the run writes the very bits of the default
    // (uniform, constant/groundMotion).
    test::TemporaryDirectory whole, halves;
    writeCase(whole, "0.3");
    writeCase(halves, "0.3",
              "baseExcitation { type components; files (\"constant/halfA\" \"constant/halfB\"); }\n");
    for (const char* half : {"constant/halfA", "constant/halfB"})
        halves.write(half, "direction (1 0 0);\nunits \"m/s^2\";\ndescription \"half the test pulse\";\n"
                           "values 4 ((0 0) (0.05 1) (0.1 -1) (0.15 0));\n");
    ASSERT_EQ(runPdFoam(whole.path(), "log"), 0) << log(whole.path(), "log");
    ASSERT_EQ(runPdFoam(halves.path(), "log"), 0) << log(halves.path(), "log");
    EXPECT_NE(log(halves.path(), "log").find("the sum of the 2 components"), std::string::npos) << log(halves.path(), "log");
    for (const char* f : {"D", "U", "sigma", "restart/x", "restart/v", "restart/a"}) {
        const auto a = whole.path() / "0.3" / f, b = halves.path() / "0.3" / f;
        ASSERT_TRUE(std::filesystem::exists(a) && std::filesystem::exists(b)) << f;
        EXPECT_EQ(readFileToString(a), readFileToString(b)) << f;
    }
    // The shaking stage applied the record (the comparison is not of two runs without shaking).
    const std::string out = log(whole.path(), "log");
    EXPECT_NE(out.find("ground motion: record time 0 is t = 0.1 s"), std::string::npos) << out;
}
