#pragma once
// A random field as a user describes it in a dictionary (system/setCohesionFieldDict):
//
//   distribution  logNormal;      // normal | logNormal
//   mean          5000;           // in the field's units (Pa for cohesion)
//   CoV           0.2;
//   truncation    { lower 100; }  // optional
//   correlation   { model squaredExponential; scales (20 4); }
//   generator     MLE;            // MLE | cholesky | KarhunenLoeve | spectral
//   MLECoeffs     { nodesPerScale 4; }   // optional <generator>Coeffs
//
// realise(seed, i) gives realisation i at the points: the Gaussian generator followed by the
// marginal transform. The generator's set-up is done once, so a Monte Carlo loop only pays the
// per-realisation cost.

#include "randomFields/GaussianFieldGenerator.hpp"
#include "randomFields/Marginal.hpp"

#include <cstdint>
#include <memory>
#include <ostream>
#include <span>
#include <vector>

namespace periSlide {

class RandomField {
public:
    RandomField(const Dictionary& dict, const PointSet& points, std::ostream& log);
    RandomField(std::shared_ptr<const CorrelationModel> model, std::unique_ptr<GaussianFieldGenerator> generator,
                Marginal marginal);

    std::vector<double> realise(const RandomStream& random) const;
    /// The underlying standard Gaussian field (before the marginal transform).
    std::vector<double> standardGaussian(const RandomStream& random) const { return generator_->generate(random); }

    const CorrelationModel& model() const { return *model_; }
    const GaussianFieldGenerator& generator() const { return *generator_; }
    const Marginal& marginal() const { return marginal_; }

private:
    std::shared_ptr<const CorrelationModel> model_;
    std::unique_ptr<GaussianFieldGenerator> generator_;
    Marginal marginal_;
};

/// Two standard Gaussian fields with the same autocorrelation and a point-wise cross-correlation r:
/// G1 = Z1, G2 = r Z1 + sqrt(1 - r^2) Z2, with Z1, Z2 independent realisations (field streams 0 and
/// 1 of the same seed and realisation). Used for cross-correlated c and phi.
std::pair<std::vector<double>, std::vector<double>> crossCorrelatedPair(const GaussianFieldGenerator& g,
                                                                        const RandomStream& random, double r);


/// Sample statistics of the values of a field over its points (unweighted).
struct FieldStatistics {
    std::size_t n = 0;
    double mean = 0, sd = 0, cov = 0, min = 0, max = 0;
};
FieldStatistics fieldStatistics(std::span<const double> values);

} // namespace periSlide
