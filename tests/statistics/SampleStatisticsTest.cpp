// Moments and order statistics of one sample: a textbook set worked by hand, then sets checked
// against python3's statistics module (mean, stdev, median, quantiles(method='inclusive'), which
// is Hyndman & Fan type 7); the running mean and CoV against each prefix recomputed in the test;
// one value (undefined spread: nan) and bad input (no values, a non-finite value).

#include "Support.hpp"

#include "statistics/SampleStatistics.hpp"

#include <algorithm>

using namespace periSlide;
using namespace periSlide::test;

TEST(SampleStatistics, TextbookSetWorkedByHand)
{
    // The standard-deviation example of the textbooks: population sd 2, sample sd sqrt(32/7).
    const std::vector<double> x{2, 4, 4, 4, 5, 5, 7, 9};
    const SampleStatistics s = computeSampleStatistics(x);
    EXPECT_EQ(s.count, 8u);
    EXPECT_DOUBLE_EQ(s.mean, 5.0);
    EXPECT_DOUBLE_EQ(s.standardDeviation, std::sqrt(32.0 / 7.0));
    EXPECT_DOUBLE_EQ(s.coefficientOfVariation, std::sqrt(32.0 / 7.0) / 5.0);
    EXPECT_DOUBLE_EQ(s.median, 4.5);
    EXPECT_EQ(s.min, 2.0);
    EXPECT_EQ(s.max, 9.0);
    // Type 7 by hand: h = (n - 1) p = 7 p on the sorted values x_0 .. x_7.
    EXPECT_NEAR(s.quantile5, 2.7, 1e-14);   // h = 0.35: 2 + 0.35 (4 - 2)
    EXPECT_NEAR(s.quantile16, 4.0, 1e-14);  // h = 1.12: between 4 and 4
    EXPECT_NEAR(s.quantile25, 4.0, 1e-14);  // h = 1.75
    EXPECT_NEAR(s.quantile75, 5.5, 1e-14);  // h = 5.25: 5 + 0.25 (7 - 5)
    EXPECT_NEAR(s.quantile84, 6.76, 1e-14); // h = 5.88: 5 + 0.88 (7 - 5)
    EXPECT_NEAR(s.quantile95, 8.3, 1e-14);  // h = 6.65: 7 + 0.65 (9 - 7)
    EXPECT_EQ(quantile(x, 0), 2.0);
    EXPECT_EQ(quantile(x, 1), 9.0);
    // Unsorted input gives the same.
    EXPECT_DOUBLE_EQ(quantile({9, 5, 2, 4, 7, 4, 5, 4}, 0.95), s.quantile95);
}

TEST(SampleStatistics, TwoValuesBootstrapIntervalIsTheirRange)
{
    // Resample means of {1, 3} are 1, 2, 3 with probabilities 1/4, 1/2, 1/4: about 500 of the
    // 2000 are 1 and 500 are 3, so the 2.5 % and 97.5 % points (rank 50 and 1950) are 1 and 3.
    const SampleStatistics s = computeSampleStatistics({1, 3});
    EXPECT_DOUBLE_EQ(s.standardDeviation, std::sqrt(2.0));
    EXPECT_EQ(s.meanConfidenceInterval.low, 1.0);
    EXPECT_EQ(s.meanConfidenceInterval.high, 3.0);
    EXPECT_EQ(s.meanConfidenceInterval.level, 0.95);
}

TEST(SampleStatistics, OneValueHasNoSpread)
{
    const SampleStatistics s = computeSampleStatistics({3.5});
    EXPECT_EQ(s.count, 1u);
    EXPECT_EQ(s.mean, 3.5);
    EXPECT_EQ(s.median, 3.5);
    EXPECT_EQ(s.min, 3.5);
    EXPECT_EQ(s.max, 3.5);
    EXPECT_EQ(s.quantile5, 3.5);
    EXPECT_EQ(s.quantile95, 3.5);
    EXPECT_TRUE(std::isnan(s.standardDeviation));
    EXPECT_TRUE(std::isnan(s.coefficientOfVariation));
    EXPECT_TRUE(std::isnan(s.meanConfidenceInterval.low));
    EXPECT_TRUE(std::isnan(s.meanConfidenceInterval.high));
    // Written "nan", not "-nan", so that every reader takes it.
    EXPECT_FALSE(std::signbit(s.standardDeviation));
    const RunningStatistics r = runningStatistics({3.5});
    EXPECT_TRUE(std::isnan(r.coefficientOfVariation[0]));
}

TEST(SampleStatistics, ZeroMeanHasUndefinedCoV)
{
    const SampleStatistics s = computeSampleStatistics({-1, 1});
    EXPECT_EQ(s.mean, 0.0);
    EXPECT_TRUE(std::isnan(s.coefficientOfVariation));
}

