#pragma once
// Synthetic ground motions, bit-reproducible from a seed (std::mt19937_64, whose output the C++
// standard fixes, with our own Box-Muller transform instead of the implementation-defined
// std::normal_distribution).
//
// Mavroeidis & Papageorgiou (2003) velocity pulse, for |t - t0| <= gamma / (2 fP):
//     v(t) = A/2 [1 + cos(2 pi fP (t - t0) / gamma)] cos(2 pi fP (t - t0) + nu),   0 elsewhere;
// the acceleration is its exact derivative. Parameters: A (m/s), fP (Hz), gamma (> 1), nu (deg), t0 (s).
//
// Stochastic non-pulse motion: Gaussian white noise filtered by the Kanai-Tajimi soil filter
// (dominant frequency fg, damping zeta_g; absolute acceleration of the soil oscillator), then the
// Clough-Penzien second filter (f_f, zeta_f: the relative acceleration of a second oscillator
// driven by it, which takes out the long periods the Kanai-Tajimi spectrum keeps), modulated
// by the Saragoni-Hart envelope in the form of Boore (2003)
//     e(t) = (t/Tw)^b exp(-c t/Tw) (e/eps)^b,  b = -eps ln(eta) / (1 + eps (ln eps - 1)),  c = b / eps
// (peak at eps Tw, amplitude eta at Tw), high-passed (zero-phase Butterworth, order 4) to remove the
// drift that the Kanai-Tajimi spectrum's finite value at zero frequency would give the displacement,
// and scaled to the target PGA.
//
// The defaults (f_f = 0.4 fg, eps 0.35, high-pass 0.2 Hz) make the motion non-pulse in Baker's
// sense: the velocity has no single dominant long-period wave. Measured over seeds 1-100 at
// fg 2.5 Hz, 20 s: Baker PI > 0.85 for none (max 0.78), where the earlier defaults (f_f 0.2 fg,
// eps 0.2, high-pass 0.1 Hz) gave 10 of 100 (seeds 11, 15, 20 among the first 20). At fg 4 Hz
// none of 100 (max 0.61). Limitation: at a low dominant frequency with a short duration the
// velocity holds few cycles and some seeds still look pulse-like (fg 1.5 Hz, f_f 0.6 Hz, 20 s:
// 11 of 100 with PI > 0.85); suite mode checks each member's class (classMismatch).

#include "groundMotion/GroundMotionRecord.hpp"

#include <cstdint>

namespace periSlide {

struct PulseParameters {
    double amplitude = 0.5;  // A, m/s
    double frequency = 0.5;  // fP, Hz (pulse period 1/fP)
    double gamma = 2.0;      // oscillatory character, > 1
    double phaseDeg = 0.0;   // nu, degrees
    double peakTime = 5.0;   // t0, s
};

struct StochasticParameters {
    double duration = 20.0;          // Tw, s
    double dominantFrequency = 2.5;  // fg, Hz
    double groundDamping = 0.6;      // zeta_g
    double envelopePeakFraction = 0.35; // eps
    double envelopeEndAmplitude = 0.05; // eta
    double filterFrequency = 1.0;    // Clough-Penzien high-pass oscillator f_f (Hz; 0: none), 0.4 fg
    double filterDamping = 0.6;      // zeta_f
    double highPassFrequency = 0.2;  // Hz (0: none)
    double targetPGA = 0.3 * standardGravity; // m/s^2
    std::uint64_t seed = 1;
};

/// The pulse acceleration at time t (the time derivative of the pulse velocity).
double pulseAcceleration(const PulseParameters& p, double t);

/// The MP pulse sampled at dt over [0, duration].
Accelerogram generatePulseMotion(const PulseParameters& p, double dt, double duration);

/// The stochastic non-pulse motion sampled at dt over [0, duration].
Accelerogram generateStochasticMotion(const StochasticParameters& p, double dt);

/// A pulse on a stochastic background whose PGA is `backgroundRatio` times the pulse's PGA.
Accelerogram generatePulseOnBackground(const PulseParameters& pulse, StochasticParameters background,
                                       double backgroundRatio, double dt, double duration);

/// Standard-normal numbers from a seed (mt19937_64 + Box-Muller), identical on every platform with IEEE doubles and the same libm.
std::vector<double> gaussianWhiteNoise(std::size_t n, std::uint64_t seed);

} // namespace periSlide
