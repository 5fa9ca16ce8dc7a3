#include "peridynamics/BondAssociatedModel.hpp"

#include "constitutive/HughesWinget.hpp"
#include "core/Error.hpp"
#include "peridynamics/InfluenceFunction.hpp"
#include "peridynamics/kernels/PairProduct.hpp"
#include "peridynamics/kernels/PlaneStrainStressUpdate.hpp"
#include "peridynamics/kernels/StressUpdate3D.hpp"
#include "peridynamics/reference/ReferenceBondAssociatedModel.hpp"

#include <Eigen/Dense>
#include <omp.h>

#include <algorithm>
#include <numeric>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace periSlide {

using kernels::pairProductOfGroups;

namespace {

// P = J sigma F^-T = sigma cof(F) (in-plane block in plane strain); flags det F <= 0.
template <int Dim>
inline Eigen::Matrix<double, Dim, Dim> firstPiolaKirchhoff(const Eigen::Matrix3d& sigma, const Eigen::Matrix<double, Dim, Dim>& F,
                                                           bool& inverted)
{
    Eigen::Matrix<double, Dim, Dim> cof;
    if constexpr (Dim == 2) {
        cof << F(1, 1), -F(1, 0), -F(0, 1), F(0, 0);
        if (!(F(0, 0) * F(1, 1) - F(0, 1) * F(1, 0) > 0)) inverted = true;
    } else {
        const double J = F.determinant();
        if (!(J > 0)) inverted = true;
        cof = J * F.inverse().transpose();
    }
    return sigma.template topLeftCorner<Dim, Dim>() * cof;
}

} // namespace

template <int Dim>
BondAssociatedModel<Dim>::BondAssociatedModel(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                              const ConstitutiveModel& material)
    : CorrespondenceModelBase<Dim>(cloud, properties, material, "BondAssociatedModel")
{
    const std::size_t n = X_.size();
    const std::size_t nb = families_.nBonds();
    const double dx = cloud.dx > 0 ? cloud.dx : properties.horizon / properties.horizonFactor;

    // Pair blocks: rows padded to a multiple of the vector width. Particles whose neighbourhoods
    // are the same (relative positions, volumes and intact flags equal to 1e-9 dx) share one block:
    // on a lattice only the configurations near the boundary differ, so the blocks shrink from
    // n_particles to a few hundred and stay in cache. F_xi of a sharer differs from its own only
    // in the last bits (the patch test holds to 1e-15).
    pairOffset_.assign(n, 0);
    blockOwner_.assign(n, 0);
    std::int64_t total = 0;
    {
        std::unordered_map<std::string, std::size_t> seen;
        std::vector<std::int64_t> key;
        for (std::size_t A = 0; A < n; ++A) {
            const std::int64_t o = families_.offsets[A];
            const int m = families_.familySize(A);
            key.assign(1, m);
            for (int k = 0; k < m; ++k) {
                const Vec xi = X_[families_.neighbours[o + k]] - X_[A];
                for (int d = 0; d < Dim; ++d) key.push_back(std::llround(xi[d] / (1e-9 * dx)));
                key.push_back(std::llround(bondVolume_[o + k] / (dx * dx * (Dim == 3 ? dx : 1.0)) * 1e9));
            }
            std::string bytes(reinterpret_cast<const char*>(key.data()), key.size() * sizeof(std::int64_t));
            const std::int64_t size = static_cast<std::int64_t>(blockSize(m));
            auto [it, inserted] = seen.emplace(std::move(bytes), A);
            blockOwner_[A] = it->second;
            if (inserted) {
                pairOffset_[A] = total;
                total += size;
            } else {
                pairOffset_[A] = pairOffset_[it->second];
            }
        }
        nUniqueBlocks_ = seen.size();
    }
    for (std::size_t A0 = 0; A0 < n; A0 += chunkParticles) {
        const std::size_t A1 = std::min<std::size_t>(n, A0 + chunkParticles);
        chunkStride_ = std::max<std::size_t>(chunkStride_, families_.offsets[A1] - families_.offsets[A0] + std::max(passLanes, stressLanes));
    }
    if (material.nInternalVariables() > maxInternalVariables)
        throw Error("BondAssociatedModel: more than " + std::to_string(maxInternalVariables) + " internal variables per bond");
    nPairs_ = 0;
    for (std::size_t A = 0; A < n; ++A) nPairs_ += static_cast<std::size_t>(families_.familySize(A)) * families_.familySize(A);
    const std::size_t bytes = static_cast<std::size_t>(total) * sizeof(double);
    using PS = PeridynamicProperties::PairStorage;
    precomputed_ = properties.pairStorage == PS::precomputed || (properties.pairStorage == PS::automatic && bytes <= pairLimitBytes());

    inverseVolume_.resize(n);
    for (std::size_t A = 0; A < n; ++A) inverseVolume_[A] = 1.0 / volume_[A];
    // The reference data of the bonds in the same sharing as the blocks (a sharer's family has
    // the owner's size and order): the owners' slots one after the other.
    shapeOffset_.assign(n, 0);
    privateShape_.assign(n, 0);
    std::int64_t shapeTotal = 0;
    for (std::size_t A = 0; A < n; ++A) {
        if (blockOwner_[A] != A) {
            shapeOffset_[A] = shapeOffset_[blockOwner_[A]];
            continue;
        }
        shapeOffset_[A] = shapeTotal;
        shapeTotal += families_.familySize(A);
    }
    Kinv_.resize(shapeTotal);
    m_.resize(shapeTotal);
    alpha_.resize(shapeTotal);
    t_.assign(nb, Vec::Zero());
    intactRef_.assign(nb, 1);
    privateBlock_.assign(n, 0);
    invertedFlag_.assign(n, 0);
    std::int64_t singular = -1;
    // Shape tensors once per distinct neighbourhood.
#pragma omp parallel for schedule(dynamic, 16)
    for (std::int64_t A = 0; A < static_cast<std::int64_t>(n); ++A) {
        if (blockOwner_[A] != static_cast<std::size_t>(A)) continue;
        try {
            computeShapeTensors(A, intactRef_);
        } catch (const Error&) {
#pragma omp critical
            singular = std::max(singular, A);
        }
    }
    if (singular >= 0) {
        std::ostringstream os;
        os << "particle " << singular << " at (" << X_[singular].transpose() << ") has a singular shape tensor K_xi ("
           << families_.familySize(singular) << " neighbours within the horizon " << properties.horizon
           << " m): use a larger horizonFactor, or check constant/particles";
        throw Error(os.str());
    }
    kernelOrder_.resize(n);
    for (std::size_t A = 0; A < n; ++A) kernelOrder_[A] = A;
    for (std::size_t A0 = 0; A0 < n; A0 += orderWindow)
        std::stable_sort(kernelOrder_.begin() + A0, kernelOrder_.begin() + std::min(n, A0 + orderWindow),
                         [&](std::size_t a, std::size_t b) { return blockOwner_[a] < blockOwner_[b]; });
    if (precomputed_) {
        blocks_.assign(total, 0.0);
#pragma omp parallel for schedule(dynamic, 16)
        for (std::int64_t A = 0; A < static_cast<std::int64_t>(n); ++A)
            if (blockOwner_[A] == static_cast<std::size_t>(A)) buildPairBlock(A, blocks_.data() + pairOffset_[A]);
    }
}

