#include "randomFields/CirculantEmbedding.hpp"
#include "randomFields/Parallel.hpp"

#include "core/Error.hpp"

#include <gsl/gsl_fft_complex.h>

#include <algorithm>
#include <cmath>

namespace periSlide {

void fftGrid(std::vector<double>& data, const std::array<int, 3>& size, int nDim)
{
    const std::size_t total = static_cast<std::size_t>(size[0]) * size[1] * size[2];
    const std::array<std::size_t, 3> stride{1, static_cast<std::size_t>(size[0]),
                                            static_cast<std::size_t>(size[0]) * size[1]};
    for (int d = 0; d < nDim; ++d) {
        const std::size_t len = size[d];
        if (len < 2) continue;
        const std::size_t nLines = total / len;
#pragma omp parallel if (total > minimumParallelWork())
        {
            gsl_fft_complex_wavetable* wave = gsl_fft_complex_wavetable_alloc(len);
            gsl_fft_complex_workspace* work = gsl_fft_complex_workspace_alloc(len);
            std::vector<double> line(2 * len);
#pragma omp for schedule(static)
            for (std::size_t l = 0; l < nLines; ++l) {
                const std::size_t below = l % stride[d], above = l / stride[d];
                const std::size_t first = below + above * stride[d] * len;
                for (std::size_t i = 0; i < len; ++i) {
                    line[2 * i] = data[2 * (first + i * stride[d])];
                    line[2 * i + 1] = data[2 * (first + i * stride[d]) + 1];
                }
                gsl_fft_complex_forward(line.data(), 1, len, wave, work);
                for (std::size_t i = 0; i < len; ++i) {
                    data[2 * (first + i * stride[d])] = line[2 * i];
                    data[2 * (first + i * stride[d]) + 1] = line[2 * i + 1];
                }
            }
            gsl_fft_complex_workspace_free(work);
            gsl_fft_complex_wavetable_free(wave);
        }
    }
}

CirculantEmbedding::CirculantEmbedding(const CorrelationModel& model, int nDim, std::array<int, 3> nodes,
                                       const Vector3& h, std::ostream& log)
    : dim_(nDim), nodes_(nodes)
{
    std::array<int, 3> extra{0, 0, 0};
    for (int attempt = 0; attempt < 5; ++attempt) {
        for (int d = 0; d < 3; ++d) size_[d] = d < dim_ && nodes_[d] > 1 ? 2 * (nodes_[d] - 1 + extra[d]) : 1;
        const std::size_t n = static_cast<std::size_t>(size_[0]) * size_[1] * size_[2];
        // First row of the block-circulant matrix: rho at the signed periodic lag of each node.
        std::vector<double> c(2 * n, 0.0);
#pragma omp parallel for schedule(static) if (n > minimumParallelWork())
        for (std::size_t k = 0; k < n; ++k) {
            const std::array<std::size_t, 3> idx{k % size_[0], (k / size_[0]) % size_[1], k / (size_[0] * size_[1])};
            Vector3 lag = Vector3::Zero();
            for (int d = 0; d < dim_; ++d) {
                const long j = static_cast<long>(idx[d]);
                lag[d] = h[d] * static_cast<double>(j <= size_[d] / 2 ? j : j - size_[d]);
            }
            c[2 * k] = model(lag);
        }
        fftGrid(c, size_, dim_);
        double maxLambda = 0, minLambda = 0;
        for (std::size_t k = 0; k < n; ++k) {
            maxLambda = std::max(maxLambda, c[2 * k]);
            minLambda = std::min(minLambda, c[2 * k]);
        }
        if (minLambda >= -1e-8 * maxLambda) {
            sqrtLambda_.resize(n);
            for (std::size_t k = 0; k < n; ++k) sqrtLambda_[k] = std::sqrt(std::max(0.0, c[2 * k]) / n);
            log << "circulant embedding: periodic grid " << size_[0] << " x " << size_[1];
            if (dim_ == 3) log << " x " << size_[2];
            log << ", smallest eigenvalue " << minLambda / maxLambda << " of the largest (clipped to 0)" << std::endl;
            return;
        }
        log << "circulant embedding: periodic grid " << size_[0] << " x " << size_[1] << (dim_ == 3 ? " x " : "")
            << (dim_ == 3 ? std::to_string(size_[2]) : "") << " has a negative eigenvalue (" << minLambda / maxLambda
            << " of the largest); enlarging" << std::endl;
        for (int d = 0; d < dim_; ++d) extra[d] += std::max(1, (nodes_[d] - 1) / 2);
    }
    throw Error("circulant embedding: no non-negative embedding after 4 enlargements of the periodic grid; use a "
                "dense factor (MLECoeffs.nodalMethod dense) or generator spectral");
}

std::vector<double> CirculantEmbedding::sample(const RandomStream& random, std::uint32_t stream) const
{
    const std::size_t n = sqrtLambda_.size();
    std::vector<double> y(2 * n);
#pragma omp parallel for schedule(static) if (n > minimumParallelWork())
    for (std::size_t k = 0; k < n; ++k) {
        y[2 * k] = sqrtLambda_[k] * random.normal(stream, 2 * k);
        y[2 * k + 1] = sqrtLambda_[k] * random.normal(stream, 2 * k + 1);
    }
    fftGrid(y, size_, dim_);
    std::vector<double> out(static_cast<std::size_t>(nodes_[0]) * nodes_[1] * nodes_[2]);
    for (std::size_t k = 0; k < out.size(); ++k) {
        const std::size_t ix = k % nodes_[0], iy = (k / nodes_[0]) % nodes_[1], iz = k / (nodes_[0] * nodes_[1]);
        out[k] = y[2 * (ix + size_[0] * (iy + static_cast<std::size_t>(size_[1]) * iz))];
    }
    return out;
}

} // namespace periSlide
