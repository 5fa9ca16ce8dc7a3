#pragma once
// The Daubechies wavelet with 4 vanishing moments ("db4" in MATLAB, the mother wavelet of
// Baker 2007), tabulated by the cascade algorithm from GSL's filter coefficients
// (gsl_wavelet_daubechies with 8 coefficients: GSL counts coefficients, MATLAB vanishing moments;
// GSL's "daubechies 4" has 4 coefficients and is db2). Support [0, 7], unit L2 norm.

#include <vector>

namespace periSlide {

class DaubechiesWavelet {
public:
    /// `vanishingMoments` 2..10 (db2..db10); `levels` of the cascade (the grid step is 2^-levels).
    explicit DaubechiesWavelet(int vanishingMoments = 4, int levels = 10);

    /// psi(x), linearly interpolated in the table; 0 outside the support.
    double operator()(double x) const;
    double supportLength() const { return support_; }
    /// The centre frequency (cycles per unit x) as MATLAB's centfrq defines it and Baker (2007)
    /// used it for Tp: the largest DFT amplitude of psi taken over its support alone, i.e. on the
    /// frequency grid k / support (5/7 = 0.714 for db4), so that psi((t-b)/a) has pseudo-period
    /// a / centreFrequency. (The continuous |Psi(f)| of db4 peaks 2.4 % lower, at 0.697; the
    /// MATLAB convention is kept so that Tp compares with published values.)
    double centreFrequency() const { return centreFrequency_; }
    /// The frequency where the continuous |Psi(f)| peaks (for reference).
    const std::vector<double>& table() const { return psi_; }
    double step() const { return step_; }

private:
    std::vector<double> psi_;
    double step_ = 0, support_ = 0, centreFrequency_ = 0;
};

} // namespace periSlide
