// Run-out: the percentile matches the textbook (type 7) values; rigid motions give their
// translation by both definitions; one ejected particle moves the maximum but not the 99th
// percentile front; the history files of a small case hold what its D fields say.

#include "particles/ParticleGenerator.hpp"
#include "postProcessing/RunoutHistory.hpp"

#include "TemporaryDirectory.hpp"

#include "core/GnuplotFigure.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace periSlide;

TEST(Percentile, MatchesTheLinearInterpolationDefinition)
{
    // Values from the definition: rank = p/100 (n - 1), interpolate between neighbours
    // (the same as numpy.percentile's default and R's type 7).
    std::vector<double> v{4, 1, 3, 2};
    EXPECT_DOUBLE_EQ(percentile(v, 0), 1);
    EXPECT_DOUBLE_EQ(percentile(v, 100), 4);
    EXPECT_DOUBLE_EQ(percentile(v, 50), 2.5);
    EXPECT_DOUBLE_EQ(percentile(v, 25), 1.75);
    EXPECT_DOUBLE_EQ(percentile({7}, 99), 7);
    EXPECT_THROW(percentile({}, 50), Error);
}

namespace {
ParticleCloud slope()
{
    auto d = Dictionary::parse("dx 0.5; regions { s { type polygon; vertices ((0 0) (20 0) (10 5) (0 5)); } }", "t");
    return generateParticles(d);
}
RunoutDefinition definition(RunoutDefinition::Method m, double p)
{
    RunoutDefinition d;
    d.method = m;
    d.percentile = p;
    d.frontBand = 1.0;
    return d;
}
} // namespace

TEST(Runout, RigidTranslationIsTheRunoutByBothDefinitions)
{
    auto c = slope();
    std::vector<Vector3> D(c.size(), Vector3(2.5, 0, 0));
    EXPECT_NEAR(runoutDistance(c.positions, D, definition(RunoutDefinition::Method::maxHorizontalDisplacement, 100)), 2.5, 1e-12);
    EXPECT_NEAR(runoutDistance(c.positions, D, definition(RunoutDefinition::Method::toeAdvance, 99)), 2.5, 1e-12);
    // Moving backwards (against the run-out direction) is a negative advance.
    std::vector<Vector3> back(c.size(), Vector3(-1.0, 0, 0));
    EXPECT_NEAR(runoutDistance(c.positions, back, definition(RunoutDefinition::Method::toeAdvance, 99)), -1.0, 1e-12);
}

TEST(Runout, OneEjectedParticleDoesNotDecideTheFront)
{
    auto c = slope();
    std::vector<Vector3> D(c.size(), Vector3::Zero());
    // The toe particles slide 1 m; one particle is thrown 30 m.
    for (std::size_t i = 0; i < c.size(); ++i)
        if (c.positions[i].x() > 15) D[i] = Vector3(1.0, 0, 0);
    D[0] = Vector3(30, 0, 0);
    // 80 particles lie in the 1 m band; the 95th percentile (rank 75 of 79) ignores the top 4 of them.
    const double front = runoutDistance(c.positions, D, definition(RunoutDefinition::Method::toeAdvance, 95));
    const double maximum = runoutDistance(c.positions, D, definition(RunoutDefinition::Method::maxHorizontalDisplacement, 100));
    EXPECT_DOUBLE_EQ(maximum, 30.0);
    // Without the outlier the front advances exactly 1 m; the outlier shifts the order statistics by
    // one rank, which on this lattice moves the percentile by at most one spacing (0.5 m).
    EXPECT_NEAR(front, 1.0, 0.5) << "the percentile front should follow the toe, not the ejected particle";
}

TEST(RunoutHistory, WritesTheTableTheSummaryAndTheFigure)
{
    test::TemporaryDirectory dir;
    Case c(dir.path());
    auto cloud = slope();
    writeParticleCloud(c, cloud);
    for (double t : {0.0, 1.0, 2.0}) {
        std::vector<Vector3> D(cloud.size(), Vector3(0.5 * t * t, 0, 0)); // rigid slide, run-out t^2/2
        writeField(c.timePath(timeName(t)) / "D", D);
    }
    std::ostringstream log;
    auto def = definition(RunoutDefinition::Method::toeAdvance, 99);
    auto history = computeRunoutHistory(c, cloud, def, c.times(), log);
    ASSERT_EQ(history.samples.size(), 3u);
    EXPECT_NEAR(history.samples[2].runout, 2.0, 1e-6); // ascii at 6 digits
    writeRunoutHistory(c, def, history, log);

    auto summary = readDictionaryFile(c.postProcessing("runout") / "runoutSummary");
    EXPECT_NEAR(summary.get<double>("finalRunout"), 2.0, 1e-6);
    EXPECT_EQ(summary.get<std::string>("method"), "toeAdvance");
    std::ifstream dat(c.postProcessing("runout") / "runout.dat");
    std::string line;
    int rows = 0;
    while (std::getline(dat, line))
        if (!line.empty() && line[0] != '#') ++rows;
    EXPECT_EQ(rows, 3);
    if (gnuplotAvailable()) {
        EXPECT_GT(std::filesystem::file_size(c.postProcessing("runout") / "runout.png"), 1000u) << log.str();
    }
}
