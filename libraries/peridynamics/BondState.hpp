#pragma once
// The per-bond state shared by the peridynamic models (BondAssociatedModel, ClassicCorrespondenceModel).

#include "constitutive/InternalVariables.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace periSlide {

/// Room past the last bond in every row of the state (stride >= nBonds + bondRowPadding), so that
/// the fast kernel's stress batches (kernels/PlaneStrainStressUpdate.hpp, StressUpdate3D.hpp) load
/// and store whole batches of lanes.
constexpr int bondRowPadding = 16;

/// The per-bond state: Cauchy stress (plane strain keeps zz), the model's internal variables, the
/// deformation gradient of the last step and the intact flag. Stress, F and the internal variables
/// are stored component by component (structure of arrays, `stride` >= nBonds + lanes apart) so
/// that the bonds of one particle, which are contiguous, load and store as vectors in the time loop.
template <int Dim> struct BondState {
    std::vector<double> stress;        // stress[k * stride + b], k: xx xy xz yy yz zz
    std::vector<double> F;             // F[(i * Dim + j) * stride + b]
    std::vector<double> internal;      // internal[k * stride + b], k < nInternal
    std::vector<std::uint8_t> intact;  // 1 intact, 0 broken
    int nInternal = 0;
    std::size_t nBonds = 0, stride = 0;

    InternalVariables internalVariables(std::size_t b) { return {internal.data() + b, stride}; }
    double internalVariable(std::size_t b, int k) const { return internal[static_cast<std::size_t>(k) * stride + b]; }
    /// The internal variables bond by bond (nInternal per bond, nBonds of them): the restart files'
    /// order, which does not depend on the padding.
    std::vector<double> internalByBond() const
    {
        std::vector<double> out(static_cast<std::size_t>(nInternal) * nBonds);
        for (std::size_t b = 0; b < nBonds; ++b)
            for (int k = 0; k < nInternal; ++k) out[b * nInternal + k] = internalVariable(b, k);
        return out;
    }
    /// Sets them from that order (byBond.size() == nInternal * nBonds).
    void setInternalByBond(const std::vector<double>& byBond)
    {
        for (std::size_t b = 0; b < nBonds; ++b)
            for (int k = 0; k < nInternal; ++k) internal[static_cast<std::size_t>(k) * stride + b] = byBond[b * nInternal + k];
    }

    Eigen::Matrix3d stressTensor(std::size_t b) const
    {
        const double* s = stress.data() + b;
        Eigen::Matrix3d m;
        m << s[0], s[stride], s[2 * stride], s[stride], s[3 * stride], s[4 * stride], s[2 * stride], s[4 * stride], s[5 * stride];
        return m;
    }
    void setStress(std::size_t b, const Eigen::Matrix3d& m)
    {
        double* s = stress.data() + b;
        s[0] = m(0, 0);
        s[stride] = 0.5 * (m(0, 1) + m(1, 0));
        s[2 * stride] = 0.5 * (m(0, 2) + m(2, 0));
        s[3 * stride] = m(1, 1);
        s[4 * stride] = 0.5 * (m(1, 2) + m(2, 1));
        s[5 * stride] = m(2, 2);
    }
    Eigen::Matrix<double, Dim, Dim> deformationGradient(std::size_t b) const
    {
        Eigen::Matrix<double, Dim, Dim> m;
        for (int i = 0; i < Dim; ++i)
            for (int j = 0; j < Dim; ++j) m(i, j) = F[(i * Dim + j) * stride + b];
        return m;
    }
    void setDeformationGradient(std::size_t b, const Eigen::Matrix<double, Dim, Dim>& m)
    {
        for (int i = 0; i < Dim; ++i)
            for (int j = 0; j < Dim; ++j) F[(i * Dim + j) * stride + b] = m(i, j);
    }
};

/// Below this many particles the time loop runs on one thread: the fork/join cost of OpenMP would
/// exceed the work (results are the same either way).
constexpr std::int64_t parallelThreshold = 1000;

} // namespace periSlide
