#include "statistics/SampleStatistics.hpp"

#include "core/Error.hpp"
#include "core/Dictionary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace periSlide {

namespace {

// Positive quiet NaN: 0.0 / 0.0 gives the sign bit set on x86, which would be written "-nan".
constexpr double undefined = std::numeric_limits<double>::quiet_NaN();

void checkSample(const std::vector<double>& values, const std::string& what)
{
    if (values.empty()) throw Error("statistics of " + what + ": no values (n = 0); at least one is needed");
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
            throw Error("statistics of " + what + ": value " + std::to_string(i + 1) + " of " + std::to_string(values.size()) +
                        " is " + formatNumber(values[i]) + "; every value must be a finite number");
}

void checkProbability(double p, const std::string& what, const std::string& name)
{
    if (!(p >= 0 && p <= 1))
        throw Error("statistics of " + what + ": " + name + " " + formatNumber(p) + " is outside [0, 1]");
}

double ratioOrUndefined(double sd, double mean) { return std::isnan(sd) || mean == 0 ? undefined : sd / mean; }

} // namespace

double sampleMean(const std::vector<double>& values, const std::string& what)
{
    checkSample(values, what);
    // Two passes: the correction term removes most of the rounding of the first sum.
    double sum = 0;
    for (double x : values) sum += x;
    const double n = static_cast<double>(values.size());
    const double first = sum / n;
    double correction = 0;
    for (double x : values) correction += x - first;
    return first + correction / n;
}

double sampleStandardDeviation(const std::vector<double>& values, const std::string& what)
{
    const double mean = sampleMean(values, what);
    if (values.size() < 2) return undefined;
    double ss = 0, s = 0;
    for (double x : values) {
        ss += (x - mean) * (x - mean);
        s += x - mean;
    }
    const double n = static_cast<double>(values.size());
    return std::sqrt((ss - s * s / n) / (n - 1)); // corrected two-pass (Chan, Golub & LeVeque)
}

double sortedQuantile(const std::vector<double>& sorted, double p)
{
    const double h = (static_cast<double>(sorted.size()) - 1) * p;
    const auto j = static_cast<std::size_t>(std::floor(h));
    if (j + 1 >= sorted.size()) return sorted.back();
    const double g = h - static_cast<double>(j);
    return sorted[j] + g * (sorted[j + 1] - sorted[j]);
}

double quantile(std::vector<double> values, double p, const std::string& what)
{
    checkSample(values, what);
    checkProbability(p, what, "the quantile's probability");
    std::sort(values.begin(), values.end());
    return sortedQuantile(values, p);
}

std::uint64_t uniformIndex(std::mt19937_64& engine, std::uint64_t n)
{
    // 2^64 mod n, computed in 64 bits as (2^64 - n) mod n.
    const std::uint64_t threshold = (0 - n) % n;
    for (;;) {
        const std::uint64_t x = engine();
        if (x >= threshold) return x % n;
    }
}

ConfidenceInterval bootstrapMeanInterval(const std::vector<double>& values, const BootstrapOptions& options, const std::string& what)
{
    checkSample(values, what);
    if (!(options.level > 0 && options.level < 1))
        throw Error("statistics of " + what + ": confidence level " + formatNumber(options.level) + " is outside (0, 1)");
    if (options.resamples < 2)
        throw Error("statistics of " + what + ": " + std::to_string(options.resamples) + " bootstrap resamples; at least 2 are needed");
    ConfidenceInterval ci;
    ci.level = options.level;
    if (values.size() < 2) {
        ci.low = ci.high = undefined;
        return ci;
    }
    std::mt19937_64 engine(options.seed);
    const std::uint64_t n = values.size();
    std::vector<double> means(options.resamples);
    for (double& m : means) {
        double sum = 0;
        for (std::uint64_t i = 0; i < n; ++i) sum += values[uniformIndex(engine, n)];
        m = sum / static_cast<double>(n);
    }
    std::sort(means.begin(), means.end());
    const double alpha = 1 - options.level;
    ci.low = sortedQuantile(means, alpha / 2);
    ci.high = sortedQuantile(means, 1 - alpha / 2);
    return ci;
}

SampleStatistics computeSampleStatistics(const std::vector<double>& values, const std::string& what, const BootstrapOptions& bootstrap)
{
    checkSample(values, what);
    SampleStatistics s;
    s.count = values.size();
    s.mean = sampleMean(values, what);
    s.standardDeviation = sampleStandardDeviation(values, what);
    s.coefficientOfVariation = ratioOrUndefined(s.standardDeviation, s.mean);
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    s.min = sorted.front();
    s.max = sorted.back();
    s.median = sortedQuantile(sorted, 0.5);
    s.quantile5 = sortedQuantile(sorted, 0.05);
    s.quantile16 = sortedQuantile(sorted, 0.16);
    s.quantile25 = sortedQuantile(sorted, 0.25);
    s.quantile75 = sortedQuantile(sorted, 0.75);
    s.quantile84 = sortedQuantile(sorted, 0.84);
    s.quantile95 = sortedQuantile(sorted, 0.95);
    s.meanConfidenceInterval = bootstrapMeanInterval(values, bootstrap, what);
    s.bootstrap = bootstrap;
    return s;
}

RunningStatistics runningStatistics(const std::vector<double>& values, const std::string& what)
{
    checkSample(values, what);
    RunningStatistics r;
    double mean = 0, m2 = 0;
    for (std::size_t k = 0; k < values.size(); ++k) {
        const double n = static_cast<double>(k + 1);
        const double delta = values[k] - mean;
        mean += delta / n;
        m2 += delta * (values[k] - mean);
        const double sd = k == 0 ? undefined : std::sqrt(m2 / (n - 1));
        r.mean.push_back(mean);
        r.standardDeviation.push_back(sd);
        r.coefficientOfVariation.push_back(ratioOrUndefined(sd, mean));
    }
    return r;
}

double dkwEpsilon(std::size_t n, double alpha) { return std::sqrt(std::log(2 / alpha) / (2 * static_cast<double>(n))); }

std::vector<ExceedancePoint> exceedanceCurve(const std::vector<double>& values, double alpha, const std::string& what)
{
    checkSample(values, what);
    if (!(alpha > 0 && alpha < 1))
        throw Error("statistics of " + what + ": the exceedance band's alpha " + formatNumber(alpha) + " is outside (0, 1)");
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    const double n = static_cast<double>(sorted.size());
    const double eps = dkwEpsilon(sorted.size(), alpha);
    std::vector<ExceedancePoint> curve;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        if (i + 1 < sorted.size() && sorted[i + 1] == sorted[i]) continue; // ties: the last of them counts
        ExceedancePoint p;
        p.x = sorted[i];
        p.probability = (n - static_cast<double>(i + 1)) / n;
        p.lower = std::max(0.0, p.probability - eps);
        p.upper = std::min(1.0, p.probability + eps);
        curve.push_back(p);
    }
    return curve;
}

} // namespace periSlide
