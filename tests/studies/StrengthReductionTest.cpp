// The strength-reduction method: the bisection against synthetic judges with a known threshold
// (the bracket must hold the threshold, be no wider than the tolerance, and take the trials that
// halving gives), the reduction of the soil's strength (c/SRF, atan(tan(phi)/SRF), the dictionary's
// comments kept), of a 0/cohesion field, the errors of bad input with file:line, and the trial
// machinery with stand-in pdFoam and computeRunout scripts (a failing child is named with its log;
// a resumed search does not run a judged trial again; a trial made from other inputs is made again).

#include "ErrorOf.hpp"
#include "TemporaryDirectory.hpp"
#include "core/AtomicFile.hpp"
#include "core/Field.hpp"
#include "core/FoamFile.hpp"
#include "studies/ReducedStrength.hpp"
#include "studies/StrengthReduction.hpp"
#include "studies/StrengthReductionSearch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

using namespace periSlide;
namespace fs = std::filesystem;
using test::errorOf;

namespace {

const double pi = std::acos(-1.0);

StrengthReductionSettings settingsOf(const std::string& text)
{
    const Dictionary d = Dictionary::parse(text, "strengthReductionDict");
    return StrengthReductionSettings::read(d);
}

/// A judge that fails every SRF above `threshold`, counting its calls.
struct ThresholdJudge {
    double threshold;
    int calls = 0;
    SrfTrial operator()(double srf)
    {
        ++calls;
        SrfTrial t;
        t.failed = srf > threshold;
        t.runout = t.failed ? 1.0 : 0.01;
        return t;
    }
};

StrengthReductionResult search(const StrengthReductionSettings& s, ThresholdJudge& judge)
{
    std::ostringstream log;
    return bisectStrengthReduction(s, [&](double srf) { return judge(srf); }, log);
}

} // namespace

TEST(StrengthReductionSearch, BracketHoldsTheThresholdWithinTheToleranceInTheTrialsHalvingGives)
{
    for (double threshold : {1.0001, 1.23456, 1.6180339887, 2.4999}) {
        const auto s = settingsOf("factors (1.0 2.5);\ntolerance 0.02;\ncriterion { type runout; limit 0.1; }\n");
        ThresholdJudge judge{threshold};
        const auto r = search(s, judge);
        EXPECT_LE(r.lower, threshold) << threshold;
        EXPECT_GT(r.upper, threshold) << threshold;
        EXPECT_LE(r.upper - r.lower, 0.02) << threshold;
        EXPECT_GT(r.upper - r.lower, 0.01) << "one halving too many at " << threshold;
        const int expected = 2 + static_cast<int>(std::ceil(std::log2(1.5 / 0.02)));  // 9
        EXPECT_EQ(static_cast<int>(r.trials.size()), expected) << threshold;
        EXPECT_EQ(judge.calls, expected);
        EXPECT_EQ(s.expectedTrials(), expected);
        ASSERT_GE(r.trials.size(), 2u);
        EXPECT_EQ(r.trials[0].srf, 1.0);  // the bracket first, lower then upper
        EXPECT_EQ(r.trials[1].srf, 2.5);
        for (const auto& t : r.trials) EXPECT_EQ(t.failed, t.srf > threshold) << t.srf;
        EXPECT_DOUBLE_EQ(r.factorOfSafety(), 0.5 * (r.lower + r.upper));
    }
}

