// The factors' levels set what they say in a member case: the cohesion field's realisations,
// overrides, uniform field and the realisations nearest the mean of an earlier study; the
// ground-motion factor's members, whose case dictionaries give back exactly the motion the study
// classified (synthetic: the same values bit for bit) or the record file with its checksum.

#include "TemporaryDirectory.hpp"
#include "core/AtomicFile.hpp"
#include "core/DictionaryEditor.hpp"
#include "core/FoamFile.hpp"
#include "groundMotion/GroundMotionSource.hpp"
#include "studies/MemberRun.hpp"
#include "studies/RecordChecksum.hpp"
#include "studies/Study.hpp"
#include "studies/StudyFactor.hpp"
#include "studies/StudyRunner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace periSlide;
namespace fs = std::filesystem;

namespace {

/// A base case with the dictionaries the factors edit, and a study folder beside it.
struct Base {
    test::TemporaryDirectory dir;
    fs::path study = dir.path() / "study";
    Base()
    {
        dir.write("base/system/controlDict", "endTime 38;\n");
        dir.write("base/system/setCohesionFieldDict", "mode random;\nCoV 0.2;\nseed 2024;\nrealization 0;\n");
        dir.write("base/system/prepareGroundMotionDict",
                  "motion synthetic;\nsynthetic { model stochastic; seed 2; deltaT 0.005; duration 20; }\n"
                  "record { file \"records/none.AT2\"; format auto; }\nprocessing { targetPGA 0.3; }\n");
        dir.write("base/Allrun", "#!/bin/sh\nexit 0\n");
    }
    StudyManifest make(const std::string& factors, const std::string& extra = "") const
    {
        dir.write("study/system/studyDict", "baseCase \"../base\";\n" + extra + "factors\n{\n" + factors + "\n}\n");
        std::ostringstream log;
        const Study s = Study::read(study, {}, log);
        s.createMembers(log);
        return s.manifest();
    }
    std::string member(const std::string& name, const std::string& file) const
    {
        return readFileToString(memberPath(study, name) / file);
    }
};

std::vector<std::string> names(const StudyManifest& m)
{
    std::vector<std::string> out;
    for (const auto& member : m.members) out.push_back(member.name);
    return out;
}

} // namespace

TEST(StudyFactor, CohesionFieldRealisationsWithOverridesAndTheUniformField)
{
    Base b;
    const StudyManifest m = b.make("field { type cohesionField; first 8; count 3; set { CoV 0.5; } }");
    EXPECT_EQ(names(m), (std::vector<std::string>{"field008", "field009", "field010"}));
    EXPECT_EQ(b.member("field010", "system/setCohesionFieldDict"), "mode random;\nCoV 0.5;\nseed 2024;\nrealization 10;\n");
    Base u;
    const StudyManifest mu = u.make("field { type cohesionField; uniform true; }");
    EXPECT_EQ(names(mu), std::vector<std::string>{"fieldUniform"});
    EXPECT_EQ(u.member("fieldUniform", "system/setCohesionFieldDict"), "mode uniform;\nCoV 0.2;\nseed 2024;\nrealization 0;\n");
    EXPECT_THROW(u.make("field { type cohesionField; uniform true; count 3; }"), InputError);
    EXPECT_THROW(u.make("field { type cohesionField; count 0; }"), InputError);
}

TEST(StudyFactor, AnEntryFactorsKeyMustBeInTheBaseCase)
{
    Base b;
    try {
        b.make("PGA { type entry; file \"system/prepareGroundMotionDict\"; entry processing/targetPG; values (0.2); }");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("studyDict:4"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("targetPGA"), std::string::npos) << "a did-you-mean: " << e.what();
    }
}

