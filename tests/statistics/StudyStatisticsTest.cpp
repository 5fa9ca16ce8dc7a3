// The statistics file and the tables of a study: a grouped study whose numbers are worked here
// by the textbook formulas (sums of the values written below), read back with core's Dictionary
// reader and as gnuplot tables; and the errors of bad input (an empty group, no members, a member
// without the run-out, mixed grouped and ungrouped members, names that cannot be keys).

#include "Support.hpp"

#include "core/FoamFile.hpp"
#include "statistics/StudyStatistics.hpp"

#include <algorithm>
#include <numeric>

using namespace periSlide;
using namespace periSlide::test;

namespace {

// Two ground-motion groups, interleaved so that the order of first appearance (pulseLike first)
// differs from the alphabetical one.
const std::vector<double> pulseRunouts{10, 12, 14, 16, 18};
const std::vector<double> nonPulseRunouts{3, 5, 7, 9};

StudyResults groupedStudy()
{
    StudyResults r;
    for (std::size_t i = 0; i < 5; ++i) {
        StudyMember p;
        p.name = "cohesionField" + std::to_string(i) + "-groundMotionRSN" + std::to_string(100 + i);
        p.group = "pulseLike";
        p.factors = {{"cohesionField", std::to_string(i)}, {"groundMotion", "RSN" + std::to_string(100 + i)}};
        p.scalars = {{"finalRunout", pulseRunouts[i]}, {"peakRunout", pulseRunouts[i] + 1.5}, {"finalTime", 12}};
        if (i == 0) p.scalars["nParticles"] = 2369; // only some members: not summarised
        r.members.push_back(p);
        if (i < 4) {
            StudyMember q;
            q.name = "cohesionField" + std::to_string(i) + "-groundMotionRSN" + std::to_string(200 + i);
            q.group = "nonPulse";
            q.factors = {{"cohesionField", std::to_string(i)}, {"groundMotion", "RSN" + std::to_string(200 + i)}};
            q.scalars = {{"finalRunout", nonPulseRunouts[i]}, {"peakRunout", nonPulseRunouts[i] + 0.5}, {"finalTime", 11.5}};
            r.members.push_back(q);
        }
    }
    return r;
}

double textbookMean(const std::vector<double>& x) { return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size()); }

double textbookSd(const std::vector<double>& x)
{
    double s = 0, ss = 0;
    for (double v : x) {
        s += v;
        ss += v * v;
    }
    const double n = static_cast<double>(x.size());
    return std::sqrt((ss - s * s / n) / (n - 1));
}

double textbookMedian(std::vector<double> x)
{
    std::sort(x.begin(), x.end());
    const std::size_t n = x.size();
    return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

void expectTopLevel(const Dictionary& g, const std::vector<double>& x, const std::string& name)
{
    SCOPED_TRACE(name);
    EXPECT_EQ(g.get<int>("count"), static_cast<int>(x.size()));
    EXPECT_DOUBLE_EQ(g.get<double>("mean"), textbookMean(x));
    EXPECT_NEAR(g.get<double>("standardDeviation"), textbookSd(x), 1e-13);
    EXPECT_NEAR(g.get<double>("CoV"), textbookSd(x) / textbookMean(x), 1e-13);
    EXPECT_DOUBLE_EQ(g.get<double>("median"), textbookMedian(x));
    EXPECT_EQ(g.get<double>("min"), *std::min_element(x.begin(), x.end()));
    EXPECT_EQ(g.get<double>("max"), *std::max_element(x.begin(), x.end()));
}

} // namespace