TEST(StrengthReductionSearch, ExactHalvingsAndABracketAlreadyNarrowEnough)
{
    // (2 - 1) / 0.125 = 8: exactly three halvings, the last reaching the tolerance itself.
    ThresholdJudge judge{1.3};
    auto r = search(settingsOf("factors (1 2); tolerance 0.125; criterion { type runout; limit 0.1; }"), judge);
    EXPECT_EQ(r.trials.size(), 5u);
    EXPECT_EQ(r.lower, 1.25);
    EXPECT_EQ(r.upper, 1.375);
    // 0.8 / 8 = 0.1 in decimals, not quite in binary: still three halvings.
    ThresholdJudge judge2{1.0};
    r = search(settingsOf("factors (0.9 1.7); tolerance 0.1; criterion { type runout; limit 0.1; }"), judge2);
    EXPECT_EQ(r.trials.size(), 5u);
    EXPECT_LE(r.lower, 1.0);
    EXPECT_GT(r.upper, 1.0);
    ThresholdJudge judge3{1.3};
    r = search(settingsOf("factors (1 2); tolerance 5; criterion { type runout; limit 0.1; }"), judge3);
    EXPECT_EQ(r.trials.size(), 2u);
    EXPECT_EQ(r.factorOfSafety(), 1.5);
}

TEST(StrengthReductionSearch, MiddlesAreDecimalsSoThatTrialsAreNamedByTheFactor)
{
    // 0.5 * (1.45 + 1.48) is 1.4649999999999999 in binary: the trial would be SRF_1.4649999999999999.
    ThresholdJudge judge{1.46};
    const auto r = search(settingsOf("factors (1.42 1.48); tolerance 0.01; criterion { type runout; limit 0.1; }"), judge);
    std::vector<std::string> names;
    for (const auto& t : r.trials) names.push_back(formatNumber(t.srf));
    EXPECT_EQ(names, (std::vector<std::string>{"1.42", "1.48", "1.45", "1.465", "1.4575"}));
}

TEST(StrengthReductionSearch, ABracketThatDoesNotHoldTheFailureIsAnErrorAtTheFactorsLine)
{
    const auto s = settingsOf("tolerance 0.02;\nfactors (1.2 2.5);\ncriterion { type runout; limit 0.1; }\n");
    ThresholdJudge weak{1.1};
    std::string e = errorOf([&] { search(s, weak); });
    EXPECT_NE(e.find("strengthReductionDict:2:"), std::string::npos) << e;
    EXPECT_NE(e.find("fails at the lower"), std::string::npos) << e;
    EXPECT_EQ(weak.calls, 1);  // the upper end is not tried
    ThresholdJudge strong{3.0};
    e = errorOf([&] { search(s, strong); });
    EXPECT_NE(e.find("strengthReductionDict:2:"), std::string::npos) << e;
    EXPECT_NE(e.find("stands at the upper"), std::string::npos) << e;
}

TEST(StrengthReductionSearch, BadSettingsNameTheFileLineAndKey)
{
    const std::string criterion = "criterion\n{\n    type runout;\n    limit 0.1;\n}\n";
    struct Case {
        std::string text, where, what;
    };
    const std::vector<Case> cases = {
        {"factors (2.5 1.0);\ntolerance 0.02;\n" + criterion, "strengthReductionDict:1:", "must come first and be less"},
        {"factors (1 1);\ntolerance 0.02;\n" + criterion, "strengthReductionDict:1:", "less than the upper"},
        {"factors (1 2 3);\ntolerance 0.02;\n" + criterion, "strengthReductionDict:1:", "(lower upper)"},
        {"factors (-1 2);\ntolerance 0.02;\n" + criterion, "strengthReductionDict:1:", "positive"},
        {"factors (1 2);\ntolerance 0;\n" + criterion, "strengthReductionDict:2:", "keyword 'tolerance'"},
        {"factors (1 2);\ntolerance -0.1;\n" + criterion, "strengthReductionDict:2:", "keyword 'tolerance'"},
        {"factors (1 2);\ntolerance 0.02;\ncriterion\n{\n    type displacement;\n    limit 0.1;\n}\n", "strengthReductionDict:5:",
         "runout"},
        {"factors (1 2);\ntolerance 0.02;\ncriterion\n{\n    type runout;\n    limit 0;\n}\n", "strengthReductionDict:6:",
         "keyword 'limit'"},
        {"factors (1 2);\ntolerance 0.02;\n" + criterion + "keepTrials maybe;\n", "strengthReductionDict:8:", "latest"},
        {"factors (1 2);\ntolerance 0.02;\ncriterion\n{\n    type moving;\n    rate -1;\n    window 1;\n}\n",
         "strengthReductionDict:6:", "keyword 'rate'"},
        {"factors (1 2);\ntolerance 0.02;\ncriterion\n{\n    type moving;\n    rate 0.01;\n}\n", "strengthReductionDict:",
         "'window'"},
    };
    for (const auto& c : cases) {
        const std::string e = errorOf([&] { settingsOf(c.text); });
        EXPECT_NE(e.find(c.where), std::string::npos) << c.text << "\n -> " << e;
        EXPECT_NE(e.find(c.what), std::string::npos) << c.text << "\n -> " << e;
    }
}

