// The disk control of system/controlDict (SolverSettings.hpp): which write times and restarts stay
// (purgeWrite, restartInterval, purgeRestart), which fields a write time holds (writeFields,
// writeAllFieldsAtEnd), the errors of bad values, and a run killed and resumed from what purging
// left giving the bits of an uninterrupted run. The expected time names are those of the settings:
// deltaT 2e-3 s and a write every 10 steps put write time k at 0.02 k s.

#include "RestartSupport.hpp"

#include "TemporaryDirectory.hpp"
#include "core/AtomicFile.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

using namespace periSlide;

namespace {

constexpr double dt = 2e-3;

// The geostatic-then-shaking run of the restart tests, to `steps` steps, a write every 10.
SolverSettings everyTenSteps(int steps)
{
    auto settings = test::geostaticThenShaking(steps * dt);
    settings.writeInterval = 10;
    return settings;
}

using test::OutputCase;
using test::timeNames;

// The time directories with a complete restart (its restartProperties), and those with a restart/ at all.
std::vector<std::string> restartTimes(const Case& c)
{
    std::vector<std::string> names;
    for (const auto& t : c.times())
        if (std::filesystem::exists(c.timePath(t.name) / "restart" / "restartProperties")) names.push_back(t.name);
    return names;
}
std::vector<std::string> restartFolders(const Case& c)
{
    std::vector<std::string> names;
    for (const auto& t : c.times())
        if (std::filesystem::exists(c.timePath(t.name) / "restart")) names.push_back(t.name);
    return names;
}

// The files of a time directory (restart/ apart).
std::set<std::string> filesIn(const Case& c, const std::string& time)
{
    std::set<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(c.timePath(time)))
        if (e.is_regular_file()) names.insert(e.path().filename().string());
    return names;
}

std::unique_ptr<ExplicitSolver<2>> runSlope(const SolverSettings& settings, const Case* c, std::ostream& log)
{
    ParticleCloud cloud;
    auto solver = test::shakenSlope(cloud, 30, 8);
    solver->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    solver->run(settings, dt, c, log);
    return solver;
}

// A log that ends the run, as a kill would, once it has said `writes` times that a write time was
// written: that write time's files are on disk (published as the run unwinds), and nothing the
// solver does after it (e.g. the purge once they are published) has happened.
struct Killed {};
class KillAfterWrites : public std::streambuf {
public:
    explicit KillAfterWrites(int writes) : left_(writes) {}

protected:
    int overflow(int ch) override
    {
        if (ch != '\n') {
            line_ += static_cast<char>(ch);
            return ch;
        }
        if (line_.rfind("    wrote ", 0) == 0 && --left_ == 0) throw Killed();
        line_.clear();
        return ch;
    }

private:
    int left_;
    std::string line_;
};

void runUntilKilled(const SolverSettings& settings, const Case& c, int writes)
{
    KillAfterWrites buffer(writes);
    std::ostream log(&buffer);
    log.exceptions(std::ios::badbit); // the streambuf's exception leaves run()
    EXPECT_THROW(runSlope(settings, &c, log), Killed);
}

SolverSettings parse(const std::string& text)
{
    return SolverSettings::read(Dictionary::parse("endTime 1;\n" + text, "system/controlDict"));
}

// The message of the InputError that `f` throws, or "no error".
template <class F> std::string errorOf(F&& f)
{
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

using Names = std::vector<std::string>;

} // namespace

TEST(WriteControl, ByDefaultEveryWriteTimeStaysWithTheLatestRestartOnly)
{
    // purgeWrite 0, a restart at every write time, purgeRestart 1: each restart goes once the next
    // is complete; the last one (the run's end) stays.
    OutputCase out;
    std::ostringstream log;
    runSlope(everyTenSteps(60), &out.c, log);
    EXPECT_EQ(timeNames(out.c), (Names{"0.02", "0.04", "0.06", "0.08", "0.1", "0.12"}));
    EXPECT_EQ(restartFolders(out.c), (Names{"0.12"})) << log.str();
    EXPECT_EQ(restartTimes(out.c), (Names{"0.12"}));
    for (const auto& t : timeNames(out.c)) EXPECT_EQ(filesIn(out.c, t), (std::set<std::string>{"D", "U", "sigma", "damage"})) << t;
}

