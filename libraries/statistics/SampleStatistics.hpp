#pragma once
// Statistics of one sample of a Monte Carlo study (e.g. the final run-outs of a ground-motion
// group): moments, order statistics, a bootstrap interval of the mean, the running mean and CoV
// against the number of samples, and the empirical exceedance curve with a confidence band.
//
// Definitions (the ones the statistics file and the tables name):
// - standard deviation: the sample one, sqrt(sum (x - mean)^2 / (n - 1));
// - CoV: standardDeviation / mean (nan where the mean is 0);
// - quantile(p): Hyndman & Fan (1996) type 7, the default of R and numpy and python's
//   statistics.quantiles(method='inclusive'): h = (n - 1) p, x_(floor h) + (h - floor h)
//   (x_(floor h + 1) - x_(floor h)) on the sorted values counted from 0; the median is quantile(0.5);
// - meanConfidenceInterval: bootstrap percentile interval: B resamples of n values drawn with
//   replacement (std::mt19937_64 seeded with `seed`; an index is drawn from the raw 64-bit output
//   by rejection, so no library distribution is involved and the interval is the same bit for bit
//   on every platform), the type-7 quantiles alpha/2 and 1 - alpha/2 of the B resample means;
// - exceedance: P(X > x) = #(values > x) / n at each distinct sample value, with the
//   Dvoretzky-Kiefer-Wolfowitz (Massart 1990) simultaneous band P +- epsilon,
//   epsilon = sqrt(ln(2 / alpha) / (2 n)), clipped to [0, 1].
//
// Undefined values are quiet NaN (written `nan`, which the Dictionary reader, python's float()
// and gnuplot all read): with n = 1 the standard deviation, the CoV and the confidence interval
// (one value says nothing about the spread); the running CoV at n = 1. An empty sample, or a
// value that is not finite, is an Error that names the sample.

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace periSlide {

struct BootstrapOptions {
    double level = 0.95;              // of the interval, in (0, 1)
    std::size_t resamples = 2000;     // B
    std::uint64_t seed = 5489;        // std::mt19937_64's default seed
};

struct ConfidenceInterval {
    double low = 0, high = 0;
    double level = 0.95;
};

struct SampleStatistics {
    std::size_t count = 0;
    double mean = 0;
    double standardDeviation = 0;     // sample (n - 1); nan for n = 1
    double coefficientOfVariation = 0; // standardDeviation / mean; nan for n = 1 or mean = 0
    double median = 0;
    double min = 0, max = 0;
    double quantile5 = 0, quantile16 = 0, quantile25 = 0, quantile75 = 0, quantile84 = 0, quantile95 = 0;
    ConfidenceInterval meanConfidenceInterval;  // bootstrap percentile; nan nan for n = 1
    BootstrapOptions bootstrap;       // how the interval was made
};

/// Every statistic of `values`; `what` names the sample in error messages (e.g. "finalRunout of
/// group 'nearFault'"). Empty or non-finite input is an Error.
SampleStatistics computeSampleStatistics(const std::vector<double>& values, const std::string& what = "the sample",
                                         const BootstrapOptions& bootstrap = {});

double sampleMean(const std::vector<double>& values, const std::string& what = "the sample");
/// nan for one value.
double sampleStandardDeviation(const std::vector<double>& values, const std::string& what = "the sample");
/// Type-7 quantile of `p` in [0, 1] (the values need not be sorted).
double quantile(std::vector<double> values, double p, const std::string& what = "the sample");
/// Type-7 quantile of values already sorted ascending.
double sortedQuantile(const std::vector<double>& sorted, double p);
/// Bootstrap percentile interval of the mean (see the definitions above); nan nan for one value.
ConfidenceInterval bootstrapMeanInterval(const std::vector<double>& values, const BootstrapOptions& options = {},
                                         const std::string& what = "the sample");
/// An index in [0, n) from the raw 64-bit output of `engine`, exactly uniform: outputs below
/// 2^64 mod n are rejected, the rest taken mod n (n >= 1).
std::uint64_t uniformIndex(std::mt19937_64& engine, std::uint64_t n);

/// mean[k] and coefficientOfVariation[k] of the first k + 1 values, in the order given
/// (Welford's update, so that long runs of similar values lose no digits); CoV nan at k = 0.
struct RunningStatistics {
    std::vector<double> mean;
    std::vector<double> standardDeviation;
    std::vector<double> coefficientOfVariation;
};
RunningStatistics runningStatistics(const std::vector<double>& values, const std::string& what = "the sample");

struct ExceedancePoint {
    double x = 0;
    double probability = 0;           // P(X > x), empirical
    double lower = 0, upper = 0;      // the DKW band, clipped to [0, 1]
};
/// One point per distinct sample value, ascending; `alpha` in (0, 1) (0.05: a 95 % band).
std::vector<ExceedancePoint> exceedanceCurve(const std::vector<double>& values, double alpha = 0.05,
                                             const std::string& what = "the sample");
/// The half-width of the DKW band for n values: sqrt(ln(2 / alpha) / (2 n)).
double dkwEpsilon(std::size_t n, double alpha);

} // namespace periSlide
