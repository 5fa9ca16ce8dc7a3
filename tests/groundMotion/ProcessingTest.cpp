// Processing: the Butterworth filter's gain at its corners (-3 dB) and elsewhere (the Butterworth
// form), its zero phase; baseline correction ending at rest; scaling; taper; resampling; padding.

#include "core/Dictionary.hpp"
#include "core/TimeSeriesTable.hpp"
#include "GroundMotionTestData.hpp"
#include "groundMotion/BaselineCorrection.hpp"
#include "groundMotion/ButterworthFilter.hpp"
#include "groundMotion/GroundMotionPreparation.hpp"
#include "groundMotion/GroundMotionProcessing.hpp"
#include "groundMotion/Integration.hpp"
#include "groundMotion/RecordReader.hpp"
#include "groundMotion/SyntheticMotion.hpp"
#include "groundMotion/TimeSeriesOperations.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <iostream>
#include <numbers>

using namespace periSlide;

namespace {

constexpr double pi = std::numbers::pi;

/// Amplitude and phase of the f-component of x over samples [i0, i1), by least squares on
/// (cos, sin): independent of the filter code.
std::pair<double, double> harmonicFit(const std::vector<double>& x, double dt, double f, std::size_t i0, std::size_t i1)
{
    Eigen::MatrixXd A(i1 - i0, 2);
    Eigen::VectorXd b(i1 - i0);
    for (std::size_t i = i0; i < i1; ++i) {
        const double t = dt * static_cast<double>(i);
        A(i - i0, 0) = std::cos(2 * pi * f * t);
        A(i - i0, 1) = std::sin(2 * pi * f * t);
        b(i - i0) = x[i];
    }
    const Eigen::Vector2d c = A.colPivHouseholderQr().solve(b);
    return {c.norm(), std::atan2(c(1), c(0))};
}

/// Gain and phase shift of the filter for a unit sine at f (long record, measured in its middle
/// half, where the edge transients of the padded forward-backward run have died out).
std::pair<double, double> measuredGain(const ButterworthFilter& filter, double dt, double f, double duration)
{
    const auto n = static_cast<std::size_t>(duration / dt);
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(2 * pi * f * dt * static_cast<double>(i));
    const auto in = harmonicFit(x, dt, f, n / 4, 3 * n / 4);
    filter.apply(x);
    const auto out = harmonicFit(x, dt, f, n / 4, 3 * n / 4);
    return {out.first / in.first, out.second - in.second};
}

/// The zero-phase gain by definition: two passes of an order-n Butterworth low-pass (bilinear
/// warp w = tan(pi f dt)) have gain |H|^2 = 1 / (1 + (w/w0)^(2n)); w0 is where that gain is
/// 1/sqrt(2) at fc: (wc/w0)^(2n) = sqrt(2) - 1.
double butterworthLowPass(double f, double fc, int n, double dt)
{
    const double w = std::tan(pi * f * dt), wc = std::tan(pi * fc * dt);
    const double w0 = wc / std::pow(std::sqrt(2.0) - 1.0, 1.0 / (2 * n));
    return 1.0 / (1.0 + std::pow(w / w0, 2 * n));
}

/// Velocity and displacement of the ground under the solver's table: the table is piecewise
/// linear in time, so the trapezoidal rule on its samples is its exact integral (written here,
/// independent of the library's Integration).
struct GroundAtRest {
    double vEndOfShaking = 0, dEndOfShaking = 0, vEnd = 0, dEnd = 0, maxAbsDAfterShaking = 0;
};
GroundAtRest integrateTable(const TimeSeriesTable& table, double endOfShaking)
{
    GroundAtRest r;
    double v = 0, d = 0;
    const auto& t = table.times();
    const auto& a = table.values();
    for (std::size_t i = 1; i < t.size(); ++i) {
        const double h = t[i] - t[i - 1];
        const double vNew = v + 0.5 * h * (a[i - 1] + a[i]);
        // Exact displacement over the step for a linear acceleration: v h + h^2 (2 a0 + a1) / 6.
        d += v * h + h * h * (2 * a[i - 1] + a[i]) / 6.0;
        v = vNew;
        // The end of the shaking: the first padding sample, after the ramp from the last value to zero.
        if (t[i - 1] <= endOfShaking + 1e-9) {
            r.vEndOfShaking = v;
            r.dEndOfShaking = d;
        } else {
            r.maxAbsDAfterShaking = std::max(r.maxAbsDAfterShaking, std::abs(d));
        }
    }
    r.vEnd = v;
    r.dEnd = d;
    return r;
}

/// The whole chain of the review's finding: polynomial baseline, band-pass, resampling, scaling, padding.
ProcessingSettings wholeChain(double lowCorner, double highCorner, double deltaT, double targetPGA, double endTime)
{
    ProcessingSettings s;
    s.taper = 0.05;
    s.baseline = BaselineMethod::polynomial;
    s.baselineOrder = 4;
    FilterSettings f;
    f.lowCorner = lowCorner;
    f.highCorner = highCorner;
    s.filter = f;
    s.deltaT = deltaT;
    s.scaleTo = "PGA";
    s.targetPGA = targetPGA;
    s.endTime = endTime;
    return s;
}

} // namespace