TEST(StudyFactor, AnEntryFactorMaySetAKeyInASubDictionaryTheSettingsCreate)
{
    Base b;
    const std::string settings = "settings { criterion { file \"system/controlDict\"; entry bondFailure/type; value criticalStretch; } }\n";
    const StudyManifest m =
        b.make("Gc { type entry; file \"system/controlDict\"; entry bondFailure/energyReleaseRate; values (10 1000); }", settings);
    EXPECT_EQ(names(m), (std::vector<std::string>{"Gc10", "Gc1000"}));
    const Dictionary control = readDictionaryFile(memberPath(b.study, "Gc1000") / "system/controlDict");
    EXPECT_EQ(control.subDict("bondFailure").get<std::string>("type"), "criticalStretch");
    EXPECT_EQ(control.subDict("bondFailure").get<double>("energyReleaseRate"), 1000.0);
    EXPECT_EQ(control.get<double>("endTime"), 38.0);
    // Without the setting the sub-dictionary is nowhere: refused as before.
    Base c;
    EXPECT_THROW(c.make("Gc { type entry; file \"system/controlDict\"; entry bondFailure/energyReleaseRate; values (10); }"), InputError);
    // A setting of another file, or of another sub-dictionary, does not make it.
    Base d;
    EXPECT_THROW(d.make("Gc { type entry; file \"system/controlDict\"; entry bondFailure/energyReleaseRate; values (10); }",
                        "settings { other { file \"system/controlDict\"; entry bondFailures/type; value x; } }\n"),
                 InputError);
}

TEST(StudyFactor, AnEntryFactorMayVaryAKeyTheSettingsAdd)
{
    // The softening study: a setting adds a key the base case lacks (residualCohesion beside
    // softeningDisplacement), a factor varies it; the factor's level wins over the setting.
    Base b;
    const std::string settings = "settings { residual { file \"system/controlDict\"; entry residualCohesion; value 2500; } }\n";
    const StudyManifest m =
        b.make("cr { type entry; file \"system/controlDict\"; entry residualCohesion; values (5000 2500); }", settings);
    EXPECT_EQ(names(m), (std::vector<std::string>{"cr5000", "cr2500"}));
    EXPECT_EQ(readDictionaryFile(memberPath(b.study, "cr5000") / "system/controlDict").get<double>("residualCohesion"), 5000.0);
    EXPECT_EQ(readDictionaryFile(memberPath(b.study, "cr2500") / "system/controlDict").get<double>("residualCohesion"), 2500.0);
    // A setting of another key, or of the same key in another file, does not make it.
    Base c;
    EXPECT_THROW(c.make("cr { type entry; file \"system/controlDict\"; entry residualCohesion; values (1); }",
                        "settings { other { file \"system/controlDict\"; entry residualCohesio; value 1; } }\n"),
                 InputError);
    Base d;
    EXPECT_THROW(d.make("cr { type entry; file \"system/controlDict\"; entry residualCohesion; values (1); }",
                        "settings { other { file \"system/setCohesionFieldDict\"; entry residualCohesion; value 1; } }\n"),
                 InputError);
}

// A level with a substituted dictionary after a number, written into a member as an entry factor
// does (valueText, then setDictionaryEntry): `(3 $sub)` went out as `(3 { a 1; })`, the start of
// the uniform list 3{...}, which the member's file could not take.
TEST(StudyFactor, ALevelWithASubstitutedDictionaryIsWrittenIntoTheMemberAsItReads)
{
    test::TemporaryDirectory dir;
    const auto file = dir.write("controlDict", "endTime 38; // s\n");
    const Dictionary factor = Dictionary::parse("sub { a 1; }\nvalues ((3 $sub));\n");
    setDictionaryEntry(file, "endTime", valueText(factor.entry("values").values.at(0).items.at(0)));
    const Dictionary control = Dictionary::readFile(file);
    const Value& level = control.entry("endTime").values.at(0);
    ASSERT_EQ(level.items.size(), 2u) << readFileToString(file);
    EXPECT_EQ(ValueConverter<double>::from(level.items[0], "level"), 3.0);
    ASSERT_EQ(level.items[1].kind, Value::Kind::Dictionary);
    EXPECT_EQ(level.items[1].dict->get<int>("a"), 1);
}

// A setting of two values, a number then a list, in the member as two values: written one by one
// they went out as `2 (a b)`, which reads as the one sized list 2(a b).
TEST(StudyFactor, ASettingOfANumberThenAListIsTwoValuesInTheMember)
{
    Base b;
    const std::string settings = "settings { pair { file \"system/setCohesionFieldDict\"; entry CoV; value 2 [a b]; } }\n";
    const StudyManifest m = b.make("T { type entry; file \"system/controlDict\"; entry endTime; values (1); }", settings);
    ASSERT_EQ(m.members.size(), 1u);
    const Dictionary d = readDictionaryFile(memberPath(b.study, m.members[0].name) / "system/setCohesionFieldDict");
    ASSERT_EQ(d.entry("CoV").values.size(), 2u) << b.member(m.members[0].name, "system/setCohesionFieldDict");
    EXPECT_EQ(d.entry("CoV").values[0].text, "2");
    EXPECT_EQ(d.entry("CoV").values[1].items.size(), 2u);
}

