// Truncated Karhunen-Loeve expansion, discrete form: the eigenpairs (lambda_k, phi_k) of the
// correlation matrix C of the points (C phi_k = lambda_k phi_k, largest first), and
//   G(x_i) = sum_{k < M} sqrt(lambda_k) z_k phi_k(i),   z_k standard normal.
// M is the smallest number of modes whose eigenvalues sum to `varianceFraction` of trace(C) = n
// (or maxModes, whichever is smaller): the fraction of the variance kept, averaged over the
// points, is printed. The truncated field has variance sum_k lambda_k phi_k(i)^2 <= 1 at point i
// (not renormalised: the loss is the truncation error). Dense eigen-decomposition: O(n^3) once,
// so up to maxPoints (default 6000) points.
//
// KarhunenLoeveCoeffs { varianceFraction 0.99; maxModes 1000; maxPoints 6000; }

#include "randomFields/Parallel.hpp"
#include "randomFields/GaussianFieldGenerator.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace periSlide {
namespace {

class KarhunenLoeveGenerator final : public GaussianFieldGenerator {
public:
    KarhunenLoeveGenerator(const Dictionary& coeffs, std::shared_ptr<const CorrelationModel> model,
                           const PointSet& points, std::ostream& log)
        : GaussianFieldGenerator(std::move(model), points)
    {
        const double fraction = coeffs.getOrDefault<double>("varianceFraction", 0.99, Range::inRange(0, 1).openBelow());
        const auto maxModes = coeffs.getOrDefault<std::int64_t>("maxModes", 1000, Range::atLeast(1));
        const auto maxPoints = coeffs.getOrDefault<std::int64_t>("maxPoints", 6000, Range::atLeast(1));
        if (static_cast<std::int64_t>(points.size()) > maxPoints)
            throw Error("KarhunenLoeve: " + std::to_string(points.size()) + " points is more than maxPoints " +
                        std::to_string(maxPoints) + " (dense eigen-decomposition, O(n^3)); use MLE or spectral");
        log << "KarhunenLoeve: eigen-decomposition of the " << points.size() << " x " << points.size()
            << " correlation matrix" << std::endl;
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(correlationMatrix(*model_, points.positions));
        const Eigen::VectorXd& lambda = eig.eigenvalues(); // ascending
        const Eigen::Index n = lambda.size();
        const double trace = static_cast<double>(n);
        double kept = 0;
        Eigen::Index m = 0;
        while (m < n && m < maxModes && kept < fraction * trace) {
            kept += std::max(0.0, lambda[n - 1 - m]);
            ++m;
        }
        modes_.resize(n, m);
        for (Eigen::Index k = 0; k < m; ++k)
            modes_.col(k) = eig.eigenvectors().col(n - 1 - k) * std::sqrt(std::max(0.0, lambda[n - 1 - k]));
        varianceKept_ = kept / trace;
        log << "KarhunenLoeve: " << m << " modes keep " << 100 * varianceKept_ << "% of the variance" << std::endl;
    }

    std::string name() const override { return "KarhunenLoeve"; }

    void generate(const RandomStream& random, std::span<double> out) const override
    {
        const Eigen::Index m = modes_.cols(), n = modes_.rows();
        std::vector<double> z(m);
        for (Eigen::Index k = 0; k < m; ++k) z[k] = random.normal(randomStreams::gaussian, k);
#pragma omp parallel for schedule(static) if (static_cast<std::size_t>(n * m) > minimumParallelWork())
        for (Eigen::Index i = 0; i < n; ++i) {
            double s = 0;
            for (Eigen::Index k = 0; k < m; ++k) s += modes_(i, k) * z[k];
            out[i] = s;
        }
    }

private:
    Eigen::MatrixXd modes_; // columns sqrt(lambda_k) phi_k
    double varianceKept_ = 0;
};

const GaussianFieldGenerator::Registration registration(
    "KarhunenLoeve",
    [](const Dictionary& c, std::shared_ptr<const CorrelationModel> m, const PointSet& p, std::ostream& log) {
        return std::make_unique<KarhunenLoeveGenerator>(c, std::move(m), p, log);
    });

} // namespace
} // namespace periSlide
