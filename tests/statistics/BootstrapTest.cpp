// The bootstrap percentile interval of the mean: the same bits on every run and platform (checked
// against python3 drawing the same resamples with its own MT19937-64 written out in the test),
// around the mean, 2 z s / sqrt(n) wide as n grows, and equal to the t interval for a normal
// sample within its Monte Carlo error.

#include "Support.hpp"

#include "statistics/SampleStatistics.hpp"

#include <gsl/gsl_cdf.h>

using namespace periSlide;
using namespace periSlide::test;

TEST(Bootstrap, TheEngineIsTheStandardsMt19937_64)
{
    // [rand.predef]: the 10000th output of a default-constructed std::mt19937_64.
    std::mt19937_64 g;
    g.discard(9999);
    EXPECT_EQ(g(), 9981545732273789042ull);
}

TEST(Bootstrap, UniformIndexRejectsTheIncompleteTop)
{
    // n = 2^63 + 1: 2^64 mod n = 2^63 - 1, so outputs below it are rejected; every index < n.
    std::mt19937_64 g(7), h(7);
    const std::uint64_t n = (1ull << 63) + 1;
    for (int i = 0; i < 1000; ++i) {
        const std::uint64_t k = uniformIndex(g, n);
        std::uint64_t x = h();
        while (x < (1ull << 63) - 1) x = h();
        EXPECT_EQ(k, x % n);
    }
    // n = 1: always 0, one draw each.
    EXPECT_EQ(uniformIndex(g, 1), 0u);
}

TEST(Bootstrap, SameBitsEveryTimeAndAnotherSeedGivesAnother)
{
    const auto x = normalSample(40, 3, 10, 2);
    const ConfidenceInterval a = bootstrapMeanInterval(x), b = bootstrapMeanInterval(x);
    EXPECT_EQ(a.low, b.low);
    EXPECT_EQ(a.high, b.high);
    BootstrapOptions other;
    other.seed = 99;
    const ConfidenceInterval c = bootstrapMeanInterval(x, other);
    EXPECT_NE(a.low, c.low);
    EXPECT_NE(a.high, c.high);
}

TEST(Bootstrap, EqualsAnIndependentComputationBitForBit)
{
    if (!pythonAvailable()) GTEST_SKIP() << "python3 is not installed: no independent bootstrap";
    const auto x = normalSample(25, 5, 12, 3);
    // MT19937-64 with the parameters of [rand.predef] (b = 0x71d67fffeda60000), the index by rejection of
    // outputs below 2^64 mod n, the resample mean summed in order, then type-7 quantiles.
    const std::string script = R"(
M = (1 << 64) - 1
class MT64:
    def __init__(self, seed):
        self.mt = [seed & M]
        for i in range(1, 312):
            p = self.mt[-1]
            self.mt.append((6364136223846793005 * (p ^ (p >> 62)) + i) & M)
        self.i = 312
    def __call__(self):
        mt = self.mt
        if self.i >= 312:
            for k in range(312):
                y = (mt[k] & 0xFFFFFFFF80000000) | (mt[(k + 1) % 312] & 0x7FFFFFFF)
                mt[k] = mt[(k + 156) % 312] ^ (y >> 1) ^ (0xB5026F5AA96619E9 if y & 1 else 0)
            self.i = 0
        y = mt[self.i]; self.i += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        y ^= y >> 43
        return y & M
def index(g, n):
    t = (1 << 64) % n
    while True:
        v = g()
        if v >= t: return v % n
def q7(s, p):
    h = (len(s) - 1) * p
    j = int(h)
    if j + 1 >= len(s): return s[-1]
    return s[j] + (h - j) * (s[j + 1] - s[j])
check = MT64(5489)
for _ in range(9999): check()
assert check() == 9981545732273789042
x = )" + pythonList(x) + R"(
for seed, B, level in ((5489, 2000, 0.95), (12345, 999, 0.9)):
    g = MT64(seed)
    means = []
    for b in range(B):
        s = 0.0
        for i in range(len(x)): s += x[index(g, len(x))]
        means.append(s / len(x))
    means.sort()
    a = 1 - level
    print(repr(q7(means, a / 2)), repr(q7(means, 1 - a / 2)))
)";
    const auto py = parseNumbers(runPython(script));
    ASSERT_EQ(py.size(), 4u);
    const ConfidenceInterval a = bootstrapMeanInterval(x);
    EXPECT_EQ(a.low, py[0]);
    EXPECT_EQ(a.high, py[1]);
    BootstrapOptions o;
    o.seed = 12345;
    o.resamples = 999;
    o.level = 0.9;
    const ConfidenceInterval b = bootstrapMeanInterval(x, o);
    EXPECT_EQ(b.low, py[2]);
    EXPECT_EQ(b.high, py[3]);
}

TEST(Bootstrap, ContainsTheMeanAndShrinksLikeOneOverRootN)
{
    // For a normal sample the percentile interval is close to mean +- z s / sqrt(n), z = 1.96:
    // its width over s / sqrt(n) is 2 z up to the Monte Carlo error of the 2.5 % and 97.5 %
    // points of B = 2000 resample means (sd sqrt(p (1 - p) / B) / phi(z) = 0.06 standard errors
    // each, 2.2 % of the width) and the factor sqrt((n - 1) / n); 9 % is 4 such sd.
    const double z = gsl_cdf_ugaussian_Pinv(0.975);
    for (std::size_t n : {100u, 400u, 1600u, 6400u}) {
        const auto x = normalSample(n, 100 + n, 8, 2.5);
        const SampleStatistics s = computeSampleStatistics(x);
        EXPECT_LT(s.meanConfidenceInterval.low, s.mean) << "n = " << n;
        EXPECT_GT(s.meanConfidenceInterval.high, s.mean) << "n = " << n;
        const double standardError = s.standardDeviation / std::sqrt(static_cast<double>(n));
        const double width = s.meanConfidenceInterval.high - s.meanConfidenceInterval.low;
        EXPECT_NEAR(width / standardError, 2 * z, 0.09 * 2 * z) << "n = " << n;
    }
}

TEST(Bootstrap, MatchesTheTIntervalOfANormalSample)
{
    // t interval: mean +- t(0.975, n - 1) s / sqrt(n) (GSL's t quantile). The percentile
    // interval differs by its Monte Carlo error (0.06 standard errors per end, see above), by
    // t - z (0.012 se at n = 200) and by sample skewness (under 0.01 se): 0.25 se is 4 sd.
    const std::size_t n = 200;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const auto x = normalSample(n, seed, 14, 4);
        const SampleStatistics s = computeSampleStatistics(x);
        const double se = s.standardDeviation / std::sqrt(static_cast<double>(n));
        const double t = gsl_cdf_tdist_Pinv(0.975, static_cast<double>(n - 1));
        EXPECT_NEAR(s.meanConfidenceInterval.low, s.mean - t * se, 0.25 * se) << "seed " << seed;
        EXPECT_NEAR(s.meanConfidenceInterval.high, s.mean + t * se, 0.25 * se) << "seed " << seed;
    }
}