TEST(StudyFactor, ChooseTakesTheRealisationsWhoseRunoutLiesNearestTheMeanOfAnEarlierStudy)
{
    // An earlier study whose five members' run-outs are 2, 3, 4.5, 5, 6 (realisations 0-4): mean
    // 4.1, so the nearest are realisation 2 (4.5, 0.4 away), then 3 (5, 0.9), then 1 (3, 1.1).
    Base b;
    const StudyManifest earlier = b.make("field { type cohesionField; first 0; count 5; }");
    const double runouts[] = {2, 3, 4.5, 5, 6};
    for (std::size_t i = 0; i < 5; ++i) {
        const fs::path dir = memberPath(b.study, earlier.members[i].name);
        Dictionary s;
        s.setValue("finalRunout", runouts[i]);
        writeDictionaryFile(dir / "postProcessing/runout/runoutSummary", s);
        writeDictionaryFile(dir / "postProcessing/study/memberSummary", s);
    }
    b.dir.write("base2/system/setCohesionFieldDict", "mode random;\nseed 7;\nrealization 0;\n");
    b.dir.write("base2/Allrun", "#!/bin/sh\n");
    b.dir.write("coupled/system/studyDict",
                "baseCase \"../base2\";\nfactors { field { type cohesionField; choose { study \"../study\"; count 3; } } }\n");
    std::ostringstream log;
    const Study coupled = Study::read(b.dir.path() / "coupled", {}, log);
    EXPECT_EQ(names(coupled.manifest()), (std::vector<std::string>{"field002", "field003", "field001"}));
    b.dir.write("coupled/system/studyDict",
                "baseCase \"../base2\";\nfactors { field { type cohesionField; choose { study \"../study\"; count 6; } } }\n");
    EXPECT_THROW(Study::read(b.dir.path() / "coupled", {}, log), InputError) << "only 5 realisations there";
}

TEST(StudyFactor, ASyntheticSuiteMembersCaseGivesBackTheMotionTheStudyClassified)
{
    Base b;
    const StudyManifest m =
        b.make("motion { type groundMotion; groupBy group; suite { nonPulse { model stochastic; count 2; firstSeed 5; "
               "dominantFrequency (1.5 4); duration 10; } } }",
               "groupBy motion;\n");
    ASSERT_EQ(names(m), (std::vector<std::string>{"nonPulse-seed5", "nonPulse-seed6"}));
    EXPECT_EQ(m.members[1].group, "nonPulse");
    // The suite's own member, made as prepareGroundMotion's suite mode makes it ...
    const Dictionary suiteGroup = Dictionary::parse("model stochastic; dominantFrequency (1.5 4); duration 10;");
    const LoadedMotion expected = loadSyntheticMotion(suiteGroup, 6);
    // ... and the motion the member case's dictionary describes: the same values, bit for bit.
    const Dictionary memberDict = Dictionary::readFile(memberPath(b.study, "nonPulse-seed6") / "system/prepareGroundMotionDict");
    EXPECT_EQ(memberDict.get<std::string>("motion"), "synthetic");
    const LoadedMotion got = loadSyntheticMotion(memberDict.subDict("synthetic"));
    EXPECT_EQ(got.acceleration.values, expected.acceleration.values);
    EXPECT_EQ(got.acceleration.dt, expected.acceleration.dt);
    const Dictionary manifest = readDictionaryFile(StudyManifest::path(b.study));
    EXPECT_EQ(manifest.subDict("members").subDict("nonPulse-seed6").subDict("inputs").subDict("motion").get<int>("seed"), 6);
}