TEST(WriteControl, PurgeRestartZeroKeepsEveryRestart)
{
    // restartInterval 30 steps (every third write time) and the run's end (step 70, not a multiple).
    OutputCase out;
    auto settings = everyTenSteps(70);
    settings.restartInterval = 30;
    settings.purgeRestart = 0;
    std::ostringstream log;
    runSlope(settings, &out.c, log);
    EXPECT_EQ(timeNames(out.c), (Names{"0.02", "0.04", "0.06", "0.08", "0.1", "0.12", "0.14"}));
    EXPECT_EQ(restartFolders(out.c), (Names{"0.06", "0.12", "0.14"}));
    EXPECT_EQ(restartTimes(out.c), (Names{"0.06", "0.12", "0.14"}));
    // purgeRestart 2: the newest two.
    OutputCase two;
    settings.purgeRestart = 2;
    runSlope(settings, &two.c, log);
    EXPECT_EQ(restartFolders(two.c), (Names{"0.12", "0.14"}));
}

TEST(WriteControl, PurgeWriteKeepsTheNewestWriteTimes)
{
    for (const int n : {1, 3}) {
        OutputCase out;
        auto settings = everyTenSteps(60);
        settings.purgeWrite = n;
        std::ostringstream log;
        runSlope(settings, &out.c, log);
        const Names all{"0.02", "0.04", "0.06", "0.08", "0.1", "0.12"};
        EXPECT_EQ(timeNames(out.c), Names(all.end() - n, all.end())) << "purgeWrite " << n << "\n" << log.str();
        EXPECT_EQ(restartTimes(out.c), (Names{"0.12"}));
        EXPECT_NE(log.str().find("removed " + (out.c.timePath("0.02")).string() + " (purgeWrite " + std::to_string(n) + ")"),
                  std::string::npos)
            << log.str();
    }
}

TEST(WriteControl, PurgeWriteKeepsTheTimeOfTheNewestCompleteRestart)
{
    // purgeWrite 1 with a restart every 30 steps: the time of the newest complete restart (0.06)
    // stays beside the newest write time, and goes only once a newer restart is known complete.
    OutputCase out;
    auto settings = everyTenSteps(70);
    settings.purgeWrite = 1;
    settings.restartInterval = 30;
    runUntilKilled(settings, out.c, 5); // killed after write time 0.1 (step 50)
    EXPECT_EQ(timeNames(out.c), (Names{"0.06", "0.08", "0.1"}));
    EXPECT_EQ(restartTimes(out.c), (Names{"0.06"}));
    // Killed after write time 0.12 (step 60, a restart): its files are on disk, but the run had not
    // yet waited for them, so 0.06 and its restart are still there (0.08 went at step 60 once 0.1
    // was complete).
    OutputCase later;
    runUntilKilled(settings, later.c, 6);
    EXPECT_EQ(timeNames(later.c), (Names{"0.06", "0.1", "0.12"}));
    EXPECT_EQ(restartTimes(later.c), (Names{"0.06", "0.12"}));
    // To the end: the last write time only.
    OutputCase whole;
    std::ostringstream log;
    runSlope(settings, &whole.c, log);
    EXPECT_EQ(timeNames(whole.c), (Names{"0.14"})) << log.str();
    EXPECT_EQ(restartFolders(whole.c), (Names{"0.14"}));
}

TEST(WriteControl, WriteFieldsChoosesTheFieldsAndTheEndHasAll)
{
    for (const bool allAtEnd : {true, false}) {
        OutputCase out;
        auto settings = everyTenSteps(70);
        settings.restartInterval = 30;
        settings.purgeRestart = 0;
        settings.writeFields = SolverSettings::FieldSelection{{"D"}, {SourceLocation{}}};
        settings.writeAllFieldsAtEnd = allAtEnd;
        std::ostringstream log;
        runSlope(settings, &out.c, log);
        for (const char* t : {"0.02", "0.04", "0.06", "0.08", "0.1", "0.12"})
            EXPECT_EQ(filesIn(out.c, t), (std::set<std::string>{"D"})) << t;
        EXPECT_EQ(restartTimes(out.c), (Names{"0.06", "0.12", "0.14"}));
        const std::set<std::string> atEnd = allAtEnd ? std::set<std::string>{"D", "U", "sigma", "damage"} : std::set<std::string>{"D"};
        EXPECT_EQ(filesIn(out.c, "0.14"), atEnd);
    }
    // No field at all: only the restarts make time directories, and one goes with its restart.
    OutputCase none;
    auto settings = everyTenSteps(70);
    settings.restartInterval = 30;
    settings.writeFields = SolverSettings::FieldSelection{};
    settings.writeAllFieldsAtEnd = false;
    std::ostringstream log;
    runSlope(settings, &none.c, log);
    EXPECT_EQ(timeNames(none.c), (Names{"0.14"})) << log.str();
    EXPECT_EQ(filesIn(none.c, "0.14"), std::set<std::string>{});
}

