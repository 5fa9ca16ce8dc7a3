#include "groundMotion/SyntheticMotion.hpp"

#include "core/Error.hpp"
#include "groundMotion/ButterworthFilter.hpp"
#include "groundMotion/Integration.hpp"
#include "groundMotion/ResponseSpectrum.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace periSlide {

namespace {
constexpr double pi = std::numbers::pi;

void checkPulse(const PulseParameters& p)
{
    if (!(p.frequency > 0)) throw Error("pulse: frequency fP must be positive");
    if (!(p.gamma > 1)) throw Error("pulse: gamma must be > 1");
}
} // namespace

double pulseAcceleration(const PulseParameters& p, double t)
{
    const double u = t - p.peakTime;
    if (std::abs(u) > p.gamma / (2.0 * p.frequency)) return 0.0;
    const double nu = p.phaseDeg * pi / 180.0;
    const double alpha = 2 * pi * p.frequency / p.gamma, beta = 2 * pi * p.frequency;
    return -p.amplitude * pi * p.frequency / p.gamma *
           (std::sin(alpha * u) * std::cos(beta * u + nu) + p.gamma * (1.0 + std::cos(alpha * u)) * std::sin(beta * u + nu));
}

Accelerogram generatePulseMotion(const PulseParameters& p, double dt, double duration)
{
    checkPulse(p);
    if (!(dt > 0) || !(duration > 0)) throw Error("pulse: dt and duration must be positive");
    Accelerogram a;
    a.dt = dt;
    const auto n = static_cast<std::size_t>(std::floor(duration / dt + 1e-9)) + 1;
    a.values.resize(n);
    for (std::size_t i = 0; i < n; ++i) a.values[i] = pulseAcceleration(p, dt * static_cast<double>(i));
    return a;
}

std::vector<double> gaussianWhiteNoise(std::size_t n, std::uint64_t seed)
{
    std::mt19937_64 engine(seed);
    auto uniform = [&] { return (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53; }; // (0, 1)
    std::vector<double> z(n);
    for (std::size_t i = 0; i < n; i += 2) {
        const double r = std::sqrt(-2.0 * std::log(uniform()));
        const double theta = 2.0 * pi * uniform();
        z[i] = r * std::cos(theta);
        if (i + 1 < n) z[i + 1] = r * std::sin(theta);
    }
    return z;
}

Accelerogram generateStochasticMotion(const StochasticParameters& p, double dt)
{
    if (!(dt > 0) || !(p.duration > 0)) throw Error("stochastic motion: dt and duration must be positive");
    if (!(p.dominantFrequency > 0) || !(p.groundDamping > 0 && p.groundDamping < 1))
        throw Error("stochastic motion: need dominantFrequency > 0 and 0 < groundDamping < 1");
    if (!(p.envelopePeakFraction > 0 && p.envelopePeakFraction < 1) || !(p.envelopeEndAmplitude > 0 && p.envelopeEndAmplitude < 1))
        throw Error("stochastic motion: envelope parameters eps and eta must lie in (0, 1)");
    if (!(p.targetPGA > 0)) throw Error("stochastic motion: targetPGA must be positive");
    const auto n = static_cast<std::size_t>(std::floor(p.duration / dt + 1e-9)) + 1;
    std::vector<double> w = gaussianWhiteNoise(n, p.seed);
    // Kanai-Tajimi: soil oscillator driven by the noise; the ground acceleration is the absolute
    // acceleration -(2 zeta_g wg u' + wg^2 u) of u'' + 2 zeta_g wg u' + wg^2 u = -w.
    const double wg = 2 * pi * p.dominantFrequency;
    const SdofResponse r = computeSdofResponse(w, dt, 1.0 / p.dominantFrequency, p.groundDamping);
    std::vector<double> kt(n);
    for (std::size_t i = 0; i < n; ++i) kt[i] = -(2 * p.groundDamping * wg * r.velocity[i] + wg * wg * r.displacement[i]);
    if (p.filterFrequency > 0) {
        // Clough-Penzien: relative acceleration u'' = -kt - 2 zeta_f wf u' - wf^2 u of the second oscillator.
        const double wf = 2 * pi * p.filterFrequency;
        const SdofResponse f = computeSdofResponse(kt, dt, 1.0 / p.filterFrequency, p.filterDamping);
        for (std::size_t i = 0; i < n; ++i) kt[i] = -kt[i] - 2 * p.filterDamping * wf * f.velocity[i] - wf * wf * f.displacement[i];
    }
    Accelerogram a;
    a.dt = dt;
    a.values.resize(n);
    const double eps = p.envelopePeakFraction, eta = p.envelopeEndAmplitude;
    const double b = -eps * std::log(eta) / (1.0 + eps * (std::log(eps) - 1.0));
    const double c = b / eps;
    const double scaleEnv = std::pow(std::numbers::e / eps, b);
    for (std::size_t i = 0; i < n; ++i) {
        const double s = dt * static_cast<double>(i) / p.duration;
        const double env = (s > 0) ? scaleEnv * std::pow(s, b) * std::exp(-c * s) : 0.0;
        a.values[i] = env * kt[i];
    }
    if (p.highPassFrequency > 0)
        ButterworthFilter(ButterworthFilter::Type::highPass, dt, 4, p.highPassFrequency).apply(a.values);
    const double pga = peakAbsolute(a.values);
    for (double& x : a.values) x *= p.targetPGA / pga;
    return a;
}

Accelerogram generatePulseOnBackground(const PulseParameters& pulse, StochasticParameters background, double backgroundRatio,
                                       double dt, double duration)
{
    Accelerogram a = generatePulseMotion(pulse, dt, duration);
    if (backgroundRatio <= 0) return a;
    background.duration = duration;
    background.targetPGA = backgroundRatio * peakAbsolute(a.values);
    const Accelerogram bg = generateStochasticMotion(background, dt);
    for (std::size_t i = 0; i < a.size() && i < bg.size(); ++i) a.values[i] += bg.values[i];
    return a;
}

} // namespace periSlide