template <int Dim>
double BondAssociatedModel<Dim>::biasedWeight(double L, const Vec& u, double L2, const Vec& u2) const
{
    // Eq. 12: exp(-m1 | |xi'| - |xi| | / |xi|) (1/2 + 1/2 cos(xi, xi'))^m2
    const double c = std::clamp(u.dot(u2), -1.0, 1.0);
    const double angular = 0.5 + 0.5 * c;
    const double a = properties_.m2 == 3.0 ? angular * angular * angular : std::pow(angular, properties_.m2);
    return std::exp(-properties_.m1 * std::abs(L2 - L) / L) * a;
}

template <int Dim> void BondAssociatedModel<Dim>::updateReference(std::size_t A, const std::vector<std::uint8_t>& intact)
{
    // The caller stores A's F_xi with the new reference (recomputeForceStates) before the next
    // stress update: the change of F_xi from the old reference to the new is not a strain increment.
    if (!privateShape_[A]) {
        // (Its slot may be shared by other particles, which keep it; this one, once, gets its own.)
        privateShape_[A] = 1;
        const int size = families_.familySize(A);
        shapeOffset_[A] = static_cast<std::int64_t>(Kinv_.size());
        Kinv_.resize(Kinv_.size() + size);
        m_.resize(m_.size() + size);
        alpha_.resize(alpha_.size() + size);
    }
    computeShapeTensors(A, intact);
    if (!precomputed_) return;
    // A particle with no intact bond is skipped by the kernel: it needs no block of its own.
    bool anyIntact = false;
    for (std::int64_t b = families_.offsets[A]; b < families_.offsets[A + 1] && !anyIntact; ++b) anyIntact = intact[b];
    if (!anyIntact) return;
    // A particle whose bonds changed gets a block of its own, once: the one it had may be shared
    // by other particles (as their owner or as a sharer), which must keep theirs. Where that
    // would take the blocks beyond pairStorageLimit (pairStorage auto), its block is built on the
    // fly at every step instead (offset -1), from the reference data recomputed above.
    if (!privateBlock_[A]) {
        privateBlock_[A] = 1;
        blockOwner_[A] = A;
        // (The capacity grows by an eighth at a time, up to the limit: a vector's own doubling
        // would hold up to twice the limit.)
        const std::size_t size = blockSize(families_.familySize(A));
        const std::size_t limit = pairLimitBytes() / sizeof(double);
        if (blocks_.size() + size > limit) {
            pairOffset_[A] = -1;
        } else {
            if (blocks_.size() + size > blocks_.capacity())
                blocks_.reserve(std::min(limit, blocks_.size() + std::max(size, blocks_.size() / 8)));
            pairOffset_[A] = static_cast<std::int64_t>(blocks_.size());
            blocks_.resize(blocks_.size() + size);
        }
    }
    if (pairOffset_[A] >= 0) buildPairBlock(A, blocks_.data() + pairOffset_[A]);
}

