// Times as asked for (SolverSettings::adjustedDeltaT, endSteps): with writeControl runTime the step
// is shortened once so that writeInterval is a whole number of steps, never lengthened; an endTime
// between steps is reached by a shortened last step; a killed run resumed gives the bits of the one
// that went through; the shaking stage's start goes to postProcessing/pdFoam/timeInfo; the log
// warns of a ground motion cut by endTime and of a run that ends before the slope is at rest. The
// expected numbers are worked out here from the settings (ceil, floor, the stage's step count).

#include "RestartSupport.hpp"

#include "TemporaryDirectory.hpp"
#include "core/AtomicFile.hpp"
#include "core/FoamFile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

using namespace periSlide;

namespace {

using test::OutputCase;
using test::timeNames;

// The geostatic (0.1 s) then shaking run, written every `interval` seconds, at the step
// adjustedDeltaT makes of `wanted`.
SolverSettings byRunTime(double endTime, double interval)
{
    auto settings = test::geostaticThenShaking(endTime);
    settings.writeByTime = true;
    settings.writeInterval = interval;
    return settings;
}

// With `paddedTo`, the record's table goes on in zeros to that time (as prepareGroundMotion pads it).
std::unique_ptr<ExplicitSolver<2>> runSlope(const SolverSettings& settings, double dt, const Case* c, std::ostream& log,
                                            double paddedTo = 0)
{
    ParticleCloud cloud;
    auto solver = test::shakenSlope(cloud, 30, 8);
    if (paddedTo > 0) solver->setup().baseExcitation =
        std::make_unique<UniformBaseExcitation<2>>(TimeSeriesTable({0, 0.05, 0.1, 0.2, paddedTo}, {0, 3, -2, 0, 0}));
    solver->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    solver->run(settings, dt, c, log);
    return solver;
}

// The number after `key` in `text` (NaN when absent).
double numberAfter(const std::string& text, const std::string& key)
{
    const auto at = text.find(key);
    if (at == std::string::npos) return std::nan("");
    return std::stod(text.substr(at + key.size()));
}

using Names = std::vector<std::string>;

} // namespace

TEST(TimeControl, TheStepIsShortenedToDivideTheWriteIntervalAndNeverLengthened)
{
    // The gravity slope's numbers: 0.5 s / 0.9 ms = 555.6 steps, so 556 steps of 0.5/556 s.
    SolverSettings s;
    s.writeByTime = true;
    s.writeInterval = 0.5;
    const auto gravity = s.adjustedDeltaT(9e-4);
    EXPECT_DOUBLE_EQ(gravity.deltaT, 0.5 / 556);
    EXPECT_FALSE(gravity.why.empty());
    // A step that divides the interval (the sand column's 0.02 s / 20 us) is kept to the bit.
    s.writeInterval = 0.02;
    EXPECT_EQ(s.adjustedDeltaT(2e-5).deltaT, 2e-5);
    EXPECT_TRUE(s.adjustedDeltaT(2e-5).why.empty());
    // writeControl timeStep: the interval is steps already.
    SolverSettings steps;
    steps.writeInterval = 500;
    EXPECT_EQ(steps.adjustedDeltaT(1.2e-3).deltaT, 1.2e-3);

    // Any interval and step: never above the step asked for (so never above the stable one it was
    // checked against), at most one step's worth shorter, and a whole number of steps per interval.
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> logUniform(-6, 1);
    for (int k = 0; k < 2000; ++k) {
        SolverSettings r;
        r.writeByTime = true;
        const double stable = std::pow(10.0, logUniform(random)), wanted = stable * (0.1 + 0.9 * (k % 10) / 9.0);
        r.writeInterval = wanted * std::pow(10.0, 4 * (logUniform(random) + 6) / 7); // 1 to 1e4 steps
        const double dt = r.adjustedDeltaT(wanted).deltaT;
        ASSERT_LE(dt, wanted) << r.writeInterval << " " << wanted;
        ASSERT_LE(dt, stable);
        const double n = r.writeInterval / dt;
        ASSERT_NEAR(n, std::round(n), 1e-9 * n);
        ASSERT_GE(dt, wanted * (std::round(n) - 1) / std::round(n) * (1 - 1e-12)); // ceil: no step more than needed
    }
}