TEST(ReducedStrength, CohesionOverSrfAndTheTangentOfTheAnglesOverSrf)
{
    SoilStrength s;
    s.cohesion = 10e3;
    s.frictionAngle = 20;
    s.dilationAngle = 9;
    const SoilStrength r = reduceStrength(s, 2.0);
    EXPECT_EQ(r.cohesion, 5000);
    // tan(20 deg) / 2 = 0.18198511713310117... -> 10.3141048156 deg; tan(9 deg) / 2 -> 4.5279302647 deg
    // (by hand: the tutorial quoted 10.314 and 4.528 before this utility existed).
    EXPECT_NEAR(r.frictionAngle, 10.314, 5e-4);
    EXPECT_NEAR(*r.dilationAngle, 4.528, 5e-4);
    for (double srf : {0.8, 1.37, 2.5}) {
        const SoilStrength q = reduceStrength(s, srf);
        // sin/cos form of the same reduction: tan(phi_r) = sin(phi) / (SRF cos(phi)).
        EXPECT_NEAR(q.frictionAngle, std::atan2(std::sin(20 * pi / 180), srf * std::cos(20 * pi / 180)) * 180 / pi, 1e-12);
        EXPECT_NEAR(std::tan(*q.dilationAngle * pi / 180) * srf, std::tan(9 * pi / 180), 1e-14);
        EXPECT_DOUBLE_EQ(q.cohesion * srf, 10e3);
    }
    EXPECT_FALSE(reduceStrength(SoilStrength{1, 10, {}, {}}, 2).dilationAngle.has_value());
}

TEST(ReducedStrength, MaterialPropertiesEditedInPlaceWithItsComments)
{
    test::TemporaryDirectory dir;
    const std::string head = "FoamFile { version 2.0; format ascii; class dictionary; object materialProperties; }\n"
                             "// Table 1 soil\nmodel           druckerPrager;\nrho 2000;   // kg/m^3\nE 100e6;\nnu 0.3;\n";
    const fs::path file = dir.write("materialProperties", head + "cohesion        10e3;   // Pa (c')\n"
                                                                 "/* the angles */ frictionAngle 20;  // degrees\n"
                                                                 "dilationAngle   9;   // degrees\nbeta 1;\n");
    const SoilStrength s = readSoilStrength(file);
    EXPECT_EQ(s.cohesion, 10e3);
    EXPECT_EQ(s.frictionAngle, 20);
    EXPECT_EQ(*s.dilationAngle, 9);
    EXPECT_FALSE(s.tensionCutoff);
    const SoilStrength r = reduceStrength(s, 1.6);
    writeSoilStrength(file, r);
    EXPECT_EQ(readFileToString(file), head + "cohesion        " + formatNumber(10e3 / 1.6) + ";   // Pa (c')\n" +
                                          "/* the angles */ frictionAngle " + formatNumber(r.frictionAngle) + ";  // degrees\n" +
                                          "dilationAngle   " + formatNumber(*r.dilationAngle) + ";   // degrees\nbeta 1;\n");
    const SoilStrength back = readSoilStrength(file);
    EXPECT_EQ(back.cohesion, 10e3 / 1.6);
    EXPECT_EQ(back.frictionAngle, r.frictionAngle);

    // A tension cut-off is a strength too; no dilationAngle: none written.
    const fs::path f2 = dir.write("m2", "model druckerPrager;\ncohesion 4000;\nfrictionAngle 30;\ntensionCutoff 1000;\n");
    writeSoilStrength(f2, reduceStrength(readSoilStrength(f2), 2));
    EXPECT_EQ(readFileToString(f2), "model druckerPrager;\ncohesion 2000;\nfrictionAngle " + formatNumber(reducedAngle(30, 2)) +
                                        ";\ntensionCutoff 500;\n");

    // The old spelling of the model's name, as pdFoam still reads it (with a warning).
    const fs::path f3 = dir.write("m3", "model DruckerPrager;\ncohesion 4000;\nfrictionAngle 30;\n");
    EXPECT_EQ(readSoilStrength(f3).cohesion, 4000);
}