template <int Dim> bool BondAssociatedModel<Dim>::rebuildReference(std::size_t A, const std::vector<std::uint8_t>& intact)
{
    try {
        updateReference(A, intact);
        return true;
    } catch (const Error&) {
        return false; // K_xi (or S) singular with intact bonds: particle failure, section 2.3
    }
}

template <int Dim>
void BondAssociatedModel<Dim>::computeShapeTensors(std::size_t A, const std::vector<std::uint8_t>& intact)
{
    const std::int64_t o = families_.offsets[A], s = shapeOffset_[A];
    const int n = families_.familySize(A);
    std::vector<Vec> xi(n), u(n);
    std::vector<double> L(n), V(n);
    for (int k = 0; k < n; ++k) {
        xi[k] = X_[families_.neighbours[o + k]] - X_[A];
        L[k] = xi[k].norm();
        u[k] = xi[k] / L[k];
        V[k] = intact[o + k] ? bondVolume_[o + k] : 0.0;
        intactRef_[o + k] = intact[o + k];
    }
    const double Vh = std::accumulate(V.begin(), V.end(), 0.0);
    Mat S = Mat::Zero();
    std::vector<double> volumeRatio(n, 1.0);
    for (int k = 0; k < n; ++k) {
        Mat K = Mat::Zero(); // eq. 15
        double Vxi = 0;
        for (int k2 = 0; k2 < n; ++k2) {
            const double w = biasedWeight(L[k], u[k], L[k2], u[k2]) * V[k2];
            K += w * xi[k2] * xi[k2].transpose();
            Vxi += w;
        }
        volumeRatio[k] = Vh > 0 ? Vxi / Vh : 0.0;
        // Singular when the weighted neighbours span less than Dim directions (relative test,
        // independent of units).
        const double scale = K.trace() / Dim;
        if (!(scale > 0) || std::abs(K.determinant()) < 1e-10 * std::pow(scale, Dim)) {
            if (intact[o + k]) throw Error("singular K_xi");
            Kinv_[s + k].setZero();
            continue;
        }
        Kinv_[s + k] = K.inverse();
        S += influence_[o + k] * V[k] * (Kinv_[s + k] * xi[k]) * xi[k].transpose();
    }
    using N = PeridynamicProperties::Normalisation;
    Mat Sinv = Mat::Identity();
    if (properties_.normalisation == N::consistent) {
        if (std::abs(S.determinant()) < 1e-12 * std::pow(S.trace() / Dim, Dim)) throw Error("singular S");
        Sinv = S.inverse();
    }
    for (int k = 0; k < n; ++k) {
        Vec m = influence_[o + k] * (Kinv_[s + k] * xi[k]);
        if (properties_.normalisation == N::consistent) m = Sinv * m;
        if (properties_.normalisation == N::horizonVolumeRatio) m *= volumeRatio[k];
        m_[s + k] = intact[o + k] ? m : Vec::Zero();
        alpha_[s + k] = Vh > 0 ? V[k] / Vh : 0.0;
    }
}

template <int Dim> void BondAssociatedModel<Dim>::buildPairBlock(std::size_t A, double* block) const
{
    // wT[k2 * nPad + k] = W(xi_k, xi_k2) = omega_xi_k(xi_k, xi_k2) V_k2 (eq. 12, 14): for fixed k2
    // contiguous over the bonds k, so that the time loop updates a vector of bonds at once without
    // reordering any sum; w[k * nPad + k2] the same weights for fixed k (the forces); then
    // K_k^-1 (i, j) at kinv[(i * Dim + j) * nPad + k], xi_k at xi[d * nPad + k] and the energy
    // share alpha_k at alpha[k]. A broken neighbour k2 has zero weight (its volume is out of K_xi and
    // N_xi alike), a broken bond k zero share.
    const std::int64_t o = families_.offsets[A], s = shapeOffset_[A];
    const int n = families_.familySize(A);
    const int nPad = padded(n);
    std::fill(block, block + blockSize(n), 0.0);
    double* wT = block;
    double* w = wT + static_cast<std::size_t>(n) * nPad;
    double* kinv = w + static_cast<std::size_t>(n) * nPad;
    double* xiRows = kinv + Dim * Dim * nPad;
    double* alphaRow = xiRows + Dim * nPad;
    for (int k = 0; k < n; ++k) {
        const Vec xi = X_[families_.neighbours[o + k]] - X_[A];
        for (int d = 0; d < Dim; ++d) xiRows[d * nPad + k] = xi[d];
        alphaRow[k] = alpha_[s + k];
        for (int i = 0; i < Dim; ++i)
            for (int j = 0; j < Dim; ++j) kinv[(i * Dim + j) * nPad + k] = Kinv_[s + k](i, j);
    }
    for (int k2 = 0; k2 < n; ++k2) {
        const Vec xi2 = X_[families_.neighbours[o + k2]] - X_[A];
        const double L2 = xi2.norm();
        const Vec u2 = xi2 / L2;
        const double V2 = intactRef_[o + k2] ? bondVolume_[o + k2] : 0.0;
        for (int k = 0; k < n; ++k) {
            const Vec xi = X_[families_.neighbours[o + k]] - X_[A];
            const double L = xi.norm();
            const double weight = biasedWeight(L, xi / L, L2, u2) * V2;
            wT[k2 * nPad + k] = weight;
            w[k * nPad + k2] = weight;
        }
    }
}