TEST(TimeControl, EndTimeIsWholeStepsOrAShortenedLastStep)
{
    SolverSettings s;
    s.endTime = 6;
    const double dt = 0.5 / 556;
    const auto whole = s.endSteps(dt);
    EXPECT_EQ(whole.fullSteps, 12 * 556);
    EXPECT_EQ(whole.lastStep, 0.0);
    // The seismic slope's endTime 38 at 1.2 ms: 31666 steps and 0.8 ms (the old 31667th step ended at 38.0004).
    s.endTime = 38;
    const auto seismic = s.endSteps(1.2e-3);
    EXPECT_EQ(seismic.fullSteps, 31666);
    EXPECT_NEAR(seismic.lastStep, 38 - 31666 * 1.2e-3, 1e-12);
    EXPECT_NEAR(seismic.lastStep, 8e-4, 1e-9);
}

TEST(TimeControl, WriteTimesLandOnTheTimesAskedFor)
{
    // 0.03 s at a wanted 2.3 ms: ceil(13.04) = 14 steps a write; endTime 0.12 = 56 steps.
    const auto settings = byRunTime(0.12, 0.03);
    const double dt = settings.adjustedDeltaT(2.3e-3).deltaT;
    ASSERT_DOUBLE_EQ(dt, 0.03 / 14);
    OutputCase out;
    std::ostringstream log;
    const auto solver = runSlope(settings, dt, &out.c, log);
    EXPECT_EQ(timeNames(out.c), (Names{"0.03", "0.06", "0.09", "0.12"})) << log.str();
    EXPECT_EQ(solver->state().step, 56);
    EXPECT_EQ(solver->state().partial, 0.0);
    // The deltaT the readers take their -time tolerance from.
    const Dictionary info = readDictionaryFile(out.c.postProcessing("pdFoam") / "timeInfo");
    EXPECT_EQ(info.get<double>("deltaT"), dt);
}

TEST(TimeControl, AnEndTimeBetweenStepsIsReachedByAShorterLastStepAndALongerRunCompletesIt)
{
    // endTime 0.1 at 0.03/14 s: 46 steps (0.09857 s) and one of 0.1 - 46 dt.
    const double dt = 0.03 / 14;
    OutputCase out;
    std::ostringstream log;
    const auto solver = runSlope(byRunTime(0.1, 0.03), dt, &out.c, log);
    EXPECT_EQ(timeNames(out.c), (Names{"0.03", "0.06", "0.09", "0.1"})) << log.str();
    EXPECT_EQ(solver->state().step, 46);
    EXPECT_NEAR(solver->state().partial, 0.1 - 46 * dt, 1e-16); // (cancellation: a few ulps of 0.1)
    const auto restart = readField<double>(out.c.timePath("0.1") / "restart" / "scalars");
    EXPECT_DOUBLE_EQ(restart.at(1), 0.1);

    // Resumed with endTime 0.12: the first step completes the 47th, then whole steps to 56.
    ParticleCloud cloud;
    auto longer = test::shakenSlope(cloud, 30, 8);
    longer->readRestart(out.c.timePath("0.1") / "restart");
    longer->run(byRunTime(0.12, 0.03), dt, &out.c, log);
    EXPECT_EQ(longer->state().step, 56);
    EXPECT_EQ(longer->state().partial, 0.0);
    EXPECT_EQ(timeNames(out.c), (Names{"0.03", "0.06", "0.09", "0.1", "0.12"}));
}

TEST(TimeControl, AKilledRunResumedIsBitIdenticalWithItsShortenedLastStep)
{
    // Straight to 0.1 (a shortened last step), against: to 0.06, then resumed from 0.06's restart.
    const double dt = 0.03 / 14;
    auto settings = byRunTime(0.1, 0.03);
    settings.purgeRestart = 0;
    OutputCase straightCase, resumedCase;
    std::ostringstream log;
    const auto straight = runSlope(settings, dt, &straightCase.c, log);
    runSlope(byRunTime(0.06, 0.03), dt, &resumedCase.c, log);
    ParticleCloud cloud;
    auto resumed = test::shakenSlope(cloud, 30, 8);
    resumed->readRestart(resumedCase.c.timePath("0.06") / "restart");
    ASSERT_EQ(resumed->state().step, 28);
    resumed->run(settings, dt, &resumedCase.c, log);
    test::expectSameBits(straight->state(), resumed->state());
    EXPECT_EQ(straight->state().partial, resumed->state().partial);
    for (const char* f : {"D", "U", "sigma"})
        EXPECT_EQ(readFileToString(straightCase.c.timePath("0.1") / f), readFileToString(resumedCase.c.timePath("0.1") / f)) << f;
}

