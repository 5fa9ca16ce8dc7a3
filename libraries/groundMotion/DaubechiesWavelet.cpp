#include "groundMotion/DaubechiesWavelet.hpp"

#include "core/Error.hpp"

#include <gsl/gsl_wavelet.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace periSlide {

namespace {
std::vector<double> convolve(const std::vector<double>& a, const std::vector<double>& b)
{
    std::vector<double> c(a.size() + b.size() - 1, 0.0);
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i] != 0.0)
            for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
    return c;
}
std::vector<double> upsample(const std::vector<double>& h, std::size_t factor)
{
    std::vector<double> u((h.size() - 1) * factor + 1, 0.0);
    for (std::size_t k = 0; k < h.size(); ++k) u[k * factor] = h[k];
    return u;
}
} // namespace

DaubechiesWavelet::DaubechiesWavelet(int vanishingMoments, int levels)
{
    if (vanishingMoments < 2 || vanishingMoments > 10) throw Error("Daubechies wavelet: 2..10 vanishing moments");
    if (levels < 4 || levels > 14) throw Error("Daubechies wavelet: 4..14 cascade levels");
    const std::size_t taps = 2 * static_cast<std::size_t>(vanishingMoments);
    std::unique_ptr<gsl_wavelet, decltype(&gsl_wavelet_free)> w(gsl_wavelet_alloc(gsl_wavelet_daubechies, taps),
                                                                 &gsl_wavelet_free);
    if (!w) throw Error("GSL has no Daubechies wavelet with " + std::to_string(taps) + " coefficients");
    // Reconstruction filters: scaling h (sum sqrt 2) and wavelet g.
    std::vector<double> h(w->h2, w->h2 + w->nc), g(w->g2, w->g2 + w->nc);
    // Cascade: psi(n 2^-J) ~ 2^(J/2) [G(z^(2^(J-1))) prod_{i<J-1} H(z^(2^i))]_n.
    std::vector<double> f{1.0};
    for (int i = 0; i < levels - 1; ++i) f = convolve(f, upsample(h, std::size_t{1} << i));
    f = convolve(f, upsample(g, std::size_t{1} << (levels - 1)));
    step_ = std::ldexp(1.0, -levels);
    const double s = std::pow(2.0, 0.5 * levels);
    psi_.resize(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) psi_[i] = s * f[i];
    support_ = step_ * static_cast<double>(psi_.size() - 1);
    // MATLAB centfrq convention: the DFT over the support only, frequencies k / support.
    const double fullSupport = 2.0 * vanishingMoments - 1.0; // [0, 2N-1]; the table stops one step short
    double bestAmplitude = -1;
    for (int k = 1; k <= static_cast<int>(4 * fullSupport); ++k) {
        double re = 0, im = 0;
        for (std::size_t i = 0; i < psi_.size(); ++i) {
            const double phase = 2.0 * std::numbers::pi * k * static_cast<double>(i) * step_ / fullSupport;
            re += psi_[i] * std::cos(phase);
            im -= psi_[i] * std::sin(phase);
        }
        if (std::hypot(re, im) > bestAmplitude) {
            bestAmplitude = std::hypot(re, im);
            centreFrequency_ = k / fullSupport;
        }
    }
}

double DaubechiesWavelet::operator()(double x) const
{
    if (!(x >= 0.0) || x >= support_) return 0.0;
    const double s = x / step_;
    const auto i = static_cast<std::size_t>(s);
    if (i + 1 >= psi_.size()) return psi_.back();
    const double w = s - static_cast<double>(i);
    return (1.0 - w) * psi_[i] + w * psi_[i + 1];
}

} // namespace periSlide