template <int Dim> std::size_t BondAssociatedModel<Dim>::pairLimitBytes() const
{
    // (The properties keep the limit below 2^40 MiB: no overflow.)
    if (properties_.pairStorage != PeridynamicProperties::PairStorage::automatic) return std::numeric_limits<std::size_t>::max();
    return static_cast<std::size_t>(properties_.pairStorageLimit * double(std::size_t{1} << 20));
}

template <int Dim> std::size_t BondAssociatedModel<Dim>::nBlocksOnTheFly() const
{
    if (!precomputed_) return 0; // (all are, and none is counted)
    return static_cast<std::size_t>(std::count(pairOffset_.begin(), pairOffset_.end(), std::int64_t{-1}));
}

template <int Dim> const double* BondAssociatedModel<Dim>::pairBlockOf(std::size_t A, double* scratch) const
{
    if (precomputed_ && pairOffset_[A] >= 0) return blocks_.data() + pairOffset_[A];
    double* own = scratch + particleScratchSize() - blockSize(maxFamily_);
    buildPairBlock(A, own);
    return own;
}

template <int Dim> bool BondAssociatedModel<Dim>::anyIntactBond(std::size_t A, const std::vector<std::uint8_t>& intact) const
{
    for (std::int64_t b = families_.offsets[A]; b < families_.offsets[A + 1]; ++b)
        if (intact[b]) return true;
    return false;
}

template <int Dim> auto BondAssociatedModel<Dim>::bondRows(double* scratch) const -> BondRows
{
    const int maxPad = padded(maxFamily_);
    const std::size_t stride = static_cast<std::size_t>(maxPad + stressLanes);
    double* F = scratch + (Dim * Dim + Dim) * maxPad;
    return {F, F + Dim * Dim * stride, stride};
}

template <int Dim>
void BondAssociatedModel<Dim>::deformationGradients(std::size_t A, const std::vector<Vec>& x, const double* block, double* scratch,
                                                    double* F, std::size_t stride) const
{
    const std::int64_t o = families_.offsets[A];
    const int n = families_.familySize(A);
    constexpr int D2 = Dim * Dim;
    const int nPad = padded(n), maxPad = padded(maxFamily_);
    double* z = scratch;         // D2 x nPad: Y<xi'> (x) xi' (SoA)
    double* y = z + D2 * maxPad; // Dim x n: Y<xi'>
    const double* wT = block;
    const double* kinv = wT + 2 * static_cast<std::size_t>(n) * nPad;
    const double* xiRows = kinv + D2 * nPad;
    // The deformed bonds Y<xi'> (a gather), then their products with xi' as vectors.
    const Vec xA = x[A];
    for (int k = 0; k < n; ++k) {
        const Vec Y = x[families_.neighbours[o + k]] - xA;
        for (int i = 0; i < Dim; ++i) y[i * n + k] = Y[i];
    }
    for (int i = 0; i < Dim; ++i)
        for (int j = 0; j < Dim; ++j)
#pragma omp simd
            for (int k = 0; k < n; ++k) z[(i * Dim + j) * nPad + k] = y[i * n + k] * xiRows[j * nPad + k];
    for (int k0 = 0; k0 < n; k0 += passLanes) {
        // Eq. 14 for `passLanes` bonds at once: N_xi(i, j) = sum_xi' W(xi, xi') Y_i<xi'> xi'_j, the
        // accumulators held in registers, each sum in the order of the family.
        const int g = std::min(groups, (nPad - k0) / lanes);
        double acc[groups][D2][lanes];
        pairProductOfGroups<groups, D2>(g, wT + k0, nPad, z, nPad, n, acc);
        // Eq. 13: F_xi = N_xi K_xi^-1 (the padding lanes too: zero K^-1 rows, F = 0 there).
        for (int h = 0; h < g; ++h)
#pragma omp simd
            for (int c = 0; c < lanes; ++c) {
                const int k = k0 + h * lanes + c;
                double N[D2];
                for (int ij = 0; ij < D2; ++ij) N[ij] = acc[h][ij][c];
                for (int i = 0; i < Dim; ++i)
                    for (int j = 0; j < Dim; ++j) {
                        double sum = 0.0;
                        for (int l = 0; l < Dim; ++l) sum += N[i * Dim + l] * kinv[(l * Dim + j) * nPad + k];
                        F[(i * Dim + j) * stride + k] = sum;
                    }
            }
    }
}

