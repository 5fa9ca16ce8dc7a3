#pragma once
// Modified linear estimation (MLE), Liu, Lee, Quek and Beer (2014), the generator of the method
// paper (section 2.8):
//  1. a structured grid of nodes covers the points' domain (setCohesionField: the box their cells
//     fill, the same at every dx where the lattice fits the slope), else their bounding box; the
//     standard Gaussian field is generated EXACTLY at the nodes (nodal covariance C_ab = rho(x_a - x_b));
//  2. the value at a point is interpolated from the nodes of its element with the bilinear (Q4)
//     or trilinear (H8) shape functions N_a:  G~(x) = sum_a N_a(x) G_a;
//  3. "modified": linear interpolation lowers the variance between nodes to
//     V(x) = sum_ab N_a N_b C_ab < 1, so G(x) = G~(x) / sqrt(V(x)) has unit variance at every point.
// The covariance of the result is sum_ab N_a(x) N_b(y) C_ab / sqrt(V(x) V(y)), known exactly
// (covariance()), which is how its accuracy against the target rho is measured.
//
// Node spacing rule: h_i = Theta_i / nodesPerScale along each axis (default nodesPerScale 8, i.e.
// h = Theta/8; rotated anisotropy: h = min(Theta)/nodesPerScale on every axis), the nodes at whole
// multiples of h, as few as cover the box: a field over [0, 60] x [0, 10] m is one realisation
// whatever the particles inside, so the slope's particles at any dx sample it. The error of the
// covariance falls as h^2 (interpolation of a smooth field). Measured exactly (covariance(), no sampling) on the
// seismic-slope particles (dx 0.5 m) with the paper's squared exponential, Theta = (20, 4) m,
// tests/randomFields/MLEAccuracyTest.cpp:
//   nodesPerScale  2: ||C_MLE - C||_F / ||C||_F = 0.29,  max |C_MLE - C| = 0.26
//   nodesPerScale  4:                             0.077,                    0.071
//   nodesPerScale  8:                             0.013,                    0.017
// hence the default 8 (documented bound: max error < 0.025, Frobenius < 2%); the grid stays tiny
// (525 nodes for the slope) and the cost is dominated by the interpolation to the points.
// The non-smooth Markov models converge only about as h: the exponential model (dx 1 m slope)
// has max error 0.37 / 0.20 / 0.11 at nodesPerScale 2 / 4 / 8, so for them use a finer grid
// (nodesPerScale 16 or more) or the exact cholesky / spectral generators.
//
// Nodal generation: a separable model (squared exponential, unrotated) on the tensor grid has the
// Kronecker covariance C = C_z (x) C_y (x) C_x, sampled exactly with the three 1D factors in
// O(n_nodes (n_x + n_y + n_z)): millions of nodes in seconds. Otherwise the dense Cholesky factor
// of C (up to maxDenseNodes nodes, default 8000).
//
// MLECoeffs { nodesPerScale 8; maxDenseNodes 8000; }

#include "randomFields/CirculantEmbedding.hpp"
#include "randomFields/GaussianFieldGenerator.hpp"

#include <array>

namespace periSlide {

class MLEGenerator final : public GaussianFieldGenerator {
public:
    MLEGenerator(const Dictionary& coeffs, std::shared_ptr<const CorrelationModel> model, const PointSet& points,
                 std::ostream& log);

    std::string name() const override { return "MLE"; }
    using GaussianFieldGenerator::generate;
    void generate(const RandomStream& random, std::span<double> out) const override;

    /// Exact covariance of the generated field between points i and j (unit on the diagonal).
    double covariance(std::size_t i, std::size_t j) const;
    /// Variance of the uncorrected interpolation at point i, V(x_i) (<= 1).
    double interpolationVariance(std::size_t i) const { return interpolationVariance_[i]; }

    std::array<int, 3> nodesPerAxis() const { return nodes_; }
    std::size_t nNodes() const { return static_cast<std::size_t>(nodes_[0]) * nodes_[1] * nodes_[2]; }
    const Vector3& spacing() const { return h_; }
    Vector3 nodePosition(std::size_t node) const;
    bool usesKroneckerProduct() const { return kronecker_; }
    /// "kronecker", "dense" or "circulant".
    const std::string& nodalMethod() const { return nodalMethod_; }
    /// The values at the nodes for a realisation (step 1).
    std::vector<double> nodalField(const RandomStream& random) const;

private:
    int dim_;
    int nCorners_;
    Vector3 origin_, h_;
    std::array<int, 3> nodes_{1, 1, 1};
    std::vector<std::int32_t> cornerNode_;   // nPoints x nCorners
    std::vector<double> weight_;             // nPoints x nCorners: N_a / sqrt(V)
    std::vector<double> interpolationVariance_;
    bool kronecker_ = false;
    std::string nodalMethod_;
    std::unique_ptr<CirculantEmbedding> circulant_;
    std::array<Eigen::MatrixXd, 3> axisFactor_; // F_i F_i^T = C_i (1D correlation along axis i)
    Eigen::MatrixXd denseFactor_;               // lower Cholesky factor of the nodal correlation
};

} // namespace periSlide
