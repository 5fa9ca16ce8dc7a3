// tabulateRunout's table: summaries written here by hand (the format computeRunout writes) come
// back in the table with exactly their numbers, in the order the dictionary lists the cases; the
// particle count is read from each case's cloudProperties; a missing summary, a misspelt key, a
// malformed case entry and mixed run-out definitions are errors that say where.

#include "core/FoamFile.hpp"
#include "postProcessing/RunoutTable.hpp"

#include "TemporaryDirectory.hpp"

#include "core/GnuplotFigure.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>

using namespace periSlide;
using periSlide::test::TemporaryDirectory;

namespace {

const std::string header = "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object x;\n}\n";

/// A runoutSummary as computeRunout writes it, with the numbers given.
void writeSummary(const TemporaryDirectory& dir, const std::string& folder, double finalRunout, double finalMaxD, double finalTime,
                  const std::string& method = "toeAdvance")
{
    std::ostringstream s;
    s << header << "method " << method << ";\ndefinition \"" << method << " (99th percentile)\";\npercentile 99;\n"
      << "direction (1 0 0);\nfinalTime " << finalTime << ";\nfinalRunout " << finalRunout << ";\n"
      << "finalMaxHorizontalDisplacement " << finalMaxD << ";\npeakRunout " << finalRunout + 0.5 << ";\npeakTime 3;\n";
    dir.write(folder + "/postProcessing/runout/runoutSummary", s.str());
}

RunoutTableSpec specFrom(const TemporaryDirectory& dir, const std::string& body)
{
    const auto file = dir.write("system/tabulateRunoutDict", header + body);
    const Dictionary d = readDictionaryFile(file);
    RunoutTableSpec spec = RunoutTableSpec::read(d);
    d.checkAllKeysUsed("tabulateRunout");
    return spec;
}

struct DatRow {
    double parameter, runout, maxD, time;
    std::string folder;
};

std::vector<DatRow> readDat(const std::filesystem::path& file, std::vector<std::string>& comments)
{
    std::ifstream in(file);
    std::vector<DatRow> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        if (line[0] == '#') {
            comments.push_back(line);
            continue;
        }
        std::istringstream ls(line);
        DatRow r;
        ls >> r.parameter >> r.runout >> r.maxD >> r.time >> r.folder;
        EXPECT_FALSE(ls.fail()) << "unreadable row: " << line;
        rows.push_back(r);
    }
    return rows;
}

std::string errorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(RunoutTable, HoldsEachSummarysNumbersInTheOrderOfTheDictionary)
{
    TemporaryDirectory dir;
    // Deliberately not sorted: the table keeps the order the user gave.
    writeSummary(dir, "pga0.4", 3.25, 3.5, 12);
    writeSummary(dir, "pga0.2", 0.75, 1.125, 11.4);
    writeSummary(dir, "pga0.5", 4.0625, 4.5, 12.6);
    writeSummary(dir, "pga0.3", 1.79, 2.0, 12);
    const auto spec = specFrom(dir, "parameter \"PGA\";\nunits \"g\";\ncases ((pga0.4 0.4) (pga0.2 0.2) (pga0.5 0.5) (pga0.3 0.3));\n");
    std::ostringstream log;
    const RunoutTable table = collectRunoutTable(dir.path(), spec, log);
    writeRunoutTable(dir.path(), table, log);

    std::vector<std::string> comments;
    const auto rows = readDat(dir.path() / "postProcessing/runoutTable/runoutTable.dat", comments);
    ASSERT_EQ(rows.size(), 4u);
    // The numbers the summaries hold (written above), exactly: they are printed with 10 digits and
    // each has fewer, so they read back to the same double.
    const std::vector<DatRow> expected{{0.4, 3.25, 3.5, 12, "pga0.4"},
                                       {0.2, 0.75, 1.125, 11.4, "pga0.2"},
                                       {0.5, 4.0625, 4.5, 12.6, "pga0.5"},
                                       {0.3, 1.79, 2.0, 12, "pga0.3"}};
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_DOUBLE_EQ(rows[i].parameter, expected[i].parameter) << "row " << i;
        EXPECT_DOUBLE_EQ(rows[i].runout, expected[i].runout) << "row " << i;
        EXPECT_DOUBLE_EQ(rows[i].maxD, expected[i].maxD) << "row " << i;
        EXPECT_DOUBLE_EQ(rows[i].time, expected[i].time) << "row " << i;
        EXPECT_EQ(rows[i].folder, expected[i].folder);
    }
    // The header names the run-out definition and the parameter.
    bool definitionNamed = false, parameterNamed = false;
    for (const auto& c : comments) {
        definitionNamed = definitionNamed || c.find("toeAdvance (99th percentile)") != std::string::npos;
        parameterNamed = parameterNamed || c.find("PGA [g]") != std::string::npos;
    }
    EXPECT_TRUE(definitionNamed);
    EXPECT_TRUE(parameterNamed);

    // The printed table has the same rows.
    std::ostringstream printed;
    printRunoutTable(printed, table);
    EXPECT_NE(printed.str().find("pga0.5"), std::string::npos);
    EXPECT_NE(printed.str().find("4.0625"), std::string::npos);

    // The figure, where gnuplot is installed (a PNG starts with the 8-byte PNG signature).
    if (gnuplotAvailable()) {
        std::ifstream png(dir.path() / "postProcessing/runoutTable/runoutTable.png", std::ios::binary);
        char magic[4] = {};
        png.read(magic, 4);
        EXPECT_EQ(std::string(magic + 1, 3), "PNG") << log.str();
    }
}