template <int Dim>
void BondAssociatedModel<Dim>::forceStatesFromStress(std::size_t A, const double* block, double* ap, std::size_t apStride) const
{
    // The force of A's stored energy V_A sum_xi alpha_xi W(F_xi) on its neighbour xi':
    // dF_xi / dY<xi'> = W(xi, xi') (I (x) K_xi^-1 xi'), so
    // t<xi'> = V_A [sum_xi W(xi, xi') Q_xi] xi' with Q_xi = alpha_xi P_xi K_xi^-1, for `passLanes`
    // neighbours xi' at once, summed over xi in the family's order. (alpha from the block, which
    // is in cache, rather than with P from a per-bond array that streams from memory.)
    const std::int64_t o = families_.offsets[A];
    const int n = families_.familySize(A);
    constexpr int D2 = Dim * Dim;
    const int nPad = padded(n);
    const double* w = block + static_cast<std::size_t>(n) * nPad;
    const double* kinv = w + static_cast<std::size_t>(n) * nPad;
    const double* xiRows = kinv + D2 * nPad;
    const double* alpha = xiRows + Dim * nPad;
    // Q in place, over the family's own bonds only (in a chunk's buffer the next particle's follow).
#pragma omp simd
    for (int k = 0; k < n; ++k) {
        double a[D2];
        for (int ij = 0; ij < D2; ++ij) a[ij] = alpha[k] * ap[ij * apStride + k];
        for (int i = 0; i < Dim; ++i)
            for (int j = 0; j < Dim; ++j) {
                double sum = 0.0;
                for (int l = 0; l < Dim; ++l) sum += a[i * Dim + l] * kinv[(l * Dim + j) * nPad + k];
                ap[(i * Dim + j) * apStride + k] = sum;
            }
    }
    for (int k0 = 0; k0 < n; k0 += passLanes) {
        const int g = std::min(groups, (nPad - k0) / lanes);
        double sum[groups][D2][lanes];
        pairProductOfGroups<groups, D2>(g, w + k0, nPad, ap, apStride, n, sum);
        for (int h = 0; h < g && k0 + h * lanes < n; ++h) {
            const int kh = k0 + h * lanes;
            double t[Dim][lanes];
#pragma omp simd
            for (int c = 0; c < lanes; ++c)
                for (int i = 0; i < Dim; ++i) {
                    double ti = 0.0;
                    for (int j = 0; j < Dim; ++j) ti += sum[h][i * Dim + j][c] * xiRows[j * nPad + kh + c];
                    t[i][c] = volume_[A] * ti;
                }
            const int count = std::min(lanes, n - kh);
            for (int c = 0; c < count; ++c)
                for (int i = 0; i < Dim; ++i) t_[o + kh + c][i] = t[i][c];
        }
    }
}

template <int Dim>
void BondAssociatedModel<Dim>::bondForceStates(std::size_t A, const std::vector<Vec>& x, BondState<Dim>& state,
                                               bool update, double* scratch, bool& inverted) const
{
    const std::int64_t o = families_.offsets[A];
    const int n = families_.familySize(A);
    // A failed particle (no intact bond) has no force state and nothing to update.
    if (!anyIntactBond(A, state.intact)) {
        for (int k = 0; k < n; ++k) t_[o + k].setZero();
        return;
    }
    constexpr int D2 = Dim * Dim;
    const auto [Fnew, ap, fs] = bondRows(scratch); // F_xi at x; P_xi, then alpha_xi P_xi K_xi^-1 (variational)
    const double* block = pairBlockOf(A, scratch);
    deformationGradients(A, x, block, scratch, Fnew, fs);
    const bool variational = properties_.forceState == PeridynamicProperties::ForceState::variational;
    if (update && variational) {
        // The stress update in batches of bonds (the vectorised kernels), then the force states.
        for (int k = 0; k < n; k += stressLanes) {
            const int count = std::min(stressLanes, n - k);
            std::uint32_t invertedBonds = 0;
            if constexpr (Dim == 2)
                invertedBonds = kernels::planeStrainBatch(*stressUpdate_, o + k, count, Fnew + k, fs, state, ap + k, fs, t_.data());
            else
                invertedBonds = kernels::stressUpdate3DBatch(*stressUpdate_, o + k, count, Fnew + k, fs, state, ap + k, fs, t_.data());
            if (invertedBonds != 0) inverted = true;
        }
        forceStatesFromStress(A, block, ap, fs);
        return;
    }
    if (variational) std::fill(ap, ap + D2 * fs, 0.0);
    for (int k = 0; k < n; ++k) {
        const std::int64_t b = o + k;
        Mat F;
        for (int i = 0; i < Dim; ++i)
            for (int j = 0; j < Dim; ++j) F(i, j) = Fnew[(i * Dim + j) * fs + k];
        if (!state.intact[b]) {
            state.setDeformationGradient(b, F);
            t_[b].setZero();
            continue;
        }
        Eigen::Matrix3d sigma = state.stressTensor(b);
        if (update) {
            hughesWingetUpdate<Dim>(state.deformationGradient(b), F, *stressUpdate_, sigma, state.internalVariables(b));
            state.setStress(b, sigma);
            sigma = state.stressTensor(b);
        }
        state.setDeformationGradient(b, F);
        const Mat P = firstPiolaKirchhoff(sigma, F, inverted);
        if (variational) {
            for (int i = 0; i < Dim; ++i)
                for (int j = 0; j < Dim; ++j) ap[(i * Dim + j) * fs + k] = P(i, j);
        } else {
            t_[b] = P * m_[shapeOffset_[A] + k]; // eq. 10
        }
    }
    if (variational) forceStatesFromStress(A, block, ap, fs);
}

