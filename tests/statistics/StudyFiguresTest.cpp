// The figures of a study: which ones are chosen from the data (a random-field study, a coupled
// K x M design, a swept factor), the numbers of each figure's table (means per record and per
// swept level worked here), the PNGs where gnuplot is installed (PNG signature), and the errors
// for a factor that cannot be drawn.

#include "Support.hpp"

#include "core/GnuplotFigure.hpp"
#include "statistics/StudyFigures.hpp"

#include <algorithm>
#include <map>

using namespace periSlide;
using namespace periSlide::test;

namespace {

/// 100 random-field members (Fig. 12, 13): run-outs of a normal law, no groups.
StudyResults randomFieldStudy()
{
    StudyResults r;
    const auto x = normalSample(100, 77, 25, 3);
    for (std::size_t i = 0; i < x.size(); ++i)
        r.members.push_back({"cohesionField" + std::to_string(i), "", {{"cohesionField", std::to_string(i)}},
                             {{"finalRunout", x[i]}, {"finalTime", 12}}});
    return r;
}

/// K = 4 fields x M = 3 records, every pair once (Fig. 14b); run-out = record base + field.
StudyResults coupledStudy()
{
    StudyResults r;
    const std::vector<std::string> records{"RSN1063", "RSN779", "RSN1086"};
    const std::map<std::string, double> base{{"RSN1063", 20}, {"RSN779", 8}, {"RSN1086", 14}};
    for (int k = 0; k < 4; ++k)
        for (const auto& rec : records)
            r.members.push_back({"cohesionField" + std::to_string(k) + "-groundMotion" + rec, "",
                                 {{"cohesionField", std::to_string(k)}, {"groundMotion", rec}},
                                 {{"finalRunout", base.at(rec) + 0.5 * k}}});
    return r;
}

/// A PGA sweep for two records (groups), two fields at each level; nParticles too.
StudyResults sweepStudy()
{
    StudyResults r;
    for (const std::string g : {"RSN1063", "RSN779"})
        for (const double pga : {0.5, 0.2, 0.3, 0.4})
            for (int k = 0; k < 2; ++k) {
                std::ostringstream level;
                level << pga;
                r.members.push_back({g + "-pga" + level.str() + "-field" + std::to_string(k), g,
                                     {{"pga", level.str()}, {"groundMotion", g}, {"cohesionField", std::to_string(k)}},
                                     {{"finalRunout", (g == "RSN779" ? 5 : 10) * pga + k}, {"nParticles", 1000.0 * (1 + k)}}});
            }
    return r;
}

bool has(const std::vector<std::filesystem::path>& files, const std::string& name)
{
    return std::any_of(files.begin(), files.end(), [&](const auto& f) { return f.filename() == name; });
}

void expectPngs(const FiguresWritten& w, const std::vector<std::string>& names, const std::string& log)
{
    if (!gnuplotAvailable()) {
        EXPECT_EQ(w.notMade.size(), names.size()) << log;
        return;
    }
    EXPECT_TRUE(w.notMade.empty()) << log;
    EXPECT_EQ(w.figures.size(), names.size()) << log;
    for (const auto& n : names) {
        EXPECT_TRUE(has(w.figures, n)) << n << "\n" << log;
        const auto it = std::find_if(w.figures.begin(), w.figures.end(), [&](const auto& f) { return f.filename() == n; });
        if (it != w.figures.end()) {
            EXPECT_TRUE(isPng(*it)) << *it;
        }
    }
}

} // namespace

TEST(StudyFigures, RandomFieldStudyGetsHistogramConvergenceAndExceedance)
{
    TemporaryDirectory dir;
    const StudyResults study = randomFieldStudy();
    const FigurePlan plan = chooseStudyFigures(study);
    EXPECT_TRUE(plan.histogram);
    EXPECT_FALSE(plan.boxPlots); // no groups
    EXPECT_TRUE(plan.convergence);
    EXPECT_TRUE(plan.exceedance);
    // One varying factor, but the field number is not a swept parameter... it is numeric with
    // 100 levels, so the data alone would sweep it: the caller switches that off.
    FigureOptions o;
    o.chooseFromData = false;
    o.boxPlots = true;
    std::ostringstream log;
    const FiguresWritten w = writeStudyFigures(dir.path(), study, o, log);
    for (const auto& t : {"histogram.dat", "boxPlots.dat", "convergence.dat", "exceedance.dat"})
        EXPECT_TRUE(has(w.tables, t)) << t << "\n" << log.str();
    expectPngs(w, {"histogram.png", "boxPlots.png", "convergence.png", "exceedance.png"}, log.str());
    // The box plot's table holds every value and the mean.
    const auto box = readBlocks(dir.path() / "boxPlots.dat");
    ASSERT_EQ(box.size(), 2u);
    EXPECT_EQ(box[0].size(), 100u);
    double sum = 0;
    for (const auto& m : study.members) sum += m.scalars.at("finalRunout");
    EXPECT_NEAR(number(box[1][0][1]), sum / 100, 1e-12);
    // The gnuplot script is kept beside each figure.
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "histogram.gp"));
}

