// The empirical exceedance curve P(X > x) and its Dvoretzky-Kiefer-Wolfowitz band: the counts at
// a small set by hand (ties included), 2000 uniform and exponential draws whose true 1 - F lies in
// the band, and the band's coverage over many samples against Kolmogorov's limit law.

#include "Support.hpp"

#include "statistics/SampleStatistics.hpp"

#include <algorithm>

using namespace periSlide;
using namespace periSlide::test;

namespace {

/// Whether the true survival function S lies in the band everywhere: the empirical curve is a
/// step function, so the supremum of |S_n - S| is reached at a sample value, from the left
/// (where S_n is the previous step's value, 1 before the first) or at it.
template <class Survival> bool bandHolds(const std::vector<ExceedancePoint>& curve, double eps, Survival S)
{
    double previous = 1;
    for (const auto& p : curve) {
        const double s = S(p.x);
        if (std::abs(s - previous) > eps || s < p.lower || s > p.upper) return false;
        previous = p.probability;
    }
    return true;
}

/// Kolmogorov's limit: P(sup |F_n - F| sqrt(n) > lambda) = 2 sum (-1)^(k-1) exp(-2 k^2 lambda^2).
double kolmogorovTail(double lambda)
{
    double q = 0;
    for (int k = 1; k < 100; ++k) q += 2 * ((k % 2) ? 1 : -1) * std::exp(-2.0 * k * k * lambda * lambda);
    return q;
}

} // namespace

TEST(Exceedance, CountsOfASmallSetByHand)
{
    // Sorted: 1 2 2 3 5. P(X > 1) = 4/5, P(X > 2) = 2/5, P(X > 3) = 1/5, P(X > 5) = 0.
    const auto curve = exceedanceCurve({3, 2, 5, 1, 2}, 0.05);
    ASSERT_EQ(curve.size(), 4u);
    const double eps = std::sqrt(std::log(2 / 0.05) / (2 * 5.0));
    EXPECT_DOUBLE_EQ(dkwEpsilon(5, 0.05), eps);
    const double x[4] = {1, 2, 3, 5}, p[4] = {0.8, 0.4, 0.2, 0};
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(curve[i].x, x[i]);
        EXPECT_DOUBLE_EQ(curve[i].probability, p[i]);
        EXPECT_DOUBLE_EQ(curve[i].lower, std::max(0.0, p[i] - eps)) << i;
        EXPECT_DOUBLE_EQ(curve[i].upper, std::min(1.0, p[i] + eps)) << i;
    }
    EXPECT_EQ(curve[3].lower, 0.0);  // clipped
    EXPECT_EQ(curve[0].upper, 1.0);  // 0.8 + 0.607: clipped
}

TEST(Exceedance, TrueCurveOfUniformAndExponentialDrawsLiesInTheBand)
{
    // A 95 % simultaneous band: for these fixed seeds the true curve lies inside (a 95 % event
    // for any seed; the coverage test below checks the rate).
    const std::size_t n = 2000;
    const auto u = uniformSample(n, 2024);
    const double eps = dkwEpsilon(n, 0.05);
    EXPECT_NEAR(eps, 0.0303681, 1e-7); // sqrt(ln 40 / 4000)
    EXPECT_TRUE(bandHolds(exceedanceCurve(u, 0.05), eps, [](double x) { return 1 - x; }));
    std::vector<double> e;
    for (double v : uniformSample(n, 2025)) e.push_back(-3 * std::log(1 - v)); // mean 3
    const auto curve = exceedanceCurve(e, 0.05);
    EXPECT_EQ(curve.size(), n); // continuous: no ties
    EXPECT_TRUE(bandHolds(curve, eps, [](double x) { return std::exp(-x / 3); }));
    // And the empirical curve at the i-th smallest value (from 0) is the n - i - 1 larger ones over n.
    std::sort(e.begin(), e.end());
    for (std::size_t i = 0; i < n; i += 97) {
        EXPECT_EQ(curve[i].x, e[i]);
        EXPECT_EQ(curve[i].probability, static_cast<double>(n - i - 1) / n);
    }
}

TEST(Exceedance, BandCoverageIsAtLeastItsLevelAndNearKolmogorovsLimit)
{
    // DKW (Massart's constant) guarantees coverage >= 1 - alpha; the coverage tends to
    // 1 - Q(sqrt(n) eps) with Kolmogorov's Q, and for n = 100 is close to 1 - Q(eps (sqrt(n) +
    // 0.12 + 0.11 / sqrt(n))) (Stephens 1970). R = 2000 replicates: binomial sd under 0.005.
    const std::size_t n = 100, R = 2000;
    const double alpha = 0.05, eps = dkwEpsilon(n, alpha);
    std::size_t covered = 0;
    for (std::size_t r = 0; r < R; ++r) {
        std::vector<double> x;
        for (double v : uniformSample(n, 7000 + r)) x.push_back(-std::log(1 - v));
        covered += bandHolds(exceedanceCurve(x, alpha), eps, [](double t) { return std::exp(-t); });
    }
    const double coverage = static_cast<double>(covered) / R;
    const double sd = std::sqrt(alpha * (1 - alpha) / R);
    const double stephens = 1 - kolmogorovTail(eps * (std::sqrt(100.0) + 0.12 + 0.11 / std::sqrt(100.0)));
    EXPECT_NEAR(1 - kolmogorovTail(std::sqrt(static_cast<double>(n)) * eps), 1 - alpha, 1e-5); // the limit is the level
    EXPECT_GE(coverage, 1 - alpha - 3 * sd);
    EXPECT_NEAR(coverage, stephens, 4 * sd) << "Stephens' approximation " << stephens;
}