template <int Dim>
void BondAssociatedModel<Dim>::planeStrainChunk(std::size_t A0, std::size_t A1, const std::vector<Vec>& x, BondState<Dim>& state,
                                                double* scratch)
{
    // The particles A0..A1 in three sweeps, so that the stress update runs over their bonds as one
    // flat sequence (the bonds of consecutive particles are consecutive), in full vectors: per
    // particle it would pad every family to a multiple of the vector width (26 bonds in 32 lanes).
    // 1. F_xi of every bond (pair products); 2. the stress update and P of every bond;
    // 3. the force states of every particle (pair products).
    constexpr int D2 = Dim * Dim;
    const std::int64_t first = families_.offsets[A0], last = families_.offsets[A1];
    double* Fnew = scratch + particleScratchSize(); // D2 x chunkStride_, the chunk's bonds across
    double* ap = Fnew + D2 * chunkStride_;
    bool live[chunkParticles];
    for (std::size_t A = A0; A < A1; ++A) {
        live[A - A0] = anyIntactBond(A, state.intact);
        if (live[A - A0]) {
            deformationGradients(A, x, pairBlockOf(A, scratch), scratch, Fnew + (families_.offsets[A] - first), chunkStride_);
        } else {
            // A failed particle: all its bonds are broken, so the stress update below leaves them
            // alone (whatever its lanes of Fnew hold); no force state.
            for (std::int64_t b = families_.offsets[A]; b < families_.offsets[A + 1]; ++b) t_[b].setZero();
        }
    }
    for (std::size_t A = A0; A < A1; ++A) invertedFlag_[A] = 0;
    std::size_t owner = A0; // of the bonds below: the particles' bonds are consecutive
    for (std::int64_t b = first; b < last; b += stressLanes) {
        // The stress and F rows of the batch after next, into L1: the update's loads of them are
        // its hottest instructions (the rows come from beyond L2). Within the rows (each is
        // nBonds + stressLanes long).
        const std::int64_t ahead = std::min<std::int64_t>(b + 2 * stressLanes, static_cast<std::int64_t>(state.stride) - stressLanes);
        for (int line = 0; line < stressLanes; line += 8) {
            for (const int k : kernels::inPlaneAndZz) __builtin_prefetch(state.stress.data() + k * state.stride + ahead + line, 1, 3);
            for (int k = 0; k < Dim * Dim; ++k) __builtin_prefetch(state.F.data() + k * state.stride + ahead + line, 1, 3);
        }
        const std::uint32_t inverted =
            kernels::planeStrainBatch(*stressUpdate_, b, static_cast<int>(std::min<std::int64_t>(stressLanes, last - b)),
                                      Fnew + (b - first), chunkStride_, state, ap + (b - first), chunkStride_, t_.data());
        // The particles of the lanes that inverted (rare): the bond's owner.
        for (int c = 0; inverted != 0 && c < stressLanes; ++c) {
            if (!(inverted >> c & 1u)) continue;
            while (families_.offsets[owner + 1] <= b + c) ++owner;
            invertedFlag_[owner] = 1;
        }
    }
    for (std::size_t A = A0; A < A1; ++A)
        if (live[A - A0]) forceStatesFromStress(A, pairBlockOf(A, scratch), ap + (families_.offsets[A] - first), chunkStride_);
}

template <int Dim> auto BondAssociatedModel<Dim>::forceDensity(std::size_t A) const -> Vec
{
    if (properties_.forceState == PeridynamicProperties::ForceState::variational) {
        // f_A V_A = -d(energy)/dx_A = sum_B (t_A<xi_AB> - t_B<xi_BA>), in four partial sums (one
        // chain of additions waited on their latency), in a fixed order: the same bits for any
        // number of threads.
        const std::int64_t first = families_.offsets[A], last = families_.offsets[A + 1];
        Vec partial[4] = {Vec::Zero(), Vec::Zero(), Vec::Zero(), Vec::Zero()};
        std::int64_t b = first;
        for (; b + 4 <= last; b += 4)
            for (int k = 0; k < 4; ++k) partial[k] += t_[b + k] - t_[families_.reverse[b + k]];
        for (int k = 0; b < last; ++b, ++k) partial[k] += t_[b] - t_[families_.reverse[b]];
        return ((partial[0] + partial[1]) + (partial[2] + partial[3])) * inverseVolume_[A];
    }
    Vec sum = Vec::Zero();
    for (std::int64_t b = families_.offsets[A]; b < families_.offsets[A + 1]; ++b)
        sum += (t_[b] - t_[families_.reverse[b]]) * bondVolume_[b]; // eq. 2
    return sum;
}

