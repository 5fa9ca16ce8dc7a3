#pragma once
// The stress update of the fast 3D kernel (BondAssociatedModel, variational force state): the
// Hughes-Winget update (eq. 37-46) written out for 3x3 over `stressLanes` consecutive bonds at
// once, structure of arrays, so that it vectorises; the material's batched integrate() (eq. 43-44,
// ConstitutiveModel::Batch) in between; and P = sigma cof F (= J sigma F^-T). The 3D twin of
// kernels/PlaneStrainStressUpdate.hpp (with which it shares kernels/StressBatch.hpp); the plain
// form of the same update, bond by bond, is constitutive/HughesWinget.hpp with Eigen's inverses,
// against which tests/peridynamics/StressUpdateKernelTest checks this one.
//
// Written out, the update needs one division a bond where the plain form takes three 3x3 inverses:
//   M = (F_n + F_n+1)/2, C = F_n+1 - F_n                 (eq. 37-39)
//   H = C adj(M), G = H / det M                          (eq. 40)
//   gamma = sym(H) / det M                               (eq. 41)
//   omega = skew(G); the Cayley rotation of eq. 46, R = (I - omega/2)^-1 (I + omega/2), is, with
//   h = skew(H)/2 and v its axial vector (h x = v x x),
//   R = I + 2 (det M h + h^2) / (det M^2 + |v|^2),  h^2 = v v^T - |v|^2 I
//   (the closed form of the Cayley transform of a skew matrix: I + 2 (A + A^2)/(1 + |a|^2) for
//   A = omega/2 = h / det M with axial vector a = v / det M).

#include "constitutive/ConstitutiveModel.hpp"
#include "peridynamics/BondState.hpp"
#include "peridynamics/kernels/StressBatch.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <cstring>