TEST(StudyStatistics, StatisticsFileHoldsEachGroupsNumbers)
{
    TemporaryDirectory dir;
    const StudyResults study = groupedStudy();
    std::ostringstream log;
    const StudyStatistics st = writeStudyStatistics(dir.path() / "postProcessing/study", study, {}, log);
    EXPECT_NE(log.str().find("nParticles"), std::string::npos) << "the partial scalar is named: " << log.str();

    const Dictionary d = readDictionaryFile(dir.path() / "postProcessing/study/statistics", "dictionary");
    EXPECT_EQ(d.subDict("FoamFile").get<std::string>("object"), "statistics");
    EXPECT_EQ(d.get<std::vector<std::string>>("groups"), (std::vector<std::string>{"pulseLike", "nonPulse"}));
    EXPECT_EQ(d.get<std::vector<std::string>>("scalars"), (std::vector<std::string>{"finalRunout", "finalTime", "peakRunout"}));
    EXPECT_EQ(d.get<int>("bootstrapResamples"), 2000);
    EXPECT_EQ(d.get<double>("confidenceLevel"), 0.95);
    // The groups in the order of first appearance, then all.
    std::vector<std::string> groupKeys;
    for (const auto& k : d.subDictKeys())
        if (k != "FoamFile" && k != "definitions") groupKeys.push_back(k);
    EXPECT_EQ(groupKeys, (std::vector<std::string>{"pulseLike", "nonPulse", "all"}));

    std::vector<double> all = pulseRunouts;
    for (std::size_t i = 0; i < nonPulseRunouts.size(); ++i) all.insert(all.begin() + static_cast<std::ptrdiff_t>(2 * i + 1), nonPulseRunouts[i]);
    expectTopLevel(d.subDict("pulseLike"), pulseRunouts, "pulseLike");
    expectTopLevel(d.subDict("nonPulse"), nonPulseRunouts, "nonPulse");
    expectTopLevel(d.subDict("all"), all, "all");
    // statistics/all/mean is the mean final run-out: 94 / 9.
    EXPECT_DOUBLE_EQ(d.subDict("all").get<double>("mean"), 94.0 / 9.0);

    // Each scalar's sub-dictionary.
    const Dictionary& fr = d.subDict("all").subDict("finalRunout");
    // Sorted: 3 5 7 9 10 12 14 16 18; type 7, h = 8 p.
    EXPECT_NEAR(fr.get<double>("quantile5"), 3 + 0.4 * 2, 1e-13);   // h = 0.4
    EXPECT_NEAR(fr.get<double>("quantile16"), 5 + 0.28 * 2, 1e-13); // h = 1.28
    EXPECT_NEAR(fr.get<double>("quantile25"), 7.0, 1e-13);          // h = 2
    EXPECT_NEAR(fr.get<double>("quantile84"), 14 + 0.72 * 2, 1e-13); // h = 6.72
    EXPECT_NEAR(fr.get<double>("quantile95"), 16 + 0.6 * 2, 1e-13);  // h = 7.6
    const auto ci = fr.get<std::vector<double>>("meanConfidenceInterval");
    ASSERT_EQ(ci.size(), 2u);
    EXPECT_LT(ci[0], 94.0 / 9.0);
    EXPECT_GT(ci[1], 94.0 / 9.0);
    EXPECT_EQ(fr.get<double>("confidenceLevel"), 0.95);
    const Dictionary& peak = d.subDict("nonPulse").subDict("peakRunout");
    EXPECT_DOUBLE_EQ(peak.get<double>("mean"), 6.5);
    EXPECT_EQ(peak.get<double>("max"), 9.5);
    const Dictionary& time = d.subDict("all").subDict("finalTime");
    EXPECT_DOUBLE_EQ(time.get<double>("mean"), (5 * 12 + 4 * 11.5) / 9.0);
    EXPECT_FALSE(d.subDict("all").found("nParticles"));
    // What the file says equals what the API returned.
    EXPECT_EQ(ci[0], st.all().of("finalRunout").meanConfidenceInterval.low);
    EXPECT_EQ(ci[1], st.all().of("finalRunout").meanConfidenceInterval.high);
}

TEST(StudyStatistics, OneMemberGroupsWriteNan)
{
    TemporaryDirectory dir;
    StudyResults r;
    r.members.push_back({"a", "g1", {}, {{"finalRunout", 4}}});
    r.members.push_back({"b", "g2", {}, {{"finalRunout", 6}}});
    r.members.push_back({"c", "g2", {}, {{"finalRunout", 8}}});
    std::ostringstream log;
    writeStudyStatistics(dir.path(), r, {}, log);
    const Dictionary d = readDictionaryFile(dir.path() / "statistics");
    // (As written: a number PeriSlide reads must be finite, so `nan`, "undefined", is checked as
    // the word the file holds.)
    auto written = [&](const Dictionary& g, const std::string& key) { return g.entry(key).values.at(0); };
    EXPECT_EQ(written(d.subDict("g1"), "standardDeviation").text, "nan");
    EXPECT_EQ(written(d.subDict("g1"), "CoV").text, "nan");
    const Value ci = written(d.subDict("g1").subDict("finalRunout"), "meanConfidenceInterval");
    ASSERT_EQ(ci.items.size(), 2u);
    EXPECT_TRUE(ci.items[0].text == "nan" && ci.items[1].text == "nan");
    EXPECT_EQ(d.subDict("g1").get<double>("mean"), 4.0);
    EXPECT_DOUBLE_EQ(d.subDict("g2").get<double>("standardDeviation"), std::sqrt(2.0));
    // An ungrouped study has `all` only.
    StudyResults u;
    u.members.push_back({"a", "", {}, {{"finalRunout", 4}}});
    u.members.push_back({"b", "", {}, {{"finalRunout", 5}}});
    writeStudyStatistics(dir.path() / "u", u, {}, log);
    const Dictionary du = readDictionaryFile(dir.path() / "u/statistics");
    EXPECT_EQ(du.get<std::vector<std::string>>("groups"), std::vector<std::string>{});
    EXPECT_TRUE(du.isDictionary("all"));
    EXPECT_EQ(du.subDict("all").get<double>("mean"), 4.5);
}

