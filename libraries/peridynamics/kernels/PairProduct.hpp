#pragma once
// The pair products of the fast bond-associated kernel (BondAssociatedModel): the sums over a
// family of eq. 14 (N_xi = sum_xi' W(xi, xi') Y<xi'> (x) xi') and of the variational force state
// (t<xi'> = V_A [sum_xi W(xi, xi') alpha_xi P_xi K_xi^-1] xi') for `pairLanes` bonds at a time, as
// streams of fused multiply-adds over a block of pair weights W (a particle's "pair block",
// BondAssociatedModel::buildPairBlock). The plain per-bond form of the same sums is
// reference/BondDeformationGradient.hpp and reference/ForceStates.hpp.

#include "lanes/Lanes.hpp"

#include <cstddef>
#include <cstring>

namespace periSlide::kernels {

/// Bonds in one vector of a pair product (the rows of a pair block are padded to it).
constexpr int pairLanes = lanes::width;
static_assert(pairLanes == 8, "the products below write their lanes as [8]");

/// Vectors of bonds per pass of a pair product: where the CPU has 32 vector registers (AVX-512),
/// pairGroups * Dim^2 independent accumulators (16 in 2D, 18 in 3D) keep both FMA units busy; with
/// 16 registers one vector, as more would spill.
#if defined(__AVX512F__)
template <int Dim> constexpr int pairGroups = Dim == 2 ? 4 : 2;
#else
template <int Dim> constexpr int pairGroups = 1;
#endif

// out[h][ij][c] = sum over r < nRows, in the order of r, of rhs[ij * rhsStride + r] rows[r * rowStride + h * 8 + c]
// (h < Groups, ij < Components): the product of a block of rows (pair weights, one row per family
// member, the bonds across) with Components columns. The Groups x Components accumulators are
// independent chains held in registers (16 in 2D with AVX-512), so that the FMA latency is hidden.
template <int Groups, int Components>
inline void pairProduct(const double* __restrict rows, int rowStride, const double* __restrict rhs, std::size_t rhsStride,
                        int nRows, double (*out)[Components][8])
{
    lanes::Lanes acc[Groups][Components] = {};
    for (int r = 0; r < nRows; ++r) {
        lanes::Lanes weights[Groups];
        for (int h = 0; h < Groups; ++h)
            std::memcpy(&weights[h], rows + static_cast<std::size_t>(r) * rowStride + h * 8, sizeof(lanes::Lanes));
        // Held in registers: left to itself GCC folds the loads into the FMAs, one load per FMA
        // (20 loads for 16 FMAs, more than the core's two vector loads a cycle can feed); the empty
        // asm makes each weight vector a register value, loaded once for its Components FMAs.
        // AVX-512 only: a vector of 8 doubles is one register there; narrower targets keep the
        // compiler's choice.
#if defined(__AVX512F__)
        for (int h = 0; h < Groups; ++h) __asm__("" : "+v"(weights[h]));
#endif
        for (int ij = 0; ij < Components; ++ij) {
            const double factor = rhs[ij * rhsStride + r];
            for (int h = 0; h < Groups; ++h) acc[h][ij] += factor * weights[h];
        }
    }
    for (int h = 0; h < Groups; ++h)
        for (int ij = 0; ij < Components; ++ij) std::memcpy(out[h][ij], &acc[h][ij], sizeof(lanes::Lanes));
}

// pairProduct<g, Components> for a run-time g <= Groups: the last pass of a family takes only the
// vectors its bonds reach (rows are padded to one vector, not to a whole pass).
template <int Groups, int Components>
inline void pairProductOfGroups(int g, const double* __restrict rows, int rowStride, const double* __restrict rhs,
                                std::size_t rhsStride, int nRows, double (*out)[Components][8])
{
    if constexpr (Groups > 1) {
        if (g < Groups) {
            pairProductOfGroups<Groups - 1, Components>(g, rows, rowStride, rhs, rhsStride, nRows, out);
            return;
        }
    }
    pairProduct<Groups, Components>(rows, rowStride, rhs, rhsStride, nRows, out);
}

} // namespace periSlide::kernels