TEST(ButterworthFilter, MinusThreeDecibelsAtTheCornersAndZeroPhase)
{
    const double dt = 0.005;
    const double halfPower = 1.0 / std::sqrt(2.0); // amplitude gain of -3.01 dB (half the power)
    // Tolerance 0.3 %: the fit over the middle half of a long record sees no edge transient; what
    // is left is round-off and the finite record, far below that.
    for (int order : {2, 4, 5}) {
        SCOPED_TRACE("order " + std::to_string(order));
        const ButterworthFilter lp(ButterworthFilter::Type::lowPass, dt, order, 5.0);
        auto g = measuredGain(lp, dt, 5.0, 40.0);
        EXPECT_NEAR(g.first, halfPower, 0.003);
        EXPECT_NEAR(g.second, 0.0, 1e-3); // zero phase
        const ButterworthFilter hp(ButterworthFilter::Type::highPass, dt, order, 0.2);
        g = measuredGain(hp, dt, 0.2, 400.0);
        EXPECT_NEAR(g.first, halfPower, 0.003);
        EXPECT_NEAR(g.second, 0.0, 1e-3);
    }
    // Band-pass 0.1-25 Hz: -3 dB at both corners, 1 in the middle.
    const ButterworthFilter bp(ButterworthFilter::Type::bandPass, dt, 4, 0.1, 25.0);
    EXPECT_NEAR(measuredGain(bp, dt, 0.1, 800.0).first, halfPower, 0.003);
    EXPECT_NEAR(measuredGain(bp, dt, 25.0, 20.0).first, halfPower, 0.003);
    EXPECT_NEAR(measuredGain(bp, dt, 2.0, 40.0).first, 1.0, 0.003);
}

TEST(ButterworthFilter, GainFollowsTheButterworthForm)
{
    const double dt = 0.005, fc = 5.0;
    const int n = 4;
    const ButterworthFilter lp(ButterworthFilter::Type::lowPass, dt, n, fc);
    for (double f : {1.0, 3.0, 7.0, 10.0}) {
        SCOPED_TRACE(f);
        // 0.3 % of the pass-band gain, as above, relative to the expected gain.
        const double expected = butterworthLowPass(f, fc, n, dt);
        EXPECT_NEAR(measuredGain(lp, dt, f, 40.0).first, expected, 0.003 * expected);
        EXPECT_NEAR(lp.designGain(f), expected, 1e-12);
    }
}