TEST(StudyStatistics, TablesHoldTheSameNumbers)
{
    TemporaryDirectory dir;
    const StudyResults study = groupedStudy();
    std::ostringstream log;
    writeStudyStatistics(dir.path(), study, {}, log);

    // groupTable.dat: group count mean sd CoV min max median q25 q75 meanLow meanHigh.
    const auto table = readBlocks(dir.path() / "groupTable.dat");
    ASSERT_EQ(table.size(), 1u);
    ASSERT_EQ(table[0].size(), 3u);
    EXPECT_EQ(table[0][0][0], "pulseLike");
    EXPECT_EQ(table[0][1][0], "nonPulse");
    EXPECT_EQ(table[0][2][0], "all");
    const auto& pulse = table[0][0];
    ASSERT_EQ(pulse.size(), 12u);
    EXPECT_EQ(pulse[1], "5");
    EXPECT_DOUBLE_EQ(number(pulse[2]), 14.0);
    EXPECT_NEAR(number(pulse[3]), std::sqrt(10.0), 1e-14);
    EXPECT_NEAR(number(pulse[4]), std::sqrt(10.0) / 14, 1e-14);
    EXPECT_EQ(number(pulse[5]), 10.0);
    EXPECT_EQ(number(pulse[6]), 18.0);
    EXPECT_EQ(number(pulse[7]), 14.0);

    // members.dat: one row per member, in the study's order.
    const auto members = readBlocks(dir.path() / "members.dat");
    ASSERT_EQ(members[0].size(), study.members.size());
    EXPECT_EQ(members[0][1][1], study.members[1].name);
    EXPECT_EQ(members[0][1][2], "nonPulse");

    // convergence.dat: the running mean of every prefix, per group and all; CoV nan at n = 1.
    const auto conv = readBlocks(dir.path() / "convergence.dat");
    ASSERT_EQ(conv.size(), 3u);
    std::vector<double> all;
    for (const auto& m : study.members) all.push_back(m.scalars.at("finalRunout"));
    ASSERT_EQ(conv[2].size(), all.size());
    for (std::size_t k = 0; k < all.size(); ++k) {
        const std::vector<double> prefix(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k + 1));
        EXPECT_EQ(conv[2][k][0], std::to_string(k + 1));
        EXPECT_NEAR(number(conv[2][k][1]), textbookMean(prefix), 1e-13);
        if (k == 0) EXPECT_EQ(conv[2][k][3], "nan");
        else EXPECT_NEAR(number(conv[2][k][3]), textbookSd(prefix) / textbookMean(prefix), 1e-13);
    }
    EXPECT_NEAR(number(conv[1].back()[1]), 6.0, 1e-14);

    // exceedance.dat: P(X > x) counted here, the band of half-width sqrt(ln 40 / (2 n)).
    const auto exc = readBlocks(dir.path() / "exceedance.dat");
    ASSERT_EQ(exc.size(), 3u);
    ASSERT_EQ(exc[2].size(), 9u);
    const double eps = std::sqrt(std::log(40.0) / 18);
    for (const auto& row : exc[2]) {
        const double x = number(row[0]);
        const double p = static_cast<double>(std::count_if(all.begin(), all.end(), [&](double v) { return v > x; })) / 9;
        EXPECT_NEAR(number(row[1]), p, 1e-15);
        EXPECT_NEAR(number(row[2]), std::max(0.0, p - eps), 1e-15);
        EXPECT_NEAR(number(row[3]), std::min(1.0, p + eps), 1e-15);
    }

    // histogram.dat: Sturges, ceil(log2 9) + 1 = 5 bins from 3 to 18; every value counted once
    // in the bin that holds it.
    const auto hist = readBlocks(dir.path() / "histogram.dat");
    ASSERT_EQ(hist.size(), 2u);
    ASSERT_EQ(hist[0].size(), 5u);
    EXPECT_EQ(number(hist[0][0][0]), 3.0);
    EXPECT_EQ(number(hist[0][4][1]), 18.0);
    std::size_t total = 0;
    for (std::size_t b = 0; b < 5; ++b) {
        const auto& row = hist[0][b];
        const double lo = number(row[0]), hi = number(row[1]);
        const auto inBin = [&](double v) { return v >= lo && (v < hi || (b == 4 && v == hi)); };
        EXPECT_EQ(std::stoul(row[3]), static_cast<std::size_t>(std::count_if(all.begin(), all.end(), inBin))) << "bin " << b;
        EXPECT_EQ(std::stoul(row[5]), static_cast<std::size_t>(std::count_if(pulseRunouts.begin(), pulseRunouts.end(), inBin)));
        EXPECT_EQ(std::stoul(row[6]), static_cast<std::size_t>(std::count_if(nonPulseRunouts.begin(), nonPulseRunouts.end(), inBin)));
        EXPECT_NEAR(number(row[4]), std::stod(row[3]) / (9 * 3.0), 1e-15); // density, width 3
        total += std::stoul(row[3]);
    }
    EXPECT_EQ(total, 9u);
    ASSERT_EQ(hist[1].size(), 9u);
    EXPECT_EQ(number(hist[1][1][1]), 3.0);
    EXPECT_EQ(hist[1][1][2], "2"); // nonPulse is the second group
}