template <int Dim> std::size_t BondAssociatedModel<Dim>::particleScratchSize() const
{
    const std::size_t maxPad = padded(maxFamily_);
    // (Room for a block built on the fly: all of them without precomputed blocks, and those of
    // particles rebuilt beyond pairStorageLimit with pairStorage auto.)
    const bool onTheFly = !precomputed_ || properties_.pairStorage == PeridynamicProperties::PairStorage::automatic;
    return (Dim * Dim + Dim) * maxPad + 2 * Dim * Dim * (maxPad + stressLanes) + (onTheFly ? blockSize(maxFamily_) : 0);
}

template <int Dim> std::size_t BondAssociatedModel<Dim>::scratchSize() const
{
    return particleScratchSize() + 2 * Dim * Dim * chunkStride_;
}

template <int Dim> bool BondAssociatedModel<Dim>::flatStressUpdate(bool update) const
{
    return Dim == 2 && update && precomputed_ && properties_.forceState == PeridynamicProperties::ForceState::variational;
}

template <int Dim>
std::pair<std::size_t, std::size_t> BondAssociatedModel<Dim>::threadParticles(int thread, int nThreads) const
{
    const std::size_t n = nParticles();
    if (!flatStressUpdate(true) || static_cast<std::int64_t>(n) < parallelThreshold) return Base::threadParticles(thread, nThreads);
    const auto [c0, c1] = chunkScheduler_.plannedRange(nChunks(), nThreads, thread);
    return {std::min<std::size_t>(n, c0 * chunkParticles), std::min<std::size_t>(n, c1 * chunkParticles)};
}

template <int Dim>
void BondAssociatedModel<Dim>::runKernel(const std::vector<Vec>& x, BondState<Dim>& state, bool update)
{
    scratch_.prepare();
    const std::int64_t n = static_cast<std::int64_t>(nParticles());
    bool anyInverted = false;
#pragma omp parallel reduction(|| : anyInverted) if (n >= parallelThreshold)
    {
        double* scratch = scratch_.mine(scratchSize()).data();
        if (flatStressUpdate(update)) {
            // The same chunks on the same thread from step to step, as far as the balance allows.
#pragma omp single
            chunkScheduler_.reset(nChunks(), omp_get_num_threads());
            const int thread = omp_get_thread_num();
            for (std::int64_t c = 0; chunkScheduler_.next(thread, c);) {
                const std::size_t A0 = c * chunkParticles, A1 = std::min<std::size_t>(n, A0 + chunkParticles);
                planeStrainChunk(A0, A1, x, state, scratch);
                for (std::size_t A = A0; A < A1; ++A) anyInverted = anyInverted || invertedFlag_[A];
            }
        } else {
#pragma omp for schedule(dynamic, 32)
            for (std::int64_t k = 0; k < n; ++k) {
                const std::size_t A = kernelOrder_[k];
                bool inverted = false;
                bondForceStates(A, x, state, update, scratch, inverted);
                invertedFlag_[A] = inverted;
                anyInverted = anyInverted || inverted;
            }
        }
    }
    invertedParticles_.clear();
    if (anyInverted)
        for (std::int64_t A = 0; A < n; ++A)
            if (invertedFlag_[A]) invertedParticles_.push_back(static_cast<std::size_t>(A));
}

template <int Dim>
void BondAssociatedModel<Dim>::recomputeForceStates(const std::vector<Vec>& x, BondState<Dim>& state,
                                                    const std::vector<std::size_t>& particles)
{
    scratch_.prepare();
    const std::int64_t m = static_cast<std::int64_t>(particles.size());
#pragma omp parallel if (m >= 256)
    {
        double* scratch = scratch_.mine(scratchSize()).data();
#pragma omp for schedule(dynamic, 16)
        for (std::int64_t k = 0; k < m; ++k) {
            bool inverted = false;
            bondForceStates(particles[k], x, state, false, scratch, inverted);
            invertedFlag_[particles[k]] = inverted;
        }
    }
    invertedParticles_.clear();
    for (const std::size_t A : particles)
        if (invertedFlag_[A]) invertedParticles_.push_back(A);
}

template <int Dim> void BondAssociatedModel<Dim>::throwIfInverted() const
{
    if (invertedParticles_.empty()) return;
    const std::size_t A = invertedParticles_.front();
    std::ostringstream os;
    os << invertedParticles_.size() << " particle(s), the first at (" << X_[A].transpose()
       << "), have a bond with det F_xi <= 0 (the material has inverted): reduce deltaT or the loading, or turn "
          "particleFailure on in constant/peridynamicProperties";
    throw Error(os.str());
}

template <int Dim>
void BondAssociatedModel<Dim>::computeForces(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f)
{
    runKernel(x, state, true);
    throwIfInverted();
    gatherForces(f);
}

template <int Dim>
void BondAssociatedModel<Dim>::forcesFromStress(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f)
{
    runKernel(x, state, false);
    throwIfInverted();
    gatherForces(f);
}

