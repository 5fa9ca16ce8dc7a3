// Ground-motion source `harmonic`: a(t) = A sin(2 pi f t) over a whole number of cycles (the base
// velocity A/(2 pi f) (1 - cos 2 pi f t) is back to zero at the end). For checks against closed
// forms (a rigid block's sliding, a column's resonance) and as the smallest example of a source.
//     motion harmonic;
//     harmonic { amplitude 0.1; frequency 2; cycles 4; deltaT 0.005; }   // amplitude in g

#include "core/Dictionary.hpp"
#include "groundMotion/GroundMotionSource.hpp"

#include <cmath>
#include <memory>
#include <numbers>

namespace periSlide {

namespace {
class HarmonicMotionSource final : public GroundMotionSource {
public:
    explicit HarmonicMotionSource(const Dictionary& d) : dict_(d) {}
    LoadedMotion load(std::optional<std::uint64_t>) const override
    {
        const Dictionary& d = dict_;
        const double amplitude = d.get<double>("amplitude");
        if (!(amplitude > 0)) throw InputError(d.entry("amplitude").where, "amplitude (g) must be positive");
        const double dt = d.getOrDefault<double>("deltaT", 0.005);
        if (!(dt > 0)) throw InputError(d.entry("deltaT").where, "deltaT (s) must be positive");
        const double f = d.get<double>("frequency");
        if (!(f > 0 && f < 0.5 / dt))
            throw InputError(d.entry("frequency").where, "frequency must be in (0, " + formatNumber(0.5 / dt) +
                                                             ") Hz (the Nyquist frequency of deltaT)");
        const int cycles = d.getOrDefault<int>("cycles", 1);
        if (cycles < 1) throw InputError(d.entry("cycles").where, "cycles must be a whole number >= 1");
        const double duration = cycles / f;
        const auto n = static_cast<std::size_t>(std::llround(duration / dt)) + 1;
        LoadedMotion m;
        m.acceleration.dt = dt;
        m.acceleration.values.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            m.acceleration.values[i] = amplitude * standardGravity * std::sin(2 * std::numbers::pi * f * static_cast<double>(i) * dt);
        m.record.format = "synthetic";
        m.record.units = "m/s^2";
        m.record.dt = dt;
        m.name = "harmonic";
        m.description = "harmonic motion " + formatNumber(amplitude) + " g sin(2 pi " + formatNumber(f) + " Hz t), " +
                        std::to_string(cycles) + " cycles, dt " + formatNumber(dt) + " s";
        m.record.event = m.description;
        return m;
    }

private:
    const Dictionary& dict_;
};
const bool registered = GroundMotionSourceRegistry::add(
    "harmonic", "A sin(2 pi f t) over whole cycles (amplitude in g)",
    [](const Dictionary& d, const std::filesystem::path&) { return std::make_unique<HarmonicMotionSource>(d); });
} // namespace

} // namespace periSlide