TEST(TimeControl, ARestartOfAnotherStepIsRefused)
{
    const double dt = 0.03 / 14;
    OutputCase out;
    std::ostringstream log;
    runSlope(byRunTime(0.06, 0.03), dt, &out.c, log);
    ParticleCloud cloud;
    auto other = test::shakenSlope(cloud, 30, 8);
    other->readRestart(out.c.timePath("0.06") / "restart");
    try {
        other->run(byRunTime(0.12, 0.03), 2e-3, &out.c, log); // the old 0.06 would be step 28 x 2 ms = 0.056 s
        FAIL() << "resumed at another time step";
    } catch (const IOError& e) {
        EXPECT_NE(std::string(e.what()).find("another time step"), std::string::npos) << e.what();
    }
}

TEST(TimeControl, TheShakingStartIsWrittenAndACutGroundMotionIsAWarning)
{
    // The record lasts 0.2 s; shaking starts after the geostatic 0.1 s = llround(0.1 / dt) = 47 steps.
    const double dt = 0.03 / 14, start = 47 * dt;
    OutputCase out;
    std::ostringstream log;
    runSlope(byRunTime(0.12, 0.03), dt, &out.c, log);
    const Dictionary info = readDictionaryFile(out.c.postProcessing("pdFoam") / "timeInfo");
    EXPECT_DOUBLE_EQ(info.get<double>("shakingStartTime"), start);
    EXPECT_EQ(info.get<std::int64_t>("shakingStartStep"), 47);
    // endTime 0.12 applies 0.12 - start of it: the rest, 0.2 - (0.12 - start), never.
    const std::string text = log.str();
    ASSERT_NE(text.find("warning: the ground motion is cut by endTime"), std::string::npos) << text;
    EXPECT_NEAR(numberAfter(text, "its last "), 0.2 - (0.12 - start), 1e-5);

    // To 0.33 s the motion (to 0.1 + 0.2 s) is applied whole: no warning, though its table goes on
    // in zeros to 2 s.
    OutputCase longer;
    std::ostringstream longLog;
    runSlope(byRunTime(0.33, 0.03), dt, &longer.c, longLog, 2.0);
    EXPECT_EQ(longLog.str().find("ground motion is cut"), std::string::npos) << longLog.str();
    EXPECT_NE(longLog.str().find("record time 0 is t = "), std::string::npos);
}

TEST(TimeControl, ARunThatEndsBeforeTheSlopeIsAtRestIsAWarning)
{
    // Just after the pulse the block still rings: its kinetic energy is near its peak.
    const double dt = 0.03 / 14;
    std::ostringstream log;
    const auto moving = runSlope(byRunTime(0.15, 0.03), dt, nullptr, log);
    const std::string text = log.str();
    ASSERT_NE(text.find("warning: the run ends before the slope comes to rest"), std::string::npos) << text;
    EXPECT_NEAR(numberAfter(text, "rest: kinetic energy "), moving->kineticEnergy(), 1e-5 * moving->kineticEnergy());

    // With a damping of 200 1/s in the shaking stage, v falls as exp(-200 t), the kinetic energy
    // as exp(-400 t): 0.3 s after the pulse it is far below the at-rest fraction of its peak.
    auto damped = byRunTime(0.6, 0.03);
    damped.stages[1].dampingCoefficient = 200;
    std::ostringstream dampedLog;
    runSlope(damped, dt, nullptr, dampedLog);
    EXPECT_EQ(dampedLog.str().find("warning: the run ends before"), std::string::npos) << dampedLog.str();
    EXPECT_NE(dampedLog.str().find("at rest at the end"), std::string::npos);
}