template <int Dim>
void BondAssociatedModel<Dim>::linearisedForceStates(std::size_t A, const std::vector<Vec>& x, double lambda, double mu,
                                                     double* scratch) const
{
    const std::int64_t o = families_.offsets[A];
    const int n = families_.familySize(A);
    if (!anyIntactBond(A, intactRef_)) {
        for (int k = 0; k < n; ++k) t_[o + k].setZero();
        return;
    }
    const auto [F, ap, fs] = bondRows(scratch);
    const double* block = pairBlockOf(A, scratch);
    deformationGradients(A, x, block, scratch, F, fs);
    const bool variational = properties_.forceState == PeridynamicProperties::ForceState::variational;
#pragma omp simd
    for (int k = 0; k < n; ++k) {
        // eps = sym(F - I), sigma = lambda tr(eps) I + 2 mu eps (in plane strain the in-plane block).
        double trace = 0.0;
        for (int i = 0; i < Dim; ++i) trace += F[(i * Dim + i) * fs + k] - 1.0;
        const double live = intactRef_[o + k] ? 1.0 : 0.0;
        for (int i = 0; i < Dim; ++i)
            for (int j = 0; j < Dim; ++j) {
                const double eps = 0.5 * (F[(i * Dim + j) * fs + k] + F[(j * Dim + i) * fs + k]) - (i == j ? 1.0 : 0.0);
                ap[(i * Dim + j) * fs + k] = live * (2.0 * mu * eps + (i == j ? lambda * trace : 0.0));
            }
    }
    if (variational) {
        forceStatesFromStress(A, block, ap, fs);
        return;
    }
    for (int k = 0; k < n; ++k) {
        Mat P;
        for (int i = 0; i < Dim; ++i)
            for (int j = 0; j < Dim; ++j) P(i, j) = ap[(i * Dim + j) * fs + k];
        t_[o + k] = P * m_[shapeOffset_[A] + k]; // eq. 10
    }
}

template <int Dim> bool BondAssociatedModel<Dim>::linearisedForces(const std::vector<Vec>& x, std::vector<Vec>& f)
{
    // The stable-time-step estimate's force evaluations held a bond state as large as the
    // solver's (stress and F of every bond) beside it: the peak of the start-up's memory.
    scratch_.prepare();
    const double mu = material_.shearModulus(), lambda = material_.bulkModulus() - 2.0 * mu / 3.0;
    const std::int64_t n = static_cast<std::int64_t>(nParticles());
#pragma omp parallel if (n >= parallelThreshold)
    {
        double* scratch = scratch_.mine(scratchSize()).data();
#pragma omp for schedule(dynamic, 32)
        for (std::int64_t k = 0; k < n; ++k) linearisedForceStates(kernelOrder_[k], x, lambda, mu, scratch);
    }
    gatherForces(f);
    return true;
}

template <int Dim> std::vector<SymmTensor> BondAssociatedModel<Dim>::averageStress(const BondState<Dim>& state) const
{
    return this->meanIntactBondStress(state);
}

template <int Dim> std::string BondAssociatedModel<Dim>::storageSummary() const
{
    std::ostringstream os;
    os << nPairs() << " bond pairs (";
    if (precomputed_)
        os << nUniqueBlocks() << " distinct neighbourhoods, " << std::fixed << std::setprecision(1)
           << static_cast<double>(pairBytes()) / double(std::size_t{1} << 20) << " MiB precomputed)";
    else
        os << "computed on the fly)";
    return os.str();
}

template <int Dim> std::vector<ModelArray> BondAssociatedModel<Dim>::arrays() const
{
    auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    auto out = Base::referenceArrays();
    const std::vector<ModelArray> own{{"reference-data offsets", bytes(shapeOffset_)},
                                      {"private reference-data flags", bytes(privateShape_)},
                                      {"K_xi^-1", bytes(Kinv_)},
                                      {"force-state vectors m", bytes(m_)},
                                      {"energy shares alpha", bytes(alpha_)},
                                      {"inverse volumes", bytes(inverseVolume_)},
                                      {"reference intact flags", bytes(intactRef_)},
                                      {"pair-block offsets", bytes(pairOffset_)},
                                      {"pair-block owners", bytes(blockOwner_)},
                                      {"pair blocks", bytes(blocks_)},
                                      {"private-block flags", bytes(privateBlock_)},
                                      {"inverted flags", bytes(invertedFlag_)},
                                      {"force states t", bytes(t_)},
                                      {"threads' scratch", scratch_.bytes()}};
    out.insert(out.end(), own.begin(), own.end());
    return out;
}

template class BondAssociatedModel<2>;
template class BondAssociatedModel<3>;

namespace {
template <int Dim>
std::unique_ptr<PeridynamicModel<Dim>> makeBondAssociated(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                                          const ConstitutiveModel& material)
{
    if (properties.implementation == PeridynamicProperties::Implementation::reference)
        return std::make_unique<ReferenceBondAssociatedModel<Dim>>(cloud, properties, material);
    return std::make_unique<BondAssociatedModel<Dim>>(cloud, properties, material);
}
const std::string bondAssociatedSummary = "one deformation gradient per bond (section 2.2, eq. 12-15), the default";
const bool registered2 = PeridynamicModelRegistry<2>::add("bondAssociated", bondAssociatedSummary, makeBondAssociated<2>);
const bool registered3 = PeridynamicModelRegistry<3>::add("bondAssociated", bondAssociatedSummary, makeBondAssociated<3>);
} // namespace

} // namespace periSlide
