#pragma once
// The stress update of the fast 2D kernel (BondAssociatedModel, variational force state): the
// Hughes-Winget update (eq. 37-46) written out for plane strain over `stressLanes` consecutive
// bonds at once, structure of arrays, so that it vectorises; the material's batched integrate()
// (eq. 43-44, ConstitutiveModel::Batch) in between; and P = sigma cof F (the in-plane block of
// J sigma F^-T). The plain form of the same update, bond by bond, is constitutive/HughesWinget.hpp
// with the material's scalar integrate() (used by the bondStress path and by
// reference/ReferenceBondAssociatedModel); the 3D twin of this file is kernels/StressUpdate3D.hpp.

#include "constitutive/ConstitutiveModel.hpp"
#include "peridynamics/BondState.hpp"
#include "peridynamics/kernels/StressBatch.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <cstring>

namespace periSlide::kernels {

// The stress components a plane-strain bond carries, of xx xy xz yy yz zz: sigma_xz = sigma_yz = 0.
inline constexpr int inPlaneAndZz[4] = {0, 1, 3, 5};

// The update itself for the bonds b0..b0+count (count <= stressLanes) from their new F at
// F[ij * fStride + c], the batch's stress and F before it in rows inStride apart at stressIn
// (xx xy xz yy yz zz) and fIn (as the state's F): the state's own rows for a full batch, a copy of
// its lanes for a partial one (planeStrainBatch). P goes into ap[ij * apStride + c] (all
// stressLanes lanes of each row: the rows need room for them), and t[b] is zeroed for the broken
// bonds b among them. Returns the lanes (bit c: bond b0 + c) of intact bonds with det F_xi <= 0.
template <int Dim>
std::uint32_t planeStrainLanes(const ConstitutiveModel& material, std::int64_t b0, int count, const double* F, std::size_t fStride,
                               BondState<Dim>& state, double* ap, std::size_t apStride, const double* stressIn, const double* fIn,
                               std::size_t inStride, Eigen::Matrix<double, Dim, 1>* t)
{
    // The Hughes-Winget update (eq. 37-46, as in constitutive/HughesWinget.hpp) and P = sigma cof F
    // for `stressLanes` consecutive bonds at once, structure of arrays, so that it vectorises; then
    // the material's batch update. Padding lanes compute garbage that is never stored in the state
    // (only in ap's padding, which nothing reads).
    BatchArrays<stressLanes> batch;
    batch.count = count;
    batch.planeStrain = true; // its out-of-plane rows neither filled nor read back (see below)
    double Fn[4][stressLanes], Fo[4][stressLanes];
    const std::size_t st = state.stride;
    // Lanes that are updated: intact bonds (not padding, not broken).
    double live[stressLanes];
    const bool allLive = liveLanes(state, b0, count, live);
    // Structure of arrays: lanes past `count` read the next bonds (or the padding), never stored in
    // the state.
    // The out-of-plane shears sigma_xz, sigma_yz are zero in plane strain (they start at zero, and
    // with zero xz, yz strain increments and a rotation about z no update makes them anything
    // else): neither read nor written here, which saves a sixth of the state's traffic, nor in the
    // batch (a plane-strain Batch: the material takes them, and the xz, yz, zz strain increments, as
    // zero without their rows).
    // (Whole rows copied with memcpy: a loop of 16 here was peeled for alignment into scalar moves.)
    for (const int k : inPlaneAndZz) std::memcpy(batch.stress[k], stressIn + k * inStride, sizeof batch.stress[k]);
    // F(i, j) at (i * 2 + j) * stride: xx, xy, yx, yy; Fo/Fn use the order xx, yx, xy, yy (the new
    // F is (i * 2 + j) like the state). Lanes that are not live get F = I before and after: a zero
    // increment, so that the material computes something finite there.
    static constexpr int fromSoA[4] = {0, 2, 1, 3};
    for (int k = 0; k < 4; ++k) {
        const double* f = fIn + fromSoA[k] * inStride;
        const double identity = (k == 0 || k == 3) ? 1.0 : 0.0;
#pragma omp simd
        for (int c = 0; c < stressLanes; ++c) {
            const double old = f[c], current = F[fromSoA[k] * fStride + c]; // loaded unconditionally: a select, not a branch
            Fo[k][c] = live[c] != 0.0 ? old : identity;
            Fn[k][c] = live[c] != 0.0 ? current : identity;
        }
    }
    double qCopy[maxInternalVariables * stressLanes];
    batchInternalVariables(state, b0, count, allLive, qCopy, batch);
    int bad = 0;
    double badLane[stressLanes]; // det F <= 0 (the live lanes' F; the others have F = I)
#pragma omp simd reduction(| : bad)
    for (int c = 0; c < stressLanes; ++c) {
        const double fxx = Fn[0][c], fyx = Fn[1][c], fxy = Fn[2][c], fyy = Fn[3][c];
        const double Cxx = fxx - Fo[0][c], Cyx = fyx - Fo[1][c], Cxy = fxy - Fo[2][c], Cyy = fyy - Fo[3][c]; // eq. 39
        const double mxx = 0.5 * (fxx + Fo[0][c]), myx = 0.5 * (fyx + Fo[1][c]), mxy = 0.5 * (fxy + Fo[2][c]),
                     myy = 0.5 * (fyy + Fo[3][c]);                  // eq. 37-38
        // G = C F_mid^-1 = H / det with H = C adj(F_mid) (eq. 40), and w = h / det with
        // h = (H_xy - H_yx) / 2 (eq. 42); then cos = 1 - (h^2/2) / s and sin = h det / s with
        // s = det^2 + h^2/4 (eq. 46). The two quotients, 1 / det and 1 / s, from one division
        // (they were two dependent ones, whose latency the batch waited on). Without motion
        // (C = 0) the rotation is exactly the identity and the increment exactly zero.
        const double det = mxx * myy - mxy * myx;
        const double Hxx = Cxx * myy - Cxy * myx, Hxy = Cxy * mxx - Cxx * mxy;
        const double Hyx = Cyx * myy - Cyy * myx, Hyy = Cyy * mxx - Cyx * mxy;
        const double h = 0.5 * (Hxy - Hyx);
        const double quarterH2 = 0.25 * h * h, det2 = det * det;
        const double sum = det2 + quarterH2;
        const double q = 1.0 / (det * sum);
        const double r = sum * q; // 1 / det
        batch.strainIncrement[0][c] = Hxx * r;                        // eq. 41 (xz, yz, zz: zero)
        batch.strainIncrement[1][c] = 0.5 * (Hxy + Hyx) * r;
        batch.strainIncrement[3][c] = Hyy * r;
        const double cs = 1.0 - 2.0 * quarterH2 * (det * q), sn = h * det2 * q; // eq. 46
        const double sxx = batch.stress[0][c], sxy = batch.stress[1][c], syy = batch.stress[3][c];
        batch.stress[0][c] = cs * cs * sxx + 2 * cs * sn * sxy + sn * sn * syy; // eq. 45 (zz unchanged; xz, yz zero)
        batch.stress[3][c] = sn * sn * sxx - 2 * cs * sn * sxy + cs * cs * syy;
        batch.stress[1][c] = (cs * cs - sn * sn) * sxy + cs * sn * (syy - sxx);
        badLane[c] = (fxx * fyy - fxy * fyx > 0) ? 0.0 : 1.0;
        bad |= badLane[c] != 0.0 ? 1 : 0;
    }
    material.integrate(batch.view());                                      // eq. 43-44
    // P = sigma cof(F) (in-plane block); zero where not live. (The energy share alpha enters in
    // forceStatesFromStress, from the pair block: read here it was one more per-bond row streamed
    // from memory.)
    double P[4][stressLanes];
#pragma omp simd
    for (int c = 0; c < stressLanes; ++c) {
        const double fxx = Fn[0][c], fyx = Fn[1][c], fxy = Fn[2][c], fyy = Fn[3][c];
        const bool isLive = live[c] != 0.0;
        const double sxx = batch.stress[0][c], sxy = batch.stress[1][c], syy = batch.stress[3][c];
        P[0][c] = isLive ? sxx * fyy - sxy * fxy : 0.0;  // P_xx
        P[1][c] = isLive ? -sxx * fyx + sxy * fxx : 0.0; // P_xy
        P[2][c] = isLive ? sxy * fyy - syy * fxy : 0.0;  // P_yx
        P[3][c] = isLive ? -sxy * fyx + syy * fxx : 0.0; // P_yy
    }
    // All lanes, padding too: the callers' rows have room for a whole batch past their bonds, and
    // nothing reads those lanes. (Storing `count` lanes became a call of memcpy per row, 4 a batch.)
    for (int k = 0; k < 4; ++k)
#pragma omp simd
        for (int c = 0; c < stressLanes; ++c) ap[k * apStride + c] = P[k][c];
    if (allLive) {
        // Every lane stored: vector stores, no per-lane tests.
        for (int k = 0; k < 4; ++k) std::memcpy(state.F.data() + fromSoA[k] * st + b0, Fn[k], sizeof Fn[k]);
        for (const int k : inPlaneAndZz) std::memcpy(state.stress.data() + k * st + b0, batch.stress[k], sizeof batch.stress[k]);
        return bad ? invertedLanes(badLane, count) : 0;
    }
    for (int c = 0; c < count; ++c) {
        const std::int64_t b = b0 + c;
        if (live[c] == 0.0) {
            t[b].setZero();
            continue;
        }
        for (int k = 0; k < 4; ++k) state.F[fromSoA[k] * st + b] = Fn[k][c];
        for (const int k : inPlaneAndZz) state.stress[k * st + b] = batch.stress[k][c];
        storeInternalVariables(state, b0, c, qCopy);
    }
    return bad ? invertedLanes(badLane, count) : 0;
}

// planeStrainLanes for the bonds b0..b0+count of the state, which a partial batch reads through a
// copy of its own lanes.
template <int Dim>
std::uint32_t planeStrainBatch(const ConstitutiveModel& material, std::int64_t b0, int count, const double* F, std::size_t fStride,
                               BondState<Dim>& state, double* ap, std::size_t apStride, Eigen::Matrix<double, Dim, 1>* t)
{
    const std::size_t st = state.stride;
    if (count == stressLanes)
        return planeStrainLanes(material, b0, count, F, fStride, state, ap, apStride, state.stress.data() + b0, state.F.data() + b0, st, t);
    // A partial batch reads its own lanes only, through a copy: the lanes past `count` may be
    // another thread's bonds, written meanwhile. (Rows 0-5 the stress, 6-9 F, as in the state.)
    double own[10][stressLanes] = {};
    for (const int k : inPlaneAndZz)
        for (int c = 0; c < count; ++c) own[k][c] = state.stress[k * st + b0 + c];
    for (int k = 0; k < 4; ++k)
        for (int c = 0; c < count; ++c) own[6 + k][c] = state.F[k * st + b0 + c];
    return planeStrainLanes(material, b0, count, F, fStride, state, ap, apStride, own[0], own[6], stressLanes, t);
}

} // namespace periSlide::kernels
