// Ground-motion source `synthetic`: a stochastic (Kanai-Tajimi, Clough-Penzien, Saragoni-Hart) or
// pulse-like (Mavroeidis-Papageorgiou) motion (SyntheticMotion.hpp).
//     motion synthetic;
//     synthetic { model stochastic; seed 1; PGA 0.3; ... }

#include "core/Dictionary.hpp"
#include "groundMotion/GroundMotionSource.hpp"
#include "groundMotion/SyntheticMotion.hpp"

#include <cmath>
#include <functional>
#include <memory>
#include <random>

namespace periSlide {

namespace {
/// FNV-1a: a hash of a key that is the same on every platform (std::hash is not).
std::uint64_t stableHash(const std::string& s)
{
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char ch : s) {
        h ^= ch;
        h *= 1099511628211ULL;
    }
    return h;
}

class SyntheticMotionSource final : public GroundMotionSource {
public:
    explicit SyntheticMotionSource(const Dictionary& d) : dict_(d) {}
    LoadedMotion load(std::optional<std::uint64_t> seed) const override { return loadSyntheticMotion(dict_, seed); }

private:
    const Dictionary& dict_;
};
const bool registered = GroundMotionSourceRegistry::add(
    "synthetic", "a stochastic or pulse-like synthetic motion",
    [](const Dictionary& d, const std::filesystem::path&) { return std::make_unique<SyntheticMotionSource>(d); });
} // namespace

LoadedMotion loadSyntheticMotion(const Dictionary& d, std::optional<std::uint64_t> seedOverride)
{
    const std::string model = d.getWord("model", {"stochastic", "pulse"});
    const double dt = d.getOrDefault<double>("deltaT", 0.005);
    if (!(dt > 0)) throw InputError(d.entry("deltaT").where, "deltaT (s) of the synthetic motion must be positive");
    const double nyquist = 0.5 / dt;
    const auto seed = seedOverride ? *seedOverride : d.getOrDefault<std::uint64_t>("seed", 1);
    // A parameter is a number, or a range (low high) from which each seed draws its own value
    // uniformly (reproducibly: the draw depends only on the seed and the key), for varied suites.
    // `valid` says what the model accepts; a number or either end of a range outside it is an
    // InputError at the key.
    auto param = [&](const std::string& key, double fallback, const std::function<bool(double)>& valid, const std::string& expected) {
        const Entry* e = d.findEntry(key);
        d.markUsed(key);
        if (!e) return fallback;
        auto check = [&](double x) {
            if (!valid(x)) throw InputError(e->where, key + " must be " + expected + ", got " + formatNumber(x));
            return x;
        };
        if (e->values.size() == 1 && e->values[0].isList()) {
            const auto range = d.get<std::vector<double>>(key);
            if (range.size() != 2 || !(range[0] <= range[1]))
                throw InputError(e->where, key + ": expected a number or a range (low high) with low <= high");
            check(range[0]);
            check(range[1]);
            std::mt19937_64 engine(seed * 0x9E3779B97F4A7C15ULL ^ stableHash(key));
            const double u = static_cast<double>(engine() >> 11) * 0x1.0p-53;
            return range[0] + u * (range[1] - range[0]);
        }
        return check(d.get<double>(key));
    };
    const auto positive = [](double x) { return x > 0; };
    const auto nonNegative = [](double x) { return x >= 0; };
    const auto fraction = [](double x) { return x > 0 && x < 1; };
    const auto belowNyquist = [&](double x) { return x > 0 && x < nyquist; };
    const auto zeroOrBelowNyquist = [&](double x) { return x >= 0 && x < nyquist; };
    const std::string nyq = formatNumber(nyquist) + " Hz (the Nyquist frequency of deltaT)";
    StochasticParameters s;
    s.seed = seed;
    s.duration = param("duration", 20.0, positive, "positive (s)");
    s.dominantFrequency = param("dominantFrequency", s.dominantFrequency, belowNyquist, "in (0, " + nyq + ")");
    s.groundDamping = param("groundDamping", s.groundDamping, fraction, "in (0, 1)");
    s.filterFrequency = param("filterFrequency", 0.4 * s.dominantFrequency, zeroOrBelowNyquist, // the default's ratio (SyntheticMotion.hpp)
                              "in [0, " + nyq + ") (0: no Clough-Penzien filter)");
    s.filterDamping = param("filterDamping", s.filterDamping, fraction, "in (0, 1)");
    s.envelopePeakFraction = param("envelopePeakFraction", s.envelopePeakFraction, fraction, "in (0, 1)");
    s.envelopeEndAmplitude = param("envelopeEndAmplitude", s.envelopeEndAmplitude, fraction, "in (0, 1)");
    s.highPassFrequency = param("highPassFrequency", s.highPassFrequency, zeroOrBelowNyquist, "in [0, " + nyq + ") (0: none)");
    LoadedMotion m;
    m.record.format = "synthetic";
    m.record.units = "m/s^2";
    m.record.dt = dt;
    if (model == "stochastic") {
        s.targetPGA = param("PGA", 0.3, positive, "positive (g)") * standardGravity;
        m.acceleration = generateStochasticMotion(s, dt);
        m.name = "stochastic-seed" + std::to_string(seed);
        m.description = "synthetic non-pulse motion: Kanai-Tajimi filtered white noise (fg " + formatNumber(s.dominantFrequency) +
                        " Hz, zeta_g " + formatNumber(s.groundDamping) + "), Clough-Penzien filter (" + formatNumber(s.filterFrequency) +
                        " Hz, " + formatNumber(s.filterDamping) + "), Saragoni-Hart envelope (eps " + formatNumber(s.envelopePeakFraction) +
                        ", eta " + formatNumber(s.envelopeEndAmplitude) + ", " + formatNumber(s.duration) + " s), high-pass " +
                        formatNumber(s.highPassFrequency) + " Hz, seed " + std::to_string(seed) + ", dt " + formatNumber(dt) + " s";
    } else {
        PulseParameters p;
        const auto any = [](double x) { return std::isfinite(x); };
        p.amplitude = param("amplitude", p.amplitude, positive, "positive (m/s)");
        p.frequency = param("frequency", p.frequency, belowNyquist, "in (0, " + nyq + ")");
        p.gamma = param("gamma", p.gamma, [](double x) { return x > 1; }, "> 1");
        p.phaseDeg = param("phase", p.phaseDeg, any, "a number (deg)");
        p.peakTime = param("peakTime", p.peakTime, nonNegative, ">= 0 (s)");
        const double background = param("background", 0.0, nonNegative, ">= 0 (background PGA / pulse PGA)");
        m.acceleration = generatePulseOnBackground(p, s, background, dt, s.duration);
        m.name = "pulse-seed" + std::to_string(seed);
        m.description = "synthetic pulse-like motion: Mavroeidis-Papageorgiou pulse (A " + formatNumber(p.amplitude) + " m/s, fP " +
                        formatNumber(p.frequency) + " Hz, gamma " + formatNumber(p.gamma) + ", nu " + formatNumber(p.phaseDeg) + " deg, t0 " +
                        formatNumber(p.peakTime) + " s)" +
                        (background > 0 ? " on a stochastic background of " + formatNumber(background) + " x its PGA (seed " +
                                              std::to_string(seed) + ")"
                                        : "") +
                        ", " + formatNumber(s.duration) + " s, dt " + formatNumber(dt) + " s";
    }
    m.record.event = m.description;
    return m;
}

} // namespace periSlide