TEST(WriteControl, ARunWhoseStagesEndBeforeEndTimeEndsWithARestartAndEveryField)
{
    // One geostatic stage of 50 steps and endTime at 100: the run stops at step 50, a write time
    // that has had only D; the end adds the other fields and the restart there.
    OutputCase out;
    auto settings = everyTenSteps(100);
    settings.stages.resize(1);
    settings.stages[0].duration = 50 * dt;
    settings.stages[0].kineticEnergyTolerance = 0; // no convergence before its duration
    settings.restartInterval = 30;
    settings.writeFields = SolverSettings::FieldSelection{{"D"}, {SourceLocation{}}};
    std::ostringstream log;
    const auto solver = runSlope(settings, &out.c, log);
    ASSERT_EQ(solver->state().step, 50);
    EXPECT_EQ(timeNames(out.c), (Names{"0.02", "0.04", "0.06", "0.08", "0.1"}));
    EXPECT_EQ(restartFolders(out.c), (Names{"0.1"}));
    EXPECT_EQ(filesIn(out.c, "0.1"), (std::set<std::string>{"D", "U", "sigma", "damage"}));
}

TEST(WriteControl, AKilledRunResumedFromWhatPurgingLeftIsBitIdentical)
{
    // purgeWrite 1, a restart every 30 steps, D only: killed after write time 0.1 (step 50), the
    // newest complete restart is 0.06's (step 30); resumed from it (as startFrom latestTime finds
    // it) to step 70, the state and the last write time are those of the run that went through.
    auto settings = everyTenSteps(70);
    settings.purgeWrite = 1;
    settings.restartInterval = 30;
    settings.writeFields = SolverSettings::FieldSelection{{"D"}, {SourceLocation{}}};
    OutputCase straightCase, killedCase;
    std::ostringstream log;
    const auto straight = runSlope(settings, &straightCase.c, log);

    runUntilKilled(settings, killedCase.c, 5);
    const Names newestRestart = restartTimes(killedCase.c);
    ASSERT_EQ(newestRestart, (Names{"0.06"}));
    ParticleCloud cloud;
    auto resumed = test::shakenSlope(cloud, 30, 8);
    resumed->readRestart(killedCase.c.timePath(newestRestart.back()) / "restart");
    ASSERT_EQ(resumed->state().step, 30);
    resumed->run(settings, dt, &killedCase.c, log);
    test::expectSameBits(straight->state(), resumed->state());

    // Both leave the last write time only (the resumed run's time 0.06 and its rewrites of 0.08
    // and 0.1 purged as its own), with the same files.
    EXPECT_EQ(timeNames(straightCase.c), (Names{"0.14"}));
    EXPECT_EQ(timeNames(killedCase.c), (Names{"0.14"})) << log.str();
    for (const char* f : {"D", "U", "sigma", "damage", "restart/x", "restart/v", "restart/a", "restart/bondStress",
                          "restart/bondIntact", "restart/counters", "restart/restartProperties"})
        EXPECT_EQ(readFileToString(straightCase.c.timePath("0.14") / f), readFileToString(killedCase.c.timePath("0.14") / f)) << f;
}