TEST(StudyStatistics, GroupOrderCanBeGivenAndAnEmptyGroupIsAnError)
{
    const StudyResults study = groupedStudy();
    StudyStatisticsOptions o;
    o.groups = {"nonPulse", "pulseLike"};
    const StudyStatistics st = computeStudyStatistics(study, o);
    EXPECT_EQ(st.groups[0].name, "nonPulse");
    EXPECT_EQ(st.groups[2].name, "all");

    o.groups = {"pulseLike", "nonPulse", "farField"};
    const std::string empty = errorOf([&] { computeStudyStatistics(study, o); });
    EXPECT_NE(empty.find("group 'farField' has no finished members (n = 0)"), std::string::npos) << empty;
    o.groups = {"pulseLike"};
    const std::string unlisted = errorOf([&] { computeStudyStatistics(study, o); });
    EXPECT_NE(unlisted.find("group 'nonPulse' is not among the study's groups"), std::string::npos) << unlisted;
}

TEST(StudyStatistics, BadInputIsAnErrorNamingTheMember)
{
    EXPECT_NE(errorOf([] { computeStudyStatistics(StudyResults{}); }).find("no finished members"), std::string::npos);

    StudyResults missing = groupedStudy();
    missing.members[3].scalars.erase("finalRunout");
    const std::string m = errorOf([&] { computeStudyStatistics(missing); });
    EXPECT_NE(m.find("member '" + missing.members[3].name + "' has no scalar 'finalRunout'"), std::string::npos) << m;

    StudyResults mixed = groupedStudy();
    mixed.members[2].group = "";
    const std::string x = errorOf([&] { computeStudyStatistics(mixed); });
    EXPECT_NE(x.find("member '" + mixed.members[2].name + "' has no group"), std::string::npos) << x;

    StudyResults reserved = groupedStudy();
    reserved.members[0].group = "all";
    EXPECT_NE(errorOf([&] { computeStudyStatistics(reserved); }).find("reserved"), std::string::npos);

    StudyResults blank = groupedStudy();
    blank.members[0].group = "near fault";
    EXPECT_NE(errorOf([&] { computeStudyStatistics(blank); }).find("cannot be a dictionary keyword"), std::string::npos);

    StudyResults notFinite = groupedStudy();
    notFinite.members[4].scalars["finalRunout"] = std::nan("");
    const std::string nf = errorOf([&] { computeStudyStatistics(notFinite); });
    EXPECT_NE(nf.find("finalRunout of group 'pulseLike'"), std::string::npos) << nf;
}