TEST(StudyFigures, CoupledDesignIsFoundAndItsMeansPerRecordAreRight)
{
    TemporaryDirectory dir;
    const StudyResults study = coupledStudy();
    const FigurePlan plan = chooseStudyFigures(study);
    // The records (words) on x, the fields (numbers) as series.
    EXPECT_EQ(plan.recordFactor, "groundMotion");
    EXPECT_EQ(plan.seriesFactor, "cohesionField");
    EXPECT_TRUE(plan.sweptFactor.empty());
    std::ostringstream log;
    const FiguresWritten w = writeStudyFigures(dir.path(), study, {}, log);
    expectPngs(w, {"histogram.png", "exceedance.png", "convergence.png", "coupled.png"}, log.str());
    const auto blocks = readBlocks(dir.path() / "coupled.dat");
    ASSERT_EQ(blocks.size(), 5u); // 4 fields, then the means per record
    for (std::size_t k = 0; k < 4; ++k) ASSERT_EQ(blocks[k].size(), 3u) << "field " << k;
    // Records in the order of first appearance; mean over the fields = base + 0.5 * 1.5.
    const std::vector<std::pair<std::string, double>> expected{{"RSN1063", 20.75}, {"RSN779", 8.75}, {"RSN1086", 14.75}};
    ASSERT_EQ(blocks[4].size(), 3u);
    for (std::size_t r = 0; r < 3; ++r) {
        EXPECT_EQ(blocks[4][r][5], expected[r].first);
        EXPECT_DOUBLE_EQ(number(blocks[4][r][1]), expected[r].second);
        EXPECT_EQ(number(blocks[4][r][2]), expected[r].second - 0.75);
        EXPECT_EQ(number(blocks[4][r][3]), expected[r].second + 0.75);
        EXPECT_EQ(blocks[4][r][4], "4");
    }
    // Field 2's run-out on record RSN779 (position 2): 8 + 1.
    EXPECT_EQ(blocks[2][1][1], "2");
    EXPECT_EQ(number(blocks[2][1][2]), 9.0);
}

TEST(StudyFigures, SweptFactorAndScalarWithLinesPerGroup)
{
    TemporaryDirectory dir;
    const StudyResults study = sweepStudy();
    FigureOptions o;
    o.sweptFactor = "pga";
    o.sweptScalar = "nParticles";
    std::ostringstream log;
    const FiguresWritten w = writeStudyFigures(dir.path(), study, o, log);
    expectPngs(w, {"histogram.png", "boxPlots.png", "convergence.png", "exceedance.png", "finalRunoutAgainstPga.png",
                   "finalRunoutAgainstNParticles.png"},
               log.str());
    // Blocks 0..2: RSN1063, RSN779, all; one row per PGA, ascending: x mean min max count.
    const auto b = readBlocks(dir.path() / "finalRunoutAgainstPga.dat");
    ASSERT_EQ(b.size(), 6u);
    const double pga[4] = {0.2, 0.3, 0.4, 0.5};
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(number(b[0][i][0]), pga[i]);
        EXPECT_NEAR(number(b[0][i][1]), 10 * pga[i] + 0.5, 1e-14);
        EXPECT_NEAR(number(b[1][i][1]), 5 * pga[i] + 0.5, 1e-14);
        EXPECT_NEAR(number(b[2][i][1]), 7.5 * pga[i] + 0.5, 1e-14);
        EXPECT_EQ(b[2][i][4], "4");
    }
    EXPECT_EQ(b[3].size(), 8u); // RSN1063's members
    const auto n = readBlocks(dir.path() / "finalRunoutAgainstNParticles.dat");
    ASSERT_EQ(n[2].size(), 2u); // 1000 and 2000 particles
    EXPECT_EQ(number(n[2][1][0]), 2000.0);
    // Mean over all members with field 1: 7.5 * mean(pga) + 1 = 7.5 * 0.35 + 1.
    EXPECT_NEAR(number(n[2][1][1]), 7.5 * 0.35 + 1, 1e-14);
}

TEST(StudyFigures, FactorsThatCannotBeDrawnAreErrors)
{
    const StudyResults study = sweepStudy();
    FigureOptions o;
    o.sweptFactor = "groundMotion";
    const std::string words = errorOf([&] { chooseStudyFigures(study, o); });
    EXPECT_NE(words.find("'RSN1063', not a number"), std::string::npos) << words;
    o.sweptFactor = "damping";
    const std::string missing = errorOf([&] { chooseStudyFigures(study, o); });
    EXPECT_NE(missing.find("'damping' named for the sweep is not a factor of member '" + study.members[0].name + "'"), std::string::npos)
        << missing;
    o.sweptFactor.clear();
    o.recordFactor = "groundMotion";
    EXPECT_NE(errorOf([&] { chooseStudyFigures(study, o); }).find("needs both"), std::string::npos);
    o.seriesFactor = "groundMotion";
    EXPECT_NE(errorOf([&] { chooseStudyFigures(study, o); }).find("are both"), std::string::npos);
    o = {};
    o.sweptScalar = "peakRunout";
    EXPECT_NE(errorOf([&] { chooseStudyFigures(study, o); }).find("'peakRunout'"), std::string::npos);
}
