// Every reader of results (pdToVTK, computeRunout, surfaceProfile, plotParticles) skips a time
// directory that a killed run left partial, with a note, instead of making of it a frame without
// fields or a run-out of zero. The case: D at 0.5 and 1 (complete: the solver's marker), and 1.5
// holding only U (no marker: killed before D).

#include "core/CompleteTimes.hpp"
#include "core/AtomicFile.hpp"
#include "particles/ParticleGenerator.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace periSlide;
namespace fs = std::filesystem;

namespace {

struct KilledCase {
    test::TemporaryDirectory dir;
    fs::path root;
    KilledCase() : root(dir.path() / "killed")
    {
        dir.write("killed/system/controlDict", "writeFormat ascii;\nwritePrecision 8;\n");
        dir.write("killed/system/computeRunoutDict", "method maxHorizontalDisplacement;\npercentile 100;\ndirection (1 0 0);\n"
                                                     "groundLevel 0;\n");
        dir.write("killed/system/surfaceProfileDict", "binWidth 0.5;\nminimumCount 1;\ngroundLevel 0;\n");
        auto d = Dictionary::parse("dx 0.5; regions { s { type polygon; vertices ((0 0) (3 0) (3 1) (0 1)); } }", "blockParticlesDict");
        const ParticleCloud cloud = generateParticles(d);
        const Case c(root);
        writeParticleCloud(c, cloud);
        for (const std::string t : {"0.5", "1"}) {
            writeField(root / t / "D", std::vector<Vector3>(cloud.size(), Vector3(0.1 * std::stod(t), 0, 0)), {});
            writeTimeMarker(root / t, std::stod(t), t);
        }
        writeField(root / "1.5" / "U", std::vector<Vector3>(cloud.size(), Vector3(1, 0, 0)), {});
    }
    int run(const std::string& app, const std::string& arguments, std::string& log) const
    {
        const fs::path exe = test::binaryDir() / "bin" / app;
        const fs::path logFile = root / ("log." + app);
        const std::string cmd = "'" + exe.string() + "' -case '" + root.string() + "' " + arguments + " > '" + logFile.string() + "' 2>&1";
        const int rc = std::system(cmd.c_str());
        log = readFileToString(logFile);
        return rc;
    }
};

void expectSkipNote(const std::string& log, const fs::path& dir)
{
    EXPECT_NE(log.find("Note: skipping the time directory " + dir.string() + ": partial"), std::string::npos) << log;
}

} // namespace

TEST(PartialTimeDirectory, EveryReaderSkipsItWithANote)
{
    const KilledCase k;
    std::string log;

    ASSERT_EQ(k.run("pdToVTK", "", log), 0) << log;
    expectSkipNote(log, k.root / "1.5");
    EXPECT_TRUE(fs::exists(k.root / "VTK" / "killed_1.vtu"));
    EXPECT_FALSE(fs::exists(k.root / "VTK" / "killed_1.5.vtu")) << log;
    EXPECT_EQ(readFileToString(k.root / "VTK" / "killed.pvd").find("1.5"), std::string::npos);

    ASSERT_EQ(k.run("computeRunout", "", log), 0) << log;
    expectSkipNote(log, k.root / "1.5");

    ASSERT_EQ(k.run("surfaceProfile", "", log), 0) << log;
    expectSkipNote(log, k.root / "1.5");
    EXPECT_FALSE(fs::exists(k.root / "postProcessing" / "surfaceProfile" / "1.5.dat"));

    // -latestTime takes the latest complete time, not the partial one (which has no D to draw).
    ASSERT_EQ(k.run("plotParticles", "-latestTime -field D -component x", log), 0) << log;
    expectSkipNote(log, k.root / "1.5");
    EXPECT_TRUE(fs::exists(k.root / "postProcessing" / "plotParticles" / "D_x_1.dat")) << log;
}