TEST(BaselineCorrection, PolynomialEndsAtRestAndRemovesDrift)
{
    // A pulse motion (at rest at its end) spoiled by an offset and a trend of the baseline, the
    // classic error of a digitised record: without correction the ground ends far away.
    PulseParameters p;
    p.amplitude = 0.6;
    p.frequency = 0.8;
    p.peakTime = 6;
    Accelerogram a = generatePulseMotion(p, 0.005, 20.0);
    for (std::size_t i = 0; i < a.size(); ++i) a.values[i] += 0.02 + 0.001 * a.dt * static_cast<double>(i);
    // Independent integration (written here, trapezoidal).
    auto integrate = [](const std::vector<double>& x, double dt) {
        std::vector<double> y(x.size(), 0.0);
        for (std::size_t i = 1; i < x.size(); ++i) y[i] = y[i - 1] + dt * 0.5 * (x[i] + x[i - 1]);
        return y;
    };
    const auto d0 = integrate(integrate(a.values, a.dt), a.dt);
    ASSERT_GT(std::abs(d0.back()), 4.0); // 0.02 * 20^2 / 2 + ...: metres of drift
    for (int order : {3, 4, 6}) {
        auto b = a.values;
        correctBaseline(b, a.dt, BaselineMethod::polynomial, order);
        const auto v = integrate(b, a.dt);
        const auto d = integrate(v, a.dt);
        // At rest and back home at the end, to round-off of sums over 4000 samples.
        EXPECT_NEAR(v.back(), 0.0, 1e-9) << order;
        EXPECT_NEAR(d.back(), 0.0, 1e-8) << order;
        // The pulse itself survives: its velocity peak (A = 0.6 m/s) within 5 %.
        EXPECT_NEAR(peakAbsolute(v), 0.6, 0.03) << order;
    }
    auto m = a.values;
    correctBaseline(m, a.dt, BaselineMethod::mean);
    double mean = 0;
    for (double x : m) mean += x;
    EXPECT_NEAR(mean / static_cast<double>(m.size()), 0.0, 1e-14);
    auto l = a.values;
    correctBaseline(l, a.dt, BaselineMethod::linear);
    // A straight line fitted and removed: the residual has no trend left (its own linear fit is 0).
    double st = 0, s = 0;
    for (std::size_t i = 0; i < l.size(); ++i) {
        const double t = a.dt * static_cast<double>(i);
        st += t * l[i];
        s += l[i];
    }
    EXPECT_NEAR(s, 0.0, 1e-9);
    EXPECT_NEAR(st, 0.0, 1e-8);
}

TEST(Processing, ScalingHitsTheTargetPgaOnTheSolversSeries)
{
    StochasticParameters sp;
    sp.seed = 7;
    sp.targetPGA = 1.7;
    const Accelerogram a = generateStochasticMotion(sp, 0.005);
    ProcessingSettings s;
    s.baseline = BaselineMethod::mean;
    s.filter = FilterSettings{};
    s.deltaT = 1.2e-3;
    s.scaleTo = "PGA";
    s.targetPGA = 0.3;
    s.endTime = 40;
    std::vector<std::string> log;
    const Accelerogram out = processGroundMotion(a, s, &log);
    EXPECT_NEAR(peakAbsolute(out.values), 0.3 * 9.80665, 1e-12);
    EXPECT_DOUBLE_EQ(out.dt, 1.2e-3);
    EXPECT_GE(out.duration(), 40.0);
    EXPECT_LT(out.duration(), 40.0 + 1.2e-3);
    // Zero after the record: from 20 s on only padding.
    for (std::size_t i = static_cast<std::size_t>(20.01 / out.dt); i < out.size(); ++i) ASSERT_EQ(out.values[i], 0.0);
    EXPECT_EQ(log.size(), 6u); // baseline, filter, resample, baseline again, scale, pad
    // PGV scaling.
    s.scaleTo = "PGV";
    s.targetPGV = 0.5;
    const Accelerogram outV = processGroundMotion(a, s);
    EXPECT_NEAR(peakAbsolute(integrateTrapezoidal(outV.values, outV.dt)), 0.5, 1e-12);
}

TEST(Processing, TaperAndTrim)
{
    std::vector<double> x(1000, 1.0);
    applyCosineTaper(x, 0.1);
    EXPECT_EQ(x.front(), 0.0);
    EXPECT_EQ(x.back(), 0.0);
    EXPECT_NEAR(x[50], 0.5, 1e-12); // (1 - cos(pi/2)) / 2
    EXPECT_EQ(x[500], 1.0);
    Accelerogram a{0.01, std::vector<double>(1001, 0.0)};
    for (std::size_t i = 400; i <= 600; ++i) a.values[i] = 1.0; // energy uniform on [4, 6] s
    ProcessingSettings s;
    s.trim = "D5-95";
    s.trimMargin = 0.5;
    const Accelerogram t = processGroundMotion(a, s);
    // 5 % and 95 % of a uniform energy on [4, 6] s: 4.1 and 5.9 s; window [3.6, 6.4] s. The window
    // is widened to whole samples (floor / ceil) and the sampled edges of the energy shift t5, t95 by
    // under half a sample: within 2.5 samples in all.
    EXPECT_NEAR(t.duration(), 2.8, 0.025);
}

