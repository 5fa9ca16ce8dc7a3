#include "randomFields/MLEGenerator.hpp"
#include "randomFields/Parallel.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace periSlide {

MLEGenerator::MLEGenerator(const Dictionary& coeffs, std::shared_ptr<const CorrelationModel> model,
                           const PointSet& points, std::ostream& log)
    : GaussianFieldGenerator(std::move(model), points), dim_(points.nDim), nCorners_(1 << points.nDim)
{
    const double nodesPerScale = coeffs.getOrDefault<double>("nodesPerScale", 8.0, Range::positive());
    const auto maxDenseNodes = coeffs.getOrDefault<std::int64_t>("maxDenseNodes", 8000, Range::atLeast(1));
    const std::string method =
        coeffs.getWordOrDefault("nodalMethod", "auto", {"auto", "kronecker", "dense", "circulant"});
    if (points.size() == 0 && !points.domain) throw Error("MLE: no points");

    // The grid: bounding box (of the whole model where given), spacing from the scales of
    // fluctuation (see the header).
    const auto [lo, hi] = points.boundingBox();
    for (const auto& p : points.positions)
        if ((p.array() < lo.array() - 1e-9 * (1 + lo.array().abs())).any() ||
            (p.array() > hi.array() + 1e-9 * (1 + hi.array().abs())).any())
            throw Error("MLE: a point lies outside the domain given for the grid");
    const Anisotropy& a = model_->anisotropy();
    origin_ = lo;
    h_ = Vector3::Ones();
    for (int d = 0; d < dim_; ++d) {
        // Nodes at whole multiples of h from the coordinates' origin, the fewest that cover the
        // box: a box that moves or grows within the same elements keeps the same grid, the same
        // nodal covariance bit for bit, and so the same realisation (the 1e-6 keeps a face that
        // lies on a node, as the slope's faces do, from gaining an element by round-off).
        h_[d] = (a.rotated() ? a.scales.head(dim_).minCoeff() : a.scales[d]) / nodesPerScale;
        const double first = std::floor(lo[d] / h_[d] + 1e-6);
        const double last = std::max(first + 1, std::ceil(hi[d] / h_[d] - 1e-6));
        if (last - first > 1e8) throw Error("MLE: more than 10^8 grid elements along one axis");
        origin_[d] = first * h_[d];
        nodes_[d] = static_cast<int>(last - first) + 1;
    }
    log << "MLE: grid of " << nodes_[0] << " x " << nodes_[1];
    if (dim_ == 3) log << " x " << nodes_[2];
    log << " nodes, spacing (" << h_[0] << " " << h_[1];
    if (dim_ == 3) log << " " << h_[2];
    log << ") m (nodesPerScale " << nodesPerScale << ")" << std::endl;

    // Nodal sampler (step 1).
    if (method == "kronecker" && !model_->separable())
        throw InputError(coeffs.entry("nodalMethod").where,
                         "nodalMethod kronecker needs a separable model (squaredExponential, not rotated)");
    nodalMethod_ = method != "auto"                                                  ? method
                   : model_->separable()                                             ? "kronecker"
                   : static_cast<std::int64_t>(nNodes()) <= maxDenseNodes ? "dense"
                                                                                     : "circulant";
    kronecker_ = nodalMethod_ == "kronecker";
    if (nodalMethod_ == "circulant") {
        circulant_ = std::make_unique<CirculantEmbedding>(*model_, dim_, nodes_, h_, log);
    } else if (kronecker_) {
        for (int d = 0; d < 3; ++d) {
            const int n = nodes_[d];
            Eigen::MatrixXd c(n, n);
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j)
                    c(i, j) = d < dim_ ? model_->separableFactor((i - j) * h_[d] / a.scales[d]) : 1.0;
            // C = V diag(lambda) V^T; F = V diag(sqrt(max(lambda, 0))) gives F F^T = C to round-off
            // without any nugget (the tiny negative eigenvalues of a numerically singular
            // squared-exponential matrix are round-off and are clipped).
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c);
            axisFactor_[d] = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
        }
        log << "MLE: separable correlation, nodal field from the Kronecker product of 1D factors" << std::endl;
    } else {
        if (static_cast<std::int64_t>(nNodes()) > maxDenseNodes)
            throw Error("MLE: " + std::to_string(nNodes()) + " nodes is more than maxDenseNodes " +
                        std::to_string(maxDenseNodes) + " for a dense nodal factor; use MLECoeffs.nodalMethod "
                        "circulant (or auto), or raise maxDenseNodes");
        std::vector<Vector3> x(nNodes());
        for (std::size_t k = 0; k < x.size(); ++k) x[k] = nodePosition(k);
        denseFactor_ = correlationMatrix(*model_, x);
        const double eps = choleskyWithNugget(denseFactor_, 0.0, "MLE");
        log << "MLE: nodal correlation matrix factorised (nugget " << eps << ")" << std::endl;
    }

    // Corner correlations, the same in every element of the uniform grid.
    Eigen::MatrixXd cornerCorrelation(nCorners_, nCorners_);
    auto cornerOffset = [&](int c) {
        Vector3 o = Vector3::Zero();
        for (int d = 0; d < dim_; ++d) o[d] = ((c >> d) & 1) * h_[d];
        return o;
    };
    for (int i = 0; i < nCorners_; ++i)
        for (int j = 0; j < nCorners_; ++j) cornerCorrelation(i, j) = (*model_)(cornerOffset(i) - cornerOffset(j));

    // Steps 2 and 3: element, shape functions and variance correction of every point.
    const std::size_t n = points.size();
    cornerNode_.resize(n * nCorners_);
    weight_.resize(n * nCorners_);
    interpolationVariance_.resize(n);
