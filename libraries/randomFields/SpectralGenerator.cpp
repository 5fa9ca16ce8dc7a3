// Randomisation (spectral representation) method, Shinozuka; Mantoglou and Wilson; Kramer et al.:
//   G(x) = sqrt(1/M) sum_{m < M} [ a_m cos(k_m . x) + b_m sin(k_m . x) ],
// with a_m, b_m standard normal and the wave vectors k_m drawn from the normalised spectral
// density of the correlation model (CorrelationModel::sampleScaledWaveVector), all new in every
// realisation. Properties:
//   - given the k_m the field is Gaussian with variance exactly 1 at every point, for any M;
//   - its covariance averaged over realisations is exactly rho (E[cos(k . tau)] = rho(tau), by
//     Bochner's theorem); one realisation has covariance (1/M) sum cos(k_m . tau), whose scatter
//     about rho is at most 1/sqrt(2M) (std), the price of a gridless method;
//   - cost O(n M) per realisation, memory O(n): millions of points in 3D. Gridless, any point set.
//
// spectralCoeffs { modes 500; }

#include "randomFields/Parallel.hpp"
#include "randomFields/GaussianFieldGenerator.hpp"

#include <cmath>

namespace periSlide {
namespace {

class SpectralGenerator final : public GaussianFieldGenerator {
public:
    SpectralGenerator(const Dictionary& coeffs, std::shared_ptr<const CorrelationModel> model, const PointSet& points,
                      std::ostream& log)
        : GaussianFieldGenerator(std::move(model), points), positions_(points.positions)
    {
        modes_ = coeffs.getOrDefault<std::int64_t>("modes", 500, Range::inRange(1, 1000000));
        log << "spectral: randomisation method with " << modes_ << " random wave vectors per realisation" << std::endl;
    }

    std::string name() const override { return "spectral"; }

    void generate(const RandomStream& random, std::span<double> out) const override
    {
        const auto m = static_cast<std::size_t>(modes_);
        std::vector<Vector3> k(m);
        std::vector<double> a(m), b(m);
#pragma omp parallel for schedule(static) if (m > minimumParallelWork())
        for (std::size_t j = 0; j < m; ++j) {
            // Mode j owns sub-stream j: its draws do not depend on the other modes or threads.
            SequentialRandom r(random, randomStreams::spectral, static_cast<std::uint32_t>(j));
            k[j] = model_->fromScaledWaveVector(model_->sampleScaledWaveVector(r));
            a[j] = r.normal();
            b[j] = r.normal();
        }
        const double scale = 1.0 / std::sqrt(static_cast<double>(m));
        const std::size_t n = size();
#pragma omp parallel for schedule(static) if (n * m > minimumParallelWork())
        for (std::size_t p = 0; p < n; ++p) {
            const Vector3& x = positions_[p];
            double s = 0;
            for (std::size_t j = 0; j < m; ++j) {
                const double phase = k[j].dot(x);
                s += a[j] * std::cos(phase) + b[j] * std::sin(phase);
            }
            out[p] = s * scale;
        }
    }

private:
    std::vector<Vector3> positions_;
    std::int64_t modes_;
};

const GaussianFieldGenerator::Registration registration(
    "spectral", [](const Dictionary& c, std::shared_ptr<const CorrelationModel> m, const PointSet& p, std::ostream& log) {
        return std::make_unique<SpectralGenerator>(c, std::move(m), p, log);
    });

} // namespace
} // namespace periSlide
