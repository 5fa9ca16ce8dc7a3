// Exact generation: G = L z with L L^T = C + eps I the Cholesky factor of the correlation matrix of
// all points and z standard normal. Cost O(n^3/3) once and O(n^2) per realisation, memory 8 n^2
// bytes (3.2 GB at 20,000 points), so it is the reference for checking the other methods.
//
// Nugget: the squared-exponential matrix of closely spaced points is positive definite in exact
// arithmetic but numerically singular (its eigenvalues decay faster than exponentially), so the
// factorisation is tried with eps = `nugget` (default 0) and, while it fails, with
// eps = 1e-12, 1e-11, ... up to 1e-6 (an error beyond). The field's variance is then 1 + eps and
// every correlation is scaled by 1/(1 + eps): a relative error below 1e-6, printed.
//
// choleskyCoeffs { maxPoints 20000; nugget 0; }

#include "randomFields/Parallel.hpp"
#include "randomFields/GaussianFieldGenerator.hpp"

#include <cmath>

namespace periSlide {
namespace {

class CholeskyGenerator final : public GaussianFieldGenerator {
public:
    CholeskyGenerator(const Dictionary& coeffs, std::shared_ptr<const CorrelationModel> model, const PointSet& points,
                      std::ostream& log)
        : GaussianFieldGenerator(std::move(model), points)
    {
        const auto maxPoints = coeffs.getOrDefault<std::int64_t>("maxPoints", 20000, Range::atLeast(1));
        double nugget = coeffs.getOrDefault<double>("nugget", 0.0, Range::nonNegative());
        if (static_cast<std::int64_t>(points.size()) > maxPoints)
            throw Error("cholesky: " + std::to_string(points.size()) + " points is more than maxPoints " +
                        std::to_string(maxPoints) +
                        " (memory 8 n^2 bytes, time n^3/3); use generator MLE or spectral, or raise "
                        "choleskyCoeffs.maxPoints");
        log << "cholesky: correlation matrix of " << points.size() << " points" << std::endl;
        lower_ = correlationMatrix(*model_, points.positions);
        nugget_ = choleskyWithNugget(lower_, nugget, "cholesky");
        log << "cholesky: factorised, nugget " << nugget_ << " (variance 1 + nugget)" << std::endl;
    }

    std::string name() const override { return "cholesky"; }
    double nugget() const { return nugget_; }

    void generate(const RandomStream& random, std::span<double> out) const override
    {
        const std::size_t n = size();
        std::vector<double> z(n);
#pragma omp parallel for schedule(static) if (n > minimumParallelWork())
        for (std::size_t i = 0; i < n; ++i) z[i] = random.normal(randomStreams::gaussian, i);
        lowerTriangularProduct(lower_, z, out);
    }

private:
    Eigen::MatrixXd lower_;
    double nugget_ = 0;
};

const GaussianFieldGenerator::Registration registration(
    "cholesky", [](const Dictionary& c, std::shared_ptr<const CorrelationModel> m, const PointSet& p, std::ostream& log) {
        return std::make_unique<CholeskyGenerator>(c, std::move(m), p, log);
    });

} // namespace
} // namespace periSlide