TEST(StudyFactor, ARecordMembersCaseNamesTheFileAndTheManifestItsChecksum)
{
    Base b;
    // 4 s of a 2 Hz sine of 0.05 g: PGV 4 cm/s, below Baker's 30 cm/s for a pulse.
    std::string record = "PEER NGA STRONG MOTION DATABASE RECORD\nEvent-01, 1/2/2000, Some Station, 90\n"
                         "ACCELERATION TIME SERIES IN UNITS OF G\nNPTS=    400, DT=   .0100 SEC\n";
    for (int i = 0; i < 400; ++i) {
        char value[32];
        std::snprintf(value, sizeof value, "%15.7E", 0.05 * std::sin(2 * M_PI * 2.0 * 0.01 * i));
        record += value;
        if (i % 5 == 4) record += "\n";
    }
    const fs::path file = b.dir.write("records/RSN1_TEST_90.AT2", record);
    const StudyManifest m = b.make("motion { type groundMotion; suite { recordFolder \"../records\"; } }", "groupBy motion;\n");
    ASSERT_EQ(names(m), std::vector<std::string>{"RSN1_TEST_90"});
    const Dictionary memberDict = Dictionary::readFile(memberPath(b.study, "RSN1_TEST_90") / "system/prepareGroundMotionDict");
    EXPECT_EQ(memberDict.get<std::string>("motion"), "record");
    EXPECT_EQ(fs::path(memberDict.subDict("record").get<std::string>("file")), fs::absolute(file));
    const Dictionary manifest = readDictionaryFile(StudyManifest::path(b.study));
    const Dictionary& inputs = manifest.subDict("members").subDict("RSN1_TEST_90").subDict("inputs").subDict("motion");
    EXPECT_EQ(inputs.get<std::string>("crc32"), recordChecksum(file));
    EXPECT_EQ(inputs.get<std::string>("pulseClass"), "non-pulse");
    EXPECT_EQ(m.members[0].group, "non-pulse");
}

TEST(StudyFactor, ASampleDesignMakesItsMembersOnly)
{
    Base b;
    const StudyManifest m = b.make("field { type cohesionField; first 0; count 6; }\n"
                                   "PGA { type entry; file \"system/prepareGroundMotionDict\"; entry processing/targetPGA; values (0.2 0.3 0.4); }",
                                   "design sample;\nsampleCoeffs { count 4; seed 11; }\n");
    // 4 distinct members of the 18 combinations, each named after the levels its inputs hold.
    ASSERT_EQ(m.members.size(), 4u);
    std::set<std::string> distinct;
    for (const auto& member : m.members) {
        const std::string field = member.factors[0].second, pga = member.factors[1].second;
        EXPECT_TRUE(std::stoi(field) >= 0 && std::stoi(field) < 6) << field;
        EXPECT_TRUE(pga == "0.2" || pga == "0.3" || pga == "0.4") << pga;
        EXPECT_EQ(member.name, "field00" + field + "_PGA" + pga);
        EXPECT_EQ(readDictionaryFile(memberPath(b.study, member.name) / "system/setCohesionFieldDict").get<int>("realization"), std::stoi(field));
        distinct.insert(member.name);
    }
    EXPECT_EQ(distinct.size(), 4u);
    std::size_t cases = 0;
    for (const auto& e : fs::directory_iterator(b.study / "cases")) cases += e.path().filename().string().front() != '.';
    EXPECT_EQ(cases, 4u);
}

TEST(StudyFactor, AMemberAnotherProcessIsRunningIsWaitedForAndNotRunAgain)
{
    Base b;
    b.make("field { type cohesionField; first 0; count 1; }");
    const fs::path dir = memberPath(b.study, "field000");
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // Another runner: holds the member's lock, finishes it, then lets go.
        const int fd = ::open((dir / ".pdStudy.lock").c_str(), O_RDWR | O_CREAT, 0644);
        if (fd < 0 || ::flock(fd, LOCK_EX) != 0) ::_exit(1);
        if (::write(ready[1], "x", 1) != 1) ::_exit(1);
        ::usleep(1500000);
        fs::create_directories(dir / "postProcessing/study");
        const int s = ::open((dir / "postProcessing/study/memberSummary").c_str(), O_WRONLY | O_CREAT, 0644);
        if (s < 0 || ::write(s, "finalRunout 1;\n", 15) != 15) ::_exit(1);
        ::close(s);
        ::_exit(0);
    }
    char c;
    ASSERT_EQ(::read(ready[0], &c, 1), 1);
    EXPECT_EQ(memberState(dir), MemberState::running);
    LocalRunOptions o;
    std::ostringstream log;
    EXPECT_EQ(runStudyLocally(b.study, StudyManifest::read(b.study), {}, o, log), 0) << log.str();
    EXPECT_NE(log.str().find("running in another process: waiting for it"), std::string::npos) << log.str();
    EXPECT_NE(log.str().find("1 of 1 done"), std::string::npos) << log.str();
    EXPECT_FALSE(fs::exists(dir / "log.Allrun")) << "the member ran a second time";
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}