#pragma omp parallel for schedule(static) if (n > minimumParallelWork())
    for (std::size_t p = 0; p < n; ++p) {
        std::array<int, 3> cell{0, 0, 0};
        std::array<double, 3> xi{0, 0, 0};
        for (int d = 0; d < dim_; ++d) {
            const double s = (points.positions[p][d] - origin_[d]) / h_[d];
            cell[d] = std::clamp(static_cast<int>(std::floor(s)), 0, nodes_[d] - 2 >= 0 ? nodes_[d] - 2 : 0);
            xi[d] = std::clamp(s - cell[d], 0.0, 1.0);
        }
        double shape[8] = {};
        for (int c = 0; c < nCorners_; ++c) {
            double nc = 1;
            std::array<int, 3> node = cell;
            for (int d = 0; d < dim_; ++d) {
                const int bit = (c >> d) & 1;
                nc *= bit ? xi[d] : 1 - xi[d];
                node[d] += bit;
            }
            shape[c] = nc;
            cornerNode_[p * nCorners_ + c] = node[0] + nodes_[0] * (node[1] + nodes_[1] * node[2]);
        }
        double v = 0;
        for (int i = 0; i < nCorners_; ++i)
            for (int j = 0; j < nCorners_; ++j) v += shape[i] * shape[j] * cornerCorrelation(i, j);
        interpolationVariance_[p] = v;
        const double scale = 1.0 / std::sqrt(v);
        for (int c = 0; c < nCorners_; ++c) weight_[p * nCorners_ + c] = shape[c] * scale;
    }
}

Vector3 MLEGenerator::nodePosition(std::size_t node) const
{
    const std::size_t ix = node % nodes_[0], iy = (node / nodes_[0]) % nodes_[1], iz = node / (nodes_[0] * nodes_[1]);
    Vector3 x = origin_;
    x[0] += ix * h_[0];
    x[1] += iy * h_[1];
    if (dim_ == 3) x[2] += iz * h_[2];
    return x;
}

std::vector<double> MLEGenerator::nodalField(const RandomStream& random) const
{
    if (circulant_) return circulant_->sample(random, randomStreams::gaussian);
    const std::size_t m = nNodes();
    std::vector<double> z(m), g(m);
#pragma omp parallel for schedule(static) if (m > minimumParallelWork())
    for (std::size_t k = 0; k < m; ++k) z[k] = random.normal(randomStreams::gaussian, k);
    if (!kronecker_) {
        lowerTriangularProduct(denseFactor_, z, g);
        return g;
    }
    // (F_z (x) F_y (x) F_x) z: apply each 1D factor along its axis, line by line (x fastest).
    const std::array<std::size_t, 3> stride{1, static_cast<std::size_t>(nodes_[0]),
                                            static_cast<std::size_t>(nodes_[0]) * nodes_[1]};
    for (int d = 0; d < dim_; ++d) {
        const std::size_t len = nodes_[d];
        const std::size_t nLines = m / len;
        const Eigen::MatrixXd& f = axisFactor_[d];
#pragma omp parallel for schedule(static) if (m * len > minimumParallelWork())
        for (std::size_t line = 0; line < nLines; ++line) {
            // The line's first node: split `line` into the indices of the other axes.
            const std::size_t below = line % stride[d], above = line / stride[d];
            const std::size_t first = below + above * stride[d] * len;
            std::vector<double> in(len);
            for (std::size_t i = 0; i < len; ++i) in[i] = z[first + i * stride[d]];
            for (std::size_t i = 0; i < len; ++i) {
                double s = 0;
                for (std::size_t j = 0; j < len; ++j) s += f(i, j) * in[j];
                g[first + i * stride[d]] = s;
            }
        }
        std::swap(z, g);
    }
    return z;
}

void MLEGenerator::generate(const RandomStream& random, std::span<double> out) const
{
    const std::vector<double> g = nodalField(random);
    const std::size_t n = size();
#pragma omp parallel for schedule(static) if (n > minimumParallelWork())
    for (std::size_t p = 0; p < n; ++p) {
        double s = 0;
        for (int c = 0; c < nCorners_; ++c) s += weight_[p * nCorners_ + c] * g[cornerNode_[p * nCorners_ + c]];
        out[p] = s;
    }
}

double MLEGenerator::covariance(std::size_t i, std::size_t j) const
{
    double s = 0;
    for (int a = 0; a < nCorners_; ++a)
        for (int b = 0; b < nCorners_; ++b)
            s += weight_[i * nCorners_ + a] * weight_[j * nCorners_ + b] *
                 (*model_)(nodePosition(cornerNode_[i * nCorners_ + a]) - nodePosition(cornerNode_[j * nCorners_ + b]));
    return s;
}

namespace {
const GaussianFieldGenerator::Registration registration(
    "MLE", [](const Dictionary& c, std::shared_ptr<const CorrelationModel> m, const PointSet& p, std::ostream& log) {
        return std::make_unique<MLEGenerator>(c, std::move(m), p, log);
    });
} // namespace

} // namespace periSlide