TEST(RunoutTable, ParticleCountIsReadFromEachCasesCloudProperties)
{
    TemporaryDirectory dir;
    writeSummary(dir, "coarse", 2.5, 2.75, 12);
    writeSummary(dir, "fine", 3.5, 3.75, 12);
    dir.write("coarse/constant/particles/cloudProperties", header + "nDim 2;\nnParticles 544;\ndx 0.95;\n");
    dir.write("fine/constant/particles/cloudProperties", header + "nDim 2;\nnParticles 2369;\ndx 0.45;\n");
    const auto spec = specFrom(dir, "parameter \"particles\";\ncases ((coarse particleCount) (fine particleCount));\n");
    std::ostringstream log;
    const RunoutTable table = collectRunoutTable(dir.path(), spec, log);
    ASSERT_EQ(table.rows.size(), 2u);
    EXPECT_EQ(table.rows[0].parameter, 544);
    EXPECT_EQ(table.rows[1].parameter, 2369);
    EXPECT_EQ(table.rows[1].finalRunout, 3.5);
    EXPECT_EQ(table.axisLabel, "particles");
}

TEST(RunoutTable, AMissingSummaryIsAnErrorNamingTheCaseAndTheFile)
{
    TemporaryDirectory dir;
    writeSummary(dir, "pga0.2", 1, 1, 12);
    const auto spec = specFrom(dir, "parameter PGA;\ncases ((pga0.2 0.2) (pga0.3 0.3));\n");
    std::ostringstream log;
    const std::string message = errorOf([&] { collectRunoutTable(dir.path(), spec, log); });
    EXPECT_NE(message.find("case pga0.3"), std::string::npos) << message;
    EXPECT_NE(message.find((dir.path() / "pga0.3/postProcessing/runout/runoutSummary").string()), std::string::npos) << message;
    // ... and points at the entry of the dictionary that lists it (line 9: after the 7-line header).
    EXPECT_NE(message.find("tabulateRunoutDict:9"), std::string::npos) << message;

    // particleCount without particles: the same, naming cloudProperties.
    const auto spec2 = specFrom(dir, "parameter n;\ncases ((pga0.2 particleCount));\n");
    const std::string message2 = errorOf([&] { collectRunoutTable(dir.path(), spec2, log); });
    EXPECT_NE(message2.find("case pga0.2"), std::string::npos) << message2;
    EXPECT_NE(message2.find("cloudProperties"), std::string::npos) << message2;
}

TEST(RunoutTable, DictionaryMistakesAreReportedWithFileAndLine)
{
    TemporaryDirectory dir;
    // A misspelt key (line 9: the header has 7 lines).
    std::string m = errorOf([&] { specFrom(dir, "parameter PGA;\nunit g;\ncases ((a 1));\n"); });
    EXPECT_NE(m.find("tabulateRunoutDict:9"), std::string::npos) << m;
    EXPECT_NE(m.find("unit"), std::string::npos) << m;
    // A case without its value (line 10).
    m = errorOf([&] { specFrom(dir, "parameter PGA;\nunits g;\ncases ((a 1) (b));\n"); });
    EXPECT_NE(m.find("tabulateRunoutDict:10"), std::string::npos) << m;
    EXPECT_NE(m.find("(folder value)"), std::string::npos) << m;
    // A value that is neither a number nor particleCount.
    m = errorOf([&] { specFrom(dir, "parameter PGA;\ncases ((a 1) (b particleCont));\n"); });
    EXPECT_NE(m.find("tabulateRunoutDict:9"), std::string::npos) << m;
    EXPECT_NE(m.find("particleCont"), std::string::npos) << m;
    // A case listed twice, and an empty list.
    m = errorOf([&] { specFrom(dir, "parameter PGA;\ncases ((a 1) (a 2));\n"); });
    EXPECT_NE(m.find("listed twice"), std::string::npos) << m;
    m = errorOf([&] { specFrom(dir, "parameter PGA;\ncases ();\n"); });
    EXPECT_NE(m.find("empty"), std::string::npos) << m;
}

TEST(RunoutTable, CasesWithDifferentRunoutDefinitionsCannotShareATable)
{
    TemporaryDirectory dir;
    writeSummary(dir, "a", 1, 1, 12, "toeAdvance");
    writeSummary(dir, "b", 2, 2, 12, "maxHorizontalDisplacement");
    const auto spec = specFrom(dir, "parameter PGA;\ncases ((a 0.2) (b 0.3));\n");
    std::ostringstream log;
    const std::string m = errorOf([&] { collectRunoutTable(dir.path(), spec, log); });
    EXPECT_NE(m.find("case b"), std::string::npos) << m;
    EXPECT_NE(m.find("maxHorizontalDisplacement"), std::string::npos) << m;
}