namespace periSlide::kernels {

// The update for the bonds b0..b0+count (count <= stressLanes) from their new F at
// F[ij * fStride + c], the batch's stress (xx xy xz yy yz zz) and F before it (ij = i * 3 + j) in
// rows inStride apart at stressIn and fIn: the state's own rows for a full batch, a copy of its
// lanes for a partial one (stressUpdate3DBatch). P goes into ap[ij * apStride + c] (all
// stressLanes lanes of each row), and t[b] is zeroed for the broken bonds b among them. Returns
// the lanes (bit c: bond b0 + c) of intact bonds with det F_xi <= 0.
inline std::uint32_t stressUpdate3DLanes(const ConstitutiveModel& material, std::int64_t b0, int count, const double* F,
                                         std::size_t fStride, BondState<3>& state, double* ap, std::size_t apStride,
                                         const double* stressIn, const double* fIn, std::size_t inStride, Eigen::Vector3d* t)
{
    BatchArrays<stressLanes> batch;
    batch.count = count;
    double Fn[9][stressLanes], Fo[9][stressLanes];
    const std::size_t st = state.stride;
    double live[stressLanes]; // intact bonds, not padding
    const bool allLive = liveLanes(state, b0, count, live);
    for (int k = 0; k < 6; ++k) std::memcpy(batch.stress[k], stressIn + k * inStride, sizeof batch.stress[k]);
    // Lanes that are not live get F = I before and after: a zero increment, finite for the material.
    for (int k = 0; k < 9; ++k) {
        const double identity = (k == 0 || k == 4 || k == 8) ? 1.0 : 0.0;
        const double* f = fIn + k * inStride;
#pragma omp simd
        for (int c = 0; c < stressLanes; ++c) {
            const double old = f[c], current = F[k * fStride + c];
            Fo[k][c] = live[c] != 0.0 ? old : identity;
            Fn[k][c] = live[c] != 0.0 ? current : identity;
        }
    }
    double qCopy[maxInternalVariables * stressLanes];
    batchInternalVariables(state, b0, count, allLive, qCopy, batch);
    int bad = 0;
    double badLane[stressLanes];
#pragma omp simd reduction(| : bad)
    for (int c = 0; c < stressLanes; ++c) {
        double C[9], M[9];
        for (int k = 0; k < 9; ++k) {
            C[k] = Fn[k][c] - Fo[k][c];        // eq. 39
            M[k] = 0.5 * (Fn[k][c] + Fo[k][c]); // eq. 37-38
        }
        // cof(M): adj(M)_kj = cof(M)_jk, det M = M row 0 . cof row 0.
        const double m00 = M[4] * M[8] - M[5] * M[7], m01 = M[5] * M[6] - M[3] * M[8], m02 = M[3] * M[7] - M[4] * M[6];
        const double m10 = M[2] * M[7] - M[1] * M[8], m11 = M[0] * M[8] - M[2] * M[6], m12 = M[1] * M[6] - M[0] * M[7];
        const double m20 = M[1] * M[5] - M[2] * M[4], m21 = M[2] * M[3] - M[0] * M[5], m22 = M[0] * M[4] - M[1] * M[3];
        const double det = M[0] * m00 + M[1] * m01 + M[2] * m02;
        const double cofM[9] = {m00, m01, m02, m10, m11, m12, m20, m21, m22};
        double H[9]; // H = C adj(M): H_ij = sum_k C_ik cof(M)_jk
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                H[i * 3 + j] = C[i * 3] * cofM[j * 3] + C[i * 3 + 1] * cofM[j * 3 + 1] + C[i * 3 + 2] * cofM[j * 3 + 2];
        // h = skew(H)/2 and its axial vector v: h = [0 -v3 v2; v3 0 -v1; -v2 v1 0].
        const double v1 = 0.25 * (H[7] - H[5]), v2 = 0.25 * (H[2] - H[6]), v3 = 0.25 * (H[3] - H[1]);
        const double v2sum = v1 * v1 + v2 * v2 + v3 * v3;
        const double sum = det * det + v2sum;
        const double q = 1.0 / (det * sum);
        const double r = sum * q;     // 1 / det
        const double s = 2.0 * det * q; // 2 / sum
        batch.strainIncrement[0][c] = H[0] * r; // eq. 41
        batch.strainIncrement[1][c] = 0.5 * (H[1] + H[3]) * r;
        batch.strainIncrement[2][c] = 0.5 * (H[2] + H[6]) * r;
        batch.strainIncrement[3][c] = H[4] * r;
        batch.strainIncrement[4][c] = 0.5 * (H[5] + H[7]) * r;
        batch.strainIncrement[5][c] = H[8] * r;
        // eq. 46: R = I + s (det h + v v^T - |v|^2 I)
        const double R00 = 1.0 + s * (v1 * v1 - v2sum), R11 = 1.0 + s * (v2 * v2 - v2sum), R22 = 1.0 + s * (v3 * v3 - v2sum);
        const double R01 = s * (-det * v3 + v1 * v2), R10 = s * (det * v3 + v1 * v2);
        const double R02 = s * (det * v2 + v1 * v3), R20 = s * (-det * v2 + v1 * v3);
        const double R12 = s * (-det * v1 + v2 * v3), R21 = s * (det * v1 + v2 * v3);
        // eq. 45: R sigma R^T.
        const double sxx = batch.stress[0][c], sxy = batch.stress[1][c], sxz = batch.stress[2][c];
        const double syy = batch.stress[3][c], syz = batch.stress[4][c], szz = batch.stress[5][c];
        const double T00 = R00 * sxx + R01 * sxy + R02 * sxz, T01 = R00 * sxy + R01 * syy + R02 * syz,
                     T02 = R00 * sxz + R01 * syz + R02 * szz;
        const double T10 = R10 * sxx + R11 * sxy + R12 * sxz, T11 = R10 * sxy + R11 * syy + R12 * syz,
                     T12 = R10 * sxz + R11 * syz + R12 * szz;
        const double T20 = R20 * sxx + R21 * sxy + R22 * sxz, T21 = R20 * sxy + R21 * syy + R22 * syz,
                     T22 = R20 * sxz + R21 * syz + R22 * szz;
        batch.stress[0][c] = T00 * R00 + T01 * R01 + T02 * R02;
        batch.stress[1][c] = T00 * R10 + T01 * R11 + T02 * R12;
        batch.stress[2][c] = T00 * R20 + T01 * R21 + T02 * R22;
        batch.stress[3][c] = T10 * R10 + T11 * R11 + T12 * R12;
        batch.stress[4][c] = T10 * R20 + T11 * R21 + T12 * R22;
        batch.stress[5][c] = T20 * R20 + T21 * R21 + T22 * R22;
        const double J = Fn[0][c] * (Fn[4][c] * Fn[8][c] - Fn[5][c] * Fn[7][c]) +
                         Fn[1][c] * (Fn[5][c] * Fn[6][c] - Fn[3][c] * Fn[8][c]) +
                         Fn[2][c] * (Fn[3][c] * Fn[7][c] - Fn[4][c] * Fn[6][c]);
        badLane[c] = J > 0 ? 0.0 : 1.0;
        bad |= badLane[c] != 0.0 ? 1 : 0;
    }
    material.integrate(batch.view()); // eq. 43-44
    // P = sigma cof(F); zero where not live.
    double P[9][stressLanes];
#pragma omp simd
    for (int c = 0; c < stressLanes; ++c) {
        double f[9];
        for (int k = 0; k < 9; ++k) f[k] = Fn[k][c];
        const double cof[9] = {f[4] * f[8] - f[5] * f[7], f[5] * f[6] - f[3] * f[8], f[3] * f[7] - f[4] * f[6],
                               f[2] * f[7] - f[1] * f[8], f[0] * f[8] - f[2] * f[6], f[1] * f[6] - f[0] * f[7],
                               f[1] * f[5] - f[2] * f[4], f[2] * f[3] - f[0] * f[5], f[0] * f[4] - f[1] * f[3]};
        const double sig[9] = {batch.stress[0][c], batch.stress[1][c], batch.stress[2][c], batch.stress[1][c], batch.stress[3][c],
                               batch.stress[4][c], batch.stress[2][c], batch.stress[4][c], batch.stress[5][c]};
        const bool isLive = live[c] != 0.0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const double p = sig[i * 3] * cof[j] + sig[i * 3 + 1] * cof[3 + j] + sig[i * 3 + 2] * cof[6 + j];
                P[i * 3 + j][c] = isLive ? p : 0.0;
            }
    }
    for (int k = 0; k < 9; ++k)
#pragma omp simd
        for (int c = 0; c < stressLanes; ++c) ap[k * apStride + c] = P[k][c];
    if (allLive) {
        for (int k = 0; k < 9; ++k) std::memcpy(state.F.data() + k * st + b0, Fn[k], sizeof Fn[k]);
        for (int k = 0; k < 6; ++k) std::memcpy(state.stress.data() + k * st + b0, batch.stress[k], sizeof batch.stress[k]);
        return bad ? invertedLanes(badLane, count) : 0;
    }
    for (int c = 0; c < count; ++c) {
        const std::int64_t b = b0 + c;
        if (live[c] == 0.0) {
            // A broken bond's F is still the new one (as the scalar path stores it), its stress and
            // variables unchanged.
            for (int k = 0; k < 9; ++k) state.F[k * st + b] = F[k * fStride + c];
            t[b].setZero();
            continue;
        }
        for (int k = 0; k < 9; ++k) state.F[k * st + b] = Fn[k][c];
        for (int k = 0; k < 6; ++k) state.stress[k * st + b] = batch.stress[k][c];
        storeInternalVariables(state, b0, c, qCopy);
    }
    return bad ? invertedLanes(badLane, count) : 0;
}

// stressUpdate3DLanes for the bonds b0..b0+count of the state, which a partial batch reads through
// a copy of its own lanes (the lanes past count may be another thread's bonds).
inline std::uint32_t stressUpdate3DBatch(const ConstitutiveModel& material, std::int64_t b0, int count, const double* F,
                                         std::size_t fStride, BondState<3>& state, double* ap, std::size_t apStride,
                                         Eigen::Vector3d* t)
{
    const std::size_t st = state.stride;
    if (count == stressLanes)
        return stressUpdate3DLanes(material, b0, count, F, fStride, state, ap, apStride, state.stress.data() + b0, state.F.data() + b0,
                                   st, t);
    double own[15][stressLanes] = {}; // rows 0-5 the stress, 6-14 F, as in the state
    for (int k = 0; k < 6; ++k)
        for (int c = 0; c < count; ++c) own[k][c] = state.stress[k * st + b0 + c];
    for (int k = 0; k < 9; ++k)
        for (int c = 0; c < count; ++c) own[6 + k][c] = state.F[k * st + b0 + c];
    return stressUpdate3DLanes(material, b0, count, F, fStride, state, ap, apStride, own[0], own[6], stressLanes, t);
}

} // namespace periSlide::kernels