TEST(ReducedStrength, BadMaterialsNameTheFileAndLine)
{
    test::TemporaryDirectory dir;
    auto err = [&](const std::string& text) { return errorOf([&] { readSoilStrength(dir.write("materialProperties", text)); }); };
    std::string e = err("model LinearElastic;\nE 1e6;\n");
    EXPECT_NE(e.find("materialProperties:1:"), std::string::npos) << e;
    EXPECT_NE(e.find("Drucker-Prager"), std::string::npos) << e;
    e = err("model druckerPrager;\ncohesion 1e4;\nfrictionAngle 20;\nHc -1e5;\nresidualCohesion 0;\n");
    EXPECT_NE(e.find("materialProperties:4:"), std::string::npos) << e;
    EXPECT_NE(e.find("not supported"), std::string::npos) << e;
    e = err("model druckerPrager;\ncohesion 1e4;\nfrictionAngle 95;\n");
    EXPECT_NE(e.find("materialProperties:3:"), std::string::npos) << e;
    e = err("model druckerPrager;\ncohesion 1e4;\nfrictionAngle 20;\ndilationAngle 25;\n");
    EXPECT_NE(e.find("materialProperties:4:"), std::string::npos) << e;
}

TEST(ReducedStrength, CohesionFieldDividedAndOtherStrengthFieldsRefused)
{
    test::TemporaryDirectory dir;
    const std::vector<double> c = {1000.0, 2500.25, 7000.5, 1e4 / 3};
    for (WriteFormat format : {WriteFormat::ascii, WriteFormat::binary}) {
        writeField(dir.path() / "0" / "cohesion", c, FieldWriteOptions{WriteFormat::ascii, 17, "0"});
        ASSERT_TRUE(reduceStrengthFields(dir.path() / "0", 1.3, format));
        const auto reduced = readField<double>(dir.path() / "0" / "cohesion");
        ASSERT_EQ(reduced.size(), c.size());
        for (std::size_t i = 0; i < c.size(); ++i) EXPECT_EQ(reduced[i], c[i] / 1.3) << i;  // bit for bit
    }
    test::TemporaryDirectory none;
    EXPECT_FALSE(reduceStrengthFields(none.path() / "0", 1.3, WriteFormat::ascii));
    writeField(dir.path() / "0" / "frictionAngle", std::vector<double>{20, 21}, {});
    try {
        reduceStrengthFields(dir.path() / "0", 1.3, WriteFormat::ascii);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("frictionAngle"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("not supported"), std::string::npos) << e.what();
    }
    EXPECT_EQ(readField<double>(dir.path() / "0" / "cohesion")[0], c[0] / 1.3);  // left as it was
}

namespace {

// Stand-in children: "pdFoam" counts its runs and fails on purpose when FAIL_SRF matches; the
// "computeRunout" run-out is 1 m above SRF 1.6 and 0.01 m below (the SRF read from the trial's record).
const char* const fakePdFoam = R"SH(#!/bin/sh
srf=$(sed -n 's/^SRF *\([^;]*\);.*/\1/p' system/strengthReductionTrial)
echo "pdFoam at SRF $srf in $(pwd)"
echo "$srf" >> ../../../pdFoamRuns
if [ "$srf" = "${FAIL_SRF:-none}" ]; then echo "fails on purpose"; exit 3; fi
mkdir -p 0.5 1
echo D > 0.5/D; echo D > 1/D
)SH";
const char* const fakeComputeRunout = R"SH(#!/bin/sh
srf=$(sed -n 's/^SRF *\([^;]*\);.*/\1/p' system/strengthReductionTrial)
mkdir -p postProcessing/runout
awk -v s="$srf" 'BEGIN { printf "definition \"stand-in\";\nfinalRunout %.17g;\n", (s > 1.6 ? 1 : 0.01) }' \
    > postProcessing/runout/runoutSummary
)SH";

