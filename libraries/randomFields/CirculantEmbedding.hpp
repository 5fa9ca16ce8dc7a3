#pragma once
// Exact stationary Gaussian fields on a regular grid by circulant embedding (Dietrich and Newsam
// 1997; Wood and Chan 1994): the grid's correlation matrix is embedded in a block-circulant matrix
// on a periodic grid of M_i >= 2 (m_i - 1) nodes per axis, diagonalised by the FFT (GSL's
// mixed-radix FFT along each axis). With lambda = DFT(first row) >= 0,
//   Y = DFT(sqrt(lambda / N) (e1 + i e2)),   e1, e2 standard normal,
// has Re(Y) and Im(Y) two independent fields with exactly the grid's correlation on the first m_i
// nodes. Where an eigenvalue is negative the periodic grid is enlarged (up to 4 times); eigenvalues
// above -1e-8 max(lambda) are round-off and set to 0 (reported). Cost O(N log N) per realisation:
// the nodal step of MLE for non-separable models on grids too large for a dense factor.

#include "randomFields/CorrelationModel.hpp"
#include "randomFields/RandomStream.hpp"

#include <array>
#include <ostream>
#include <vector>

namespace periSlide {

class CirculantEmbedding {
public:
    /// Grid of nodes[i] nodes with spacing h[i] along the first nDim axes (x fastest).
    CirculantEmbedding(const CorrelationModel& model, int nDim, std::array<int, 3> nodes, const Vector3& h,
                       std::ostream& log);

    /// The field at the grid nodes (x fastest), from the normals of `stream`.
    std::vector<double> sample(const RandomStream& random, std::uint32_t stream) const;

    std::array<int, 3> embeddingSize() const { return size_; }

private:
    int dim_;
    std::array<int, 3> nodes_, size_{1, 1, 1};
    std::vector<double> sqrtLambda_; // sqrt(lambda / N) per periodic node
};

/// In-place DFT (forward, unnormalised) of interleaved complex data on a periodic grid `size`,
/// axis by axis; parallel over lines, each line transformed identically whatever the threads.
void fftGrid(std::vector<double>& data, const std::array<int, 3>& size, int nDim);

} // namespace periSlide