TEST(WriteControl, TheKeysAreReadWithTheirDefaults)
{
    const auto defaults = parse("");
    EXPECT_EQ(defaults.purgeWrite, 0);
    EXPECT_EQ(defaults.purgeRestart, 1);
    EXPECT_TRUE(defaults.writeAllFieldsAtEnd);
    EXPECT_EQ(defaults.restartIntervalSteps(dt), defaults.writeIntervalSteps(dt));
    EXPECT_EQ(defaults.fieldsToWrite({"D", "U", "sigma"}), (std::vector<bool>{true, true, true}));

    const auto d = Dictionary::parse("endTime 1;\nwriteInterval 50;\npurgeWrite 4;\npurgeRestart 0;\nrestartInterval 150;\n"
                                     "writeFields (sigma D);\nwriteAllFieldsAtEnd false;\n",
                                     "system/controlDict");
    const auto s = SolverSettings::read(d);
    EXPECT_NO_THROW(d.checkAllKeysUsed("test"));
    EXPECT_EQ(s.purgeWrite, 4);
    EXPECT_EQ(s.purgeRestart, 0);
    EXPECT_FALSE(s.writeAllFieldsAtEnd);
    EXPECT_EQ(s.writeIntervalSteps(dt), 50);
    EXPECT_EQ(s.restartIntervalSteps(dt), 150);
    EXPECT_EQ(s.fieldsToWrite({"D", "U", "sigma", "damage"}), (std::vector<bool>{true, false, true, false}));
    // runTime: seconds, 1.5 s = 3 write intervals of 0.5 s = 300 steps of 5 ms.
    const auto t = parse("writeControl runTime;\nwriteInterval 0.5;\nrestartInterval 1.5;\n");
    EXPECT_EQ(t.restartIntervalSteps(5e-3), 300);
    EXPECT_EQ(t.writeIntervalSteps(5e-3), 100);
}

TEST(WriteControl, BadValuesAreErrorsAtTheKey)
{
    // The second line of system/controlDict (after endTime), with the key and the allowed range.
    struct Bad {
        std::string text, expected;
    };
    for (const Bad& bad : std::vector<Bad>{
             {"purgeWrite -1;\n", "system/controlDict:2:12: keyword 'purgeWrite' in 'system/controlDict' must be >= 0"},
             {"purgeRestart -2;\n", "system/controlDict:2:14: keyword 'purgeRestart' in 'system/controlDict' must be >= 0"},
             {"purgeWrite 1.5;\n", "purgeWrite"},
             {"writeInterval 50;\nrestartInterval 75;\n",
              "system/controlDict:3:1: restartInterval 75 must be a whole multiple of writeInterval 50 (50, 100, 150, ...)"},
             {"writeInterval 50;\nrestartInterval 25;\n", "system/controlDict:3:1: restartInterval 25 must be a whole multiple"},
             {"writeInterval 50;\nrestartInterval 0;\n", "system/controlDict:3:1: restartInterval 0 must be a whole multiple"},
             {"writeInterval 50;\nrestartInterval -100;\n", "system/controlDict:3:1: restartInterval -100 must be a whole multiple"},
             {"writeControl runTime;\nwriteInterval 0.5;\nrestartInterval 0.75;\n",
              "system/controlDict:4:1: restartInterval 0.75 must be a whole multiple of writeInterval 0.5 (0.5, 1, 1.5, ...)"},
             {"writeControl runTime;\nwriteInterval 0.1;\nrestartInterval 0.25;\n",
              "system/controlDict:4:1: restartInterval 0.25 must be a whole multiple of writeInterval 0.1 (0.1, 0.2, 0.3, ...)"},
             {"writeFields (D U D);\n", "system/controlDict:2:18: writeFields lists D twice"},
             {"writeFields D;\n", "writeFields"},
             {"writeAllFieldsAtEnd maybe;\n", "writeAllFieldsAtEnd"},
         }) {
        const std::string message = errorOf([&] { parse(bad.text); });
        EXPECT_NE(message.find(bad.expected), std::string::npos) << bad.text << " -> " << message;
    }
    // A field the solver does not write: at its name, with the ones it writes.
    const auto s = parse("writeFields\n(\n    D\n    Sigma\n);\n");
    const std::string message = errorOf([&] { s.fieldsToWrite({"D", "U", "sigma", "damage"}); });
    EXPECT_NE(message.find("system/controlDict:5:5: writeFields: this case has no field 'Sigma'; it writes: D U sigma damage; "
                           "did you mean 'sigma'?"),
              std::string::npos)
        << message;
    // And from run(), before anything is written.
    OutputCase out;
    std::ostringstream log;
    auto settings = everyTenSteps(20);
    settings.writeFields = s.writeFields;
    EXPECT_NE(errorOf([&] { runSlope(settings, &out.c, log); }).find("no field 'Sigma'"), std::string::npos);
    EXPECT_TRUE(timeNames(out.c).empty());
}