// A computeRunout stand-in with a history: the run-out grows at 0.02 m/s to the end above SRF 1.6,
// and stops growing at t = 1 s below it (both reach about the same final run-out, 0.2 m, so that the
// run-out limit alone could not tell them apart).
const char* const fakeComputeRunoutWithHistory = R"SH(#!/bin/sh
srf=$(sed -n 's/^SRF *\([^;]*\);.*/\1/p' system/strengthReductionTrial)
mkdir -p postProcessing/runout
awk -v s="$srf" 'BEGIN { print "# time runout"; for (t = 0; t <= 6.0001; t += 0.5) {
    r = (s > 1.6) ? 0.08 + 0.02 * t : (t < 1 ? 0.2 * t : 0.2); printf "%.4f %.17g\n", t, r } }' > postProcessing/runout/runout.dat
awk -v s="$srf" 'BEGIN { printf "definition \"stand-in\";\nfinalRunout %.17g;\n", (s > 1.6 ? 0.2 : 0.2) }' \
    > postProcessing/runout/runoutSummary
)SH";

struct StandInCase {
    test::TemporaryDirectory dir;
    fs::path root;
    std::string oldPath;
    explicit StandInCase(const char* computeRunout = fakeComputeRunout,
                         const std::string& criterion = "criterion { type runout; limit 0.1; }")
    {
        root = dir.path() / "slope";
        dir.write("slope/system/controlDict", "endTime 6;\n");
        dir.write("slope/system/strengthReductionDict",
                  "factors (1 2);\ntolerance 0.125;\n" + criterion + "\nkeepTrials summary;\n");
        dir.write("slope/constant/materialProperties", "model druckerPrager; // soil\ncohesion 10e3;\nfrictionAngle 20;\n");
        dir.write("slope/constant/particles/positions", "stand-in\n");
        writeField(root / "0" / "cohesion", std::vector<double>{9e3, 11e3}, {});
        dir.write("slope/postProcessing/slopeStability/slopeStabilitySummary", "factorOfSafety 1.38;\n");
        for (auto [name, text] : {std::pair{"pdFoam", fakePdFoam}, std::pair{"computeRunout", computeRunout}}) {
            dir.write(std::string("bin/") + name, text);
            fs::permissions(dir.path() / "bin" / name, fs::perms::owner_exec, fs::perm_options::add);
        }
        oldPath = std::getenv("PATH");
        ::setenv("PATH", ((dir.path() / "bin").string() + ":" + oldPath).c_str(), 1);
    }
    ~StandInCase() { ::setenv("PATH", oldPath.c_str(), 1); }
    int pdFoamRuns() const
    {
        std::istringstream in(fs::exists(root / "pdFoamRuns") ? readFileToString(root / "pdFoamRuns") : "");
        int n = 0;
        for (std::string line; std::getline(in, line);) ++n;
        return n;
    }
    StrengthReductionResult run() const
    {
        std::ostringstream log;
        const StrengthReduction sr(root, root / "system" / "strengthReductionDict", log);
        return sr.run(log);
    }
};

} // namespace