TEST(Processing, ResamplingUpIsExactLinearInterpolationAndDownIsAntiAliased)
{
    // Up: the new samples lie on the piecewise-linear motion (TimeSeriesTable interpolates it,
    // an independent implementation in core).
    StochasticParameters sp;
    const Accelerogram a = generateStochasticMotion(sp, 0.005);
    const Accelerogram up = resample(a, 1.2e-3);
    std::vector<double> t(a.size());
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = a.dt * static_cast<double>(i);
    const TimeSeriesTable table(t, a.values);
    for (std::size_t j = 0; j < up.size(); ++j) ASSERT_NEAR(up.values[j], table(1.2e-3 * static_cast<double>(j)), 1e-12);
    // Down from 200 Hz to 50 Hz sampling (Nyquist 25 Hz): a 40 Hz component would alias to 10 Hz;
    // it must be gone (< 1 %), while a 2 Hz component stays (within 1 %).
    const double dt = 0.005;
    Accelerogram hi{dt, {}}, lo{dt, {}};
    for (int i = 0; i < 8000; ++i) {
        hi.values.push_back(std::sin(2 * pi * 40.0 * dt * i));
        lo.values.push_back(std::sin(2 * pi * 2.0 * dt * i));
    }
    const Accelerogram hiDown = resample(hi, 0.02), loDown = resample(lo, 0.02);
    EXPECT_LT(harmonicFit(hiDown.values, 0.02, 10.0, 500, 1500).first, 0.01);
    EXPECT_NEAR(harmonicFit(loDown.values, 0.02, 2.0, 500, 1500).first, 1.0, 0.01);
}

TEST(Processing, BadSettingsAreErrors)
{
    EXPECT_THROW(ButterworthFilter(ButterworthFilter::Type::lowPass, 0.01, 4, 60.0), Error); // above Nyquist
    EXPECT_THROW(ButterworthFilter(ButterworthFilter::Type::bandPass, 0.01, 4, 5.0, 1.0), Error);
    std::vector<double> x(10, 1.0);
    EXPECT_THROW(applyCosineTaper(x, 0.7), Error);
    EXPECT_THROW(correctBaseline(x, 0.01, BaselineMethod::polynomial, 2), Error);
}