TEST(SampleStatistics, BadInputIsAnErrorNamingTheSample)
{
    const std::string empty = errorOf([] { computeSampleStatistics({}, "finalRunout of group 'nearFault'"); });
    EXPECT_NE(empty.find("finalRunout of group 'nearFault'"), std::string::npos) << empty;
    EXPECT_NE(empty.find("n = 0"), std::string::npos) << empty;
    const std::string nonFinite = errorOf([] { computeSampleStatistics({1, std::nan(""), 2}, "x"); });
    EXPECT_NE(nonFinite.find("value 2 of 3"), std::string::npos) << nonFinite;
    EXPECT_NE(errorOf([] { quantile({1, 2}, 1.5); }).find("outside [0, 1]"), std::string::npos);
    EXPECT_NE(errorOf([] { exceedanceCurve({1, 2}, 0); }).find("outside (0, 1)"), std::string::npos);
    BootstrapOptions b;
    b.level = 1;
    EXPECT_NE(errorOf([&] { bootstrapMeanInterval({1, 2}, b); }).find("outside (0, 1)"), std::string::npos);
    EXPECT_FALSE(errorOf([] { runningStatistics({}); }).empty());
}

TEST(SampleStatistics, AgreesWithPythonsStatisticsModule)
{
    if (!pythonAvailable()) GTEST_SKIP() << "python3 is not installed: no cross-check against its statistics module";
    // Run-out-like values (unsorted, with ties), a normal sample, and a skewed one.
    std::vector<std::vector<double>> sets{{12.7, 9.35, 14.2, 11.05, 9.35, 17.8, 10.6, 13.3, 12.7, 15.95, 8.8, 11.4, 10.1},
                                          normalSample(101, 11, 20, 3), {}};
    for (double u : uniformSample(57, 12)) sets[2].push_back(-std::log(1 - u) * 4.5); // exponential, mean 4.5
    for (const auto& x : sets) {
        const std::string script = "import statistics as st\nx = " + pythonList(x) +
                                   "\nq = st.quantiles(x, n=100, method='inclusive')\n"
                                   "print(repr(st.mean(x)), repr(st.stdev(x)), repr(st.median(x)), repr(min(x)), repr(max(x)))\n"
                                   "print(' '.join(repr(q[i - 1]) for i in (5, 16, 25, 75, 84, 95)))\n";
        const auto py = parseNumbers(runPython(script));
        ASSERT_EQ(py.size(), 11u);
        const SampleStatistics s = computeSampleStatistics(x);
        // python computes mean and stdev exactly (fractions) and rounds once; here sums in double:
        // within the bound of recursive summation, n eps of the magnitude.
        const double eps = std::numeric_limits<double>::epsilon();
        const double scale = std::max(std::abs(py[0]), py[1]);
        const double summation = static_cast<double>(x.size()) * eps * scale;
        EXPECT_NEAR(s.mean, py[0], summation);
        EXPECT_NEAR(s.standardDeviation, py[1], summation);
        EXPECT_NEAR(s.coefficientOfVariation, py[1] / py[0], summation / std::abs(py[0]));
        // Odd sizes: the median is a sample value, exactly.
        EXPECT_EQ(s.median, py[2]);
        EXPECT_EQ(s.min, py[3]);
        EXPECT_EQ(s.max, py[4]);
        // The same interpolation written in another order (a + g (b - a) here, python's
        // (a (n - d) + b d) / n): a few roundings of the values' magnitude apart.
        const double q[6] = {s.quantile5, s.quantile16, s.quantile25, s.quantile75, s.quantile84, s.quantile95};
        const double interpolation = 4 * eps * std::max(std::abs(s.min), std::abs(s.max));
        for (int i = 0; i < 6; ++i) EXPECT_NEAR(q[i], py[5 + i], interpolation) << "quantile " << i << " of a set of " << x.size();
    }
}

TEST(SampleStatistics, RunningStatisticsAreThoseOfEachPrefix)
{
    const auto x = normalSample(300, 21, 35, 6);
    const RunningStatistics r = runningStatistics(x);
    ASSERT_EQ(r.mean.size(), x.size());
    // Each prefix recomputed here by the textbook formulas (two passes over the prefix).
    for (std::size_t k = 0; k < x.size(); ++k) {
        const double n = static_cast<double>(k + 1);
        double sum = 0;
        for (std::size_t i = 0; i <= k; ++i) sum += x[i];
        const double mean = sum / n;
        double ss = 0;
        for (std::size_t i = 0; i <= k; ++i) ss += (x[i] - mean) * (x[i] - mean);
        EXPECT_NEAR(r.mean[k], mean, 1e-12 * 35) << "n = " << k + 1;
        if (k == 0) continue;
        const double sd = std::sqrt(ss / (n - 1));
        EXPECT_NEAR(r.standardDeviation[k], sd, 1e-11 * 6) << "n = " << k + 1;
        EXPECT_NEAR(r.coefficientOfVariation[k], sd / mean, 1e-11) << "n = " << k + 1;
    }
    // The last entry is the whole sample's.
    const SampleStatistics s = computeSampleStatistics(x);
    EXPECT_NEAR(r.mean.back(), s.mean, 1e-12 * 35);
    EXPECT_NEAR(r.coefficientOfVariation.back(), s.coefficientOfVariation, 1e-12);
}