TEST(StrengthReduction, TrialsMadeRunJudgedAndReusedWhenResumed)
{
    StandInCase c;
    const auto r = c.run();
    EXPECT_EQ(r.lower, 1.5);
    EXPECT_EQ(r.upper, 1.625);
    EXPECT_EQ(c.pdFoamRuns(), 5);
    const fs::path trial = c.root / "postProcessing" / "strengthReduction" / "SRF_1.625";
    // The trial's strength and field are the case's divided by SRF; keepTrials summary: no time directories.
    const SoilStrength s = readSoilStrength(trial / "constant" / "materialProperties");
    EXPECT_EQ(s.cohesion, 10e3 / 1.625);
    EXPECT_NEAR(std::tan(s.frictionAngle * pi / 180) * 1.625, std::tan(20 * pi / 180), 1e-14);
    EXPECT_EQ(readField<double>(trial / "0" / "cohesion")[1], 11e3 / 1.625);
    EXPECT_FALSE(fs::exists(trial / "0.5"));
    EXPECT_FALSE(fs::exists(trial / "1"));
    EXPECT_TRUE(fs::exists(trial / "log.pdFoam"));
    EXPECT_EQ(readDictionaryFile(trial / "postProcessing" / "strengthReduction" / "trialSummary").get<std::string>("verdict"),
              "failed");
    const Dictionary summary = readDictionaryFile(c.root / "postProcessing" / "strengthReduction" / "strengthReductionSummary");
    summary.markAllUsed();
    EXPECT_EQ(summary.get<double>("factorOfSafety"), 1.5625);
    EXPECT_EQ(summary.get<double>("bishopFactorOfSafety"), 1.38);
    EXPECT_DOUBLE_EQ(summary.get<double>("factorOfSafetyRatio"), 1.5625 / 1.38);
    EXPECT_EQ(summary.get<std::string>("upperBoundTrial"), "SRF_1.625");
    EXPECT_EQ(summary.entry("trials").values.at(0).items.size(), 5u);
    EXPECT_TRUE(fs::exists(c.root / "postProcessing" / "strengthReduction" / "trials.dat"));

    // The same search again: every trial judged before, none run.
    const auto again = c.run();
    EXPECT_EQ(c.pdFoamRuns(), 5);
    EXPECT_EQ(again.trials.size(), 5u);
    for (const auto& t : again.trials) EXPECT_TRUE(t.reused);
    EXPECT_EQ(again.upper, r.upper);

    // Other inputs (the case's endTime): every trial made and run again.
    c.dir.write("slope/system/controlDict", "endTime 7;\n");
    c.run();
    EXPECT_EQ(c.pdFoamRuns(), 10);
}

TEST(StrengthReduction, AFailingChildIsAnErrorNamingTheTrialAndItsLog)
{
    StandInCase c;
    ::setenv("FAIL_SRF", "2", 1);
    std::string what;
    try {
        c.run();
    } catch (const Error& e) {
        what = e.what();
    }
    ::unsetenv("FAIL_SRF");
    EXPECT_NE(what.find("SRF_2"), std::string::npos) << what;
    EXPECT_NE(what.find("pdFoam exited with status 3"), std::string::npos) << what;
    EXPECT_NE(what.find("SRF_2/log.pdFoam"), std::string::npos) << what;
}

// criterion moving: the trials that keep moving at the end fail, those at rest stand, whatever their
// final run-out; the rate is the growth over the window (0.02 m/s in the stand-in), not the mean.
TEST(StrengthReduction, MovingCriterionJudgesTheRateOfRunoutAtTheEnd)
{
    StandInCase c(fakeComputeRunoutWithHistory, "criterion { type moving; rate 0.005; window 1; }");
    const auto r = c.run();
    EXPECT_EQ(r.lower, 1.5);
    EXPECT_EQ(r.upper, 1.625);
    for (const auto& t : r.trials) {
        EXPECT_EQ(t.failed, t.srf > 1.6) << t.srf;
        EXPECT_NEAR(t.rate, t.srf > 1.6 ? 0.02 : 0.0, 1e-12) << t.srf;
    }
    const Dictionary summary = readDictionaryFile(c.root / "postProcessing" / "strengthReduction" / "strengthReductionSummary");
    summary.markAllUsed();
    EXPECT_NE(summary.get<std::string>("criterion").find("still grows faster than 0.005 m/s over the last 1 s"),
              std::string::npos);
}