TEST(Processing, SettingsFromADictionary)
{
    const Dictionary d = Dictionary::parse("trim D5-95; trimMargin 0.5; taper 0.05; baseline polynomial; baselineOrder 5;\n"
                                           "filter { type bandPass; lowCorner 0.2; highCorner 20; order 3; }\n"
                                           "deltaT controlDict; scaleTo PGV; targetPGV 0.8; endTime 30;\n",
                                           "processing");
    const ProcessingSettings s = ProcessingSettings::read(d, [](const std::string& key) { return key == "deltaT" ? 1e-3 : -1.0; });
    EXPECT_EQ(s.trim, "D5-95");
    EXPECT_EQ(s.trimMargin, 0.5);
    EXPECT_EQ(s.baseline, BaselineMethod::polynomial);
    EXPECT_EQ(s.baselineOrder, 5);
    ASSERT_TRUE(s.filter.has_value());
    EXPECT_EQ(s.filter->order, 3);
    EXPECT_EQ(s.filter->highCorner, 20.0);
    EXPECT_EQ(s.deltaT, 1e-3);
    EXPECT_EQ(s.scaleTo, "PGV");
    EXPECT_EQ(s.targetPGV, 0.8);
    EXPECT_EQ(s.endTime, 30.0);
    EXPECT_TRUE(d.unusedEntries().empty());
    // A wrong word names the file, line and the words allowed.
    try {
        (void)ProcessingSettings::read(Dictionary::parse("baseline cubic;", "processing"));
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("processing:1"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("polynomial"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)ProcessingSettings::read(Dictionary::parse("deltaT controlDict;", "processing")), InputError);
}

// The filter after the baseline step (its padding dropped) and the resampling can put a drift
// back (on RSN1044, metres of displacement by 60 s), so the baseline step runs again after them;
// the solver's table must end at rest and in place, and stay there.
// Tolerances 1e-7 m/s and 1e-6 m: the conditions are imposed on the trapezoidal sums, so only
// round-off is left (sums of ~3e4 terms of ~1e-3 m/s: ~1e-14) plus the difference between the
// trapezoidal displacement and the exact one of the piecewise-linear table used here,
// dt^2/12 (a_last - a_first) (a_last = 0 in the padding; a_first ~1e-3 m/s^2 after the taper and
// the corrections: ~1e-9 m); the bounds are 4-5 orders of magnitude below the drift of the finding.
TEST(Processing, WholeChainEndsAtRestThroughThePadding)
{
    // A synthetic motion spoiled by an offset and a trend of its baseline (as a digitised record).
    StochasticParameters sp;
    sp.seed = 3;
    sp.highPassFrequency = 0; // its own drift left in
    Accelerogram a = generateStochasticMotion(sp, 0.005);
    for (std::size_t i = 0; i < a.size(); ++i) a.values[i] += 0.01 + 0.002 * a.dt * static_cast<double>(i);
    LoadedMotion m;
    m.acceleration = a;
    const PreparedGroundMotion p = prepareGroundMotion(m, wholeChain(0.1, 25.0, 1.2e-3, 0.3, 40.0), Vector3::UnitX());
    ASSERT_NEAR(p.endOfShaking, 20.0, 1.2e-3);
    EXPECT_NEAR(p.table.endTime(), 40.0, 1.2e-3);
    const GroundAtRest r = integrateTable(p.table, p.endOfShaking);
    std::cout << "synthetic, whole chain: end of shaking v " << r.vEndOfShaking << " m/s, d " << r.dEndOfShaking
              << " m; at 40 s v " << r.vEnd << " m/s, d " << r.dEnd << " m\n";
    EXPECT_NEAR(r.vEndOfShaking, 0.0, 1e-7);
    EXPECT_NEAR(r.dEndOfShaking, 0.0, 1e-6);
    EXPECT_NEAR(r.vEnd, 0.0, 1e-7);
    EXPECT_NEAR(r.dEnd, 0.0, 1e-6);
    EXPECT_LT(r.maxAbsDAfterShaking, 1e-6);
    // And the scaling still hits its target on that series.
    EXPECT_NEAR(peakAbsolute(p.table.values()), 0.3 * standardGravity, 1e-12);
}

TEST(Processing, WholeChainOnRsn1044EndsAtRest)
{
    SKIP_WITHOUT_RECORDS();
    // The review's case: RSN1044 (dt 0.02 s), polynomial + 0.1-20 Hz + resampling to 0.005 s + 0.4 g + 60 s.
    LoadedMotion m;
    m.acceleration = toAccelerogram(readPeerRecord(test::groundMotionDir() / "RSN1044_NORTHR_NWH360.AT2"));
    const PreparedGroundMotion p = prepareGroundMotion(m, wholeChain(0.1, 20.0, 0.005, 0.4, 60.0), Vector3::UnitX());
    const GroundAtRest r = integrateTable(p.table, p.endOfShaking);
    std::cout << "RSN1044, whole chain: end of shaking (" << p.endOfShaking << " s) v " << r.vEndOfShaking << " m/s, d "
              << r.dEndOfShaking << " m; at " << p.table.endTime() << " s v " << r.vEnd << " m/s, d " << r.dEnd << " m\n";
    EXPECT_NEAR(r.vEndOfShaking, 0.0, 1e-7);
    EXPECT_NEAR(r.dEndOfShaking, 0.0, 1e-6);
    EXPECT_NEAR(r.vEnd, 0.0, 1e-7);
    EXPECT_NEAR(r.dEnd, 0.0, 1e-6);
    EXPECT_LT(r.maxAbsDAfterShaking, 1e-6);
}
