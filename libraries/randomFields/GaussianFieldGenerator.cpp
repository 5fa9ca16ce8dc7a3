#include "randomFields/GaussianFieldGenerator.hpp"

#include "core/Registry.hpp"
#include "randomFields/Parallel.hpp"

#include "core/Error.hpp"

#include <Eigen/Cholesky>

#include <algorithm>

namespace periSlide {

std::pair<Vector3, Vector3> PointSet::boundingBox() const
{
    if (domain) return *domain;
    if (positions.empty()) return {Vector3::Zero(), Vector3::Zero()};
    Vector3 lo = positions[0], hi = lo;
    for (const auto& p : positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return {lo, hi};
}

GaussianFieldGenerator::GaussianFieldGenerator(std::shared_ptr<const CorrelationModel> model, const PointSet& points)
    : model_(std::move(model)), nPoints_(points.size())
{
    if (points.nDim != model_->nDim())
        throw Error("random field: the points are " + std::to_string(points.nDim) + "D but the correlation model is " +
                    std::to_string(model_->nDim()) + "D");
}

std::vector<double> GaussianFieldGenerator::generate(const RandomStream& random) const
{
    std::vector<double> out(nPoints_);
    generate(random, out);
    return out;
}

namespace {
using Generators = Registry<GaussianFieldGenerator, const Dictionary&, std::shared_ptr<const CorrelationModel>,
                            const PointSet&, std::ostream&>;
} // namespace

GaussianFieldGenerator::Registration::Registration(const std::string& name, Factory f) { Generators::add(name, "", std::move(f)); }

std::vector<std::string> GaussianFieldGenerator::names() { return Generators::names(); }

std::unique_ptr<GaussianFieldGenerator> GaussianFieldGenerator::New(const std::string& name, const Dictionary& coeffs,
                                                                    std::shared_ptr<const CorrelationModel> model,
                                                                    const PointSet& points, std::ostream& log)
{
    return Generators::create(name, coeffs.where(), "random field generator", coeffs, std::move(model), points, log);
}

Eigen::MatrixXd correlationMatrix(const CorrelationModel& model, const std::vector<Vector3>& x)
{
    const auto n = static_cast<Eigen::Index>(x.size());
    Eigen::MatrixXd c(n, n);
#pragma omp parallel for schedule(dynamic, 16) if (n * n > minimumParallelWork())
    for (Eigen::Index j = 0; j < n; ++j)
        for (Eigen::Index i = j; i < n; ++i) c(i, j) = model(x[i] - x[j]);
    c.triangularView<Eigen::StrictlyUpper>() = c.transpose();
    return c;
}

double choleskyWithNugget(Eigen::MatrixXd& matrix, double nugget, const std::string& who)
{
    // Eigen's in-place LLT reads and writes only the lower triangle: the strict upper triangle
    // keeps the matrix, from which a failed attempt is restored (no second n x n copy, which
    // matters at 20,000 points: 3.2 GB each).
    const Eigen::VectorXd diagonal = matrix.diagonal();
    for (;;) {
        matrix.diagonal() = diagonal.array() + nugget;
        Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(matrix);
        if (llt.info() == Eigen::Success) return nugget;
        matrix.triangularView<Eigen::StrictlyLower>() = matrix.transpose();
        nugget = nugget == 0 ? 1e-12 : nugget * 10;
        if (nugget > 1.0000001e-6)
            throw Error(who + ": the correlation matrix is not positive definite even with a nugget of 1e-6 "
                              "(coincident points?)");
    }
}

void lowerTriangularProduct(const Eigen::MatrixXd& lower, std::span<const double> z, std::span<double> y)
{
    const Eigen::Index n = lower.rows();
    constexpr Eigen::Index block = 64;
    const Eigen::Index nBlocks = (n + block - 1) / block;
    // Column-oriented (contiguous in Eigen's column-major storage) within a block of rows: each
    // y_i still accumulates L_ij z_j in the order j = 0, 1, ..., i whatever the blocks.
#pragma omp parallel for schedule(dynamic, 1) if (n * n > minimumParallelWork())
    for (Eigen::Index b = 0; b < nBlocks; ++b) {
        const Eigen::Index r0 = b * block, r1 = std::min(n, r0 + block);
        double acc[block] = {};
        for (Eigen::Index j = 0; j < r1; ++j) {
            const double zj = z[j];
            const double* col = lower.data() + j * n;
            for (Eigen::Index i = std::max(r0, j); i < r1; ++i) acc[i - r0] += col[i] * zj;
        }
        for (Eigen::Index i = r0; i < r1; ++i) y[i] = acc[i - r0];
    }
}

} // namespace periSlide
