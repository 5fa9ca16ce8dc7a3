#pragma once
// The bond-associated correspondence model (sections 2.1-2.2), templated on the dimension
// (2 = plane strain, 3 = 3D): the fast implementation (`implementation fast`, the default). This
// file and its .cpp are the algorithm; the vectorised pieces are in kernels/ (the pair products,
// the 2D stress update in batches), and the same equations written plainly, bond by bond, are
// reference/ReferenceBondAssociatedModel (`implementation reference`), against which the tests
// check this one (doc/implementation.md says where each equation lives).
//
// Reference configuration (computed once, contiguous, per distinct neighbourhood of n bonds):
//   K_xi^-1 of each bond, eq. 15 with the biased weights omega_xi(xi, xi') of eq. 12;
//   the "pair block" of the weights W(xi, xi') = omega_xi(xi, xi') V' (n x n doubles, stored in
//   both orders), K_xi^-1, xi and the energy share alpha_xi of the bonds, so that
//   N_xi = sum_xi' W(xi, xi') Y<xi'> (x) xi' (eq. 14) is one stream of fused multiply-adds over the
//   family in the time loop (one weight loaded per Dim^2 of them) and F_xi = N_xi K_xi^-1 (eq. 13);
//   the force-state vector m_xi with T<xi> = P_xi m_xi (eq. 10; see PeridynamicProperties for the
//   normalisation).
// Time loop (computeForces): F_xi at the new positions, the Hughes-Winget stress update of every
// bond from F_n to F_n+1 (constitutive/HughesWinget.hpp; with the variational force state in
// batches of bonds, kernels/PlaneStrainStressUpdate.hpp in 2D, kernels/StressUpdate3D.hpp in 3D),
// P = J sigma F^-T, and the force states:
//  - variational (default): the forces are minus the gradient of the stored energy
//    sum_A V_A sum_xi alpha_xi W(F_xi) (alpha_xi = V_xi / sum V, work conjugate P_xi : dF_xi), so
//    t_A<xi'> = V_A sum_xi alpha_xi P_xi dF_xi/dY<xi'> = V_A [sum_xi W(xi, xi') alpha_xi P_xi K_xi^-1] xi'
//    and f_A V_A = sum_B (t_A<xi_AB> - t_B<xi_BA>).
//    Energy is conserved and the stiffness symmetric;
//  - bondStress: eq. 10 as printed, T<xi> = omega P_xi m_xi with only the bond's own stress, and
//    f_A = sum_B (T_A<xi_AB> - T_B<xi_BA>) V_B (eq. 2). Its stiffness is not symmetric: an
//    undamped free block gains energy and blows up within 10^4 steps (see the energy test), so it
//    is kept only for comparison.
// No thread adds into another particle's data, so the result does not depend on the thread count.
//
// Failure (section 2.3, driven by MaterialFailure): `intact` is one flag per bond. A broken bond
// gets zero volume in K_xi, N_xi and the normalisation of its particle alike (updateReference(A)
// recomputes them), and carries no force state; a particle whose intact bonds no longer span the
// plane (K_xi singular) or that inverts (det F_xi <= 0) loses all its bonds.

#include "constitutive/ConstitutiveModel.hpp"
#include "parallel/AffinityScheduler.hpp"
#include "particles/ParticleCloud.hpp"
#include "peridynamics/Families.hpp"
#include "peridynamics/CorrespondenceModelBase.hpp"
#include "peridynamics/PerThreadScratch.hpp"
#include "peridynamics/PeridynamicProperties.hpp"
#include "peridynamics/kernels/PairProduct.hpp"
#include "peridynamics/kernels/PlaneStrainStressUpdate.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace periSlide {

template <int Dim> class BondAssociatedModel final : public CorrespondenceModelBase<Dim> {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Mat = Eigen::Matrix<double, Dim, Dim>;
    using Base = CorrespondenceModelBase<Dim>;
    using Base::nParticles, Base::nBonds;

    BondAssociatedModel(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                        const ConstitutiveModel& material);

    bool pairsPrecomputed() const override { return precomputed_; }
    /// Bytes held for the precomputed pair blocks (0 when computed on the fly).
    std::size_t pairBytes() const override { return blocks_.capacity() * sizeof(double); }
    std::size_t nPairs() const override { return nPairs_; }
    /// Distinct neighbourhood configurations (pair blocks) after sharing identical ones.
    std::size_t nUniqueBlocks() const override { return nUniqueBlocks_; }
    /// Particles rebuilt after failure whose blocks are built on the fly, as the precomputed ones
    /// reached pairStorageLimit.
    std::size_t nBlocksOnTheFly() const;
    std::string storageSummary() const override;
    std::vector<ModelArray> arrays() const override;



    /// One step: new F_xi from x, stress update from state.F (eq. 37-46), force states and the
    /// internal force density f (N/m^3) of every particle. Throws if a bond inverts (det F <= 0).
    void computeForces(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f) override;

    /// The first half of computeForces: new F_xi, stress update and force states of every bond.
    void updateBonds(const std::vector<Vec>& x, BondState<Dim>& state) override { runKernel(x, state, true); }
    /// The second half: the force density on particle A from the force states (any thread).
    Vec forceDensity(std::size_t A) const override;
    /// The particles of the chunks the stress update's scheduler plans for the thread (2D
    /// variational kernel), else the equal split.
    std::pair<std::size_t, std::size_t> threadParticles(int thread, int nThreads) const override;

    /// F_xi at positions x into state.F and the force density from the current stresses, without
    /// updating them (start-up, restart).
    void forcesFromStress(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f) override;
    /// The linearised elastic force density (PeridynamicModel::linearisedForces), both force states.
    bool linearisedForces(const std::vector<Vec>& x, std::vector<Vec>& f) override;

    /// Per-particle average over intact bonds of the Cauchy stress.
    std::vector<SymmTensor> averageStress(const BondState<Dim>& state) const override;

    /// The share alpha_xi = V_xi / sum V of a bond in its particle's stored energy.
    double energyShare(std::size_t A, std::size_t bond) const override
    {
        return alpha_[shapeOffset_[A] + static_cast<std::int64_t>(bond) - families_.offsets[A]];
    }

    /// Recompute K_xi^-1, the pair block and m of particle A from the intact flags (bond failure);
    /// throws when the K_xi of an intact bond is singular.
    void updateReference(std::size_t A, const std::vector<std::uint8_t>& intact);

    bool supportsFailure() const override { return true; }
    void throwIfInverted() const override;
    const std::vector<std::size_t>& invertedParticles() const override { return invertedParticles_; }
    bool rebuildReference(std::size_t A, const std::vector<std::uint8_t>& intact) override;
    void recomputeForceStates(const std::vector<Vec>& x, BondState<Dim>& state, const std::vector<std::size_t>& particles) override;

    /// Eq. 12, the biased weight of bond (length L, direction u) for the neighbour (L2, u2).
    double biasedWeight(double L, const Vec& u, double L2, const Vec& u2) const;

private:
    using Base::material_, Base::stressUpdate_, Base::properties_, Base::X_, Base::volume_, Base::families_, Base::bondVolume_,
        Base::influence_, Base::maxFamily_, Base::gatherForces;
    // The widths of the fast kernels (kernels/): bonds per vector of the pair products, vectors
    // per pass, and bonds per stress batch.
    static constexpr int lanes = kernels::pairLanes;
    static constexpr int groups = kernels::pairGroups<Dim>;
    static constexpr int passLanes = groups * lanes;
    static constexpr int stressLanes = kernels::stressLanes;
    static constexpr int maxInternalVariables = kernels::maxInternalVariables;
    // Rows padded to whole vectors (a pass takes as many of them as it reaches, up to `groups`).
    static int padded(int n) { return (n + lanes - 1) / lanes * lanes; }
    void computeShapeTensors(std::size_t A, const std::vector<std::uint8_t>& intact);
    // Doubles of the pair block of a particle with n bonds: W in both orders (2 n nPad), K_xi^-1
    // (Dim^2 nPad), xi (Dim nPad) and alpha (nPad), each row zero-padded to nPad.
    static std::size_t blockSize(int n) { return static_cast<std::size_t>(2 * n + Dim * Dim + Dim + 1) * padded(n); }
    // The most bytes of stored blocks: pairStorageLimit with pairStorage auto, else no limit.
    std::size_t pairLimitBytes() const;
    void buildPairBlock(std::size_t A, double* block) const;
    // The block of A (precomputed, or built into the end of A's part of the thread's scratch: twice
    // a step in the 2D chunks, for F and for the force states, O(n^2) exponentials each time).
    const double* pairBlockOf(std::size_t A, double* scratch) const;
    bool anyIntactBond(std::size_t A, const std::vector<std::uint8_t>& intact) const;
    // The rows of bondForceStates' scratch after deformationGradients' own: F_xi, then P_xi (later
    // alpha_xi P_xi K_xi^-1), Dim^2 rows each, `stride` >= nPad + stressLanes apart (the stress update
    // reads and writes whole vectors of lanes).
    struct BondRows {
        double* F;
        double* ap;
        std::size_t stride;
    };
    BondRows bondRows(double* scratch) const;
    // linearisedForces for A's bonds: F_xi at x, the linear elastic P, the force states into t_.
    void linearisedForceStates(std::size_t A, const std::vector<Vec>& x, double lambda, double mu, double* scratch) const;
    // F_xi of A's bonds at x (eq. 13-14) into F[ij * stride + k] (and up to the padding of A's rows).
    void deformationGradients(std::size_t A, const std::vector<Vec>& x, const double* block, double* scratch, double* F,
                              std::size_t stride) const;
    // The variational force states t_ of A's bonds from P of its bonds at ap[ij * apStride + k]
    // (overwritten with alpha P K^-1, alpha from the block).
    void forceStatesFromStress(std::size_t A, const double* block, double* ap, std::size_t apStride) const;
    // One particle: F_xi, the stress update (with `update`) and the force states.
    void bondForceStates(std::size_t A, const std::vector<Vec>& x, BondState<Dim>& state, bool update, double* scratch,
                         bool& inverted) const;
    // The particles A0..A1 (at most chunkParticles) of a 2D variational update, their bonds' stress
    // update in one flat sweep; sets invertedFlag_ of them.
    void planeStrainChunk(std::size_t A0, std::size_t A1, const std::vector<Vec>& x, BondState<Dim>& state, double* scratch);
    // Computes F_xi (and with `update` the stresses) and the force states; collects the particles
    // with an inverted bond into invertedParticles_.
    void runKernel(const std::vector<Vec>& x, BondState<Dim>& state, bool update);
    bool flatStressUpdate(bool update) const;
    std::int64_t nChunks() const { return (static_cast<std::int64_t>(nParticles()) + chunkParticles - 1) / chunkParticles; }
    std::size_t particleScratchSize() const; // doubles of bondForceStates' scratch
    std::size_t scratchSize() const;         // per thread, with planeStrainChunk's buffers
    static constexpr int chunkParticles = 32;
    AffinityScheduler chunkScheduler_;
    std::size_t chunkStride_ = 0; // bonds of the largest chunk of particles, plus room for a whole last batch

    // The reference data of the bonds, once per distinct neighbourhood as the pair blocks (and
    // also when those are built on the fly): bond k of particle A at shapeOffset_[A] + k. A particle
    // whose bonds change gets a slot of its own (privateShape_), so that its sharers keep theirs.
    std::vector<std::int64_t> shapeOffset_; // per particle
    std::vector<std::uint8_t> privateShape_; // per particle
    std::vector<Mat> Kinv_;               // K_xi^-1
    std::vector<Vec> m_;                  // force-state vector (eq. 10 form)
    std::vector<double> alpha_;           // energy share V_B / sum V (variational form)
    std::vector<double> inverseVolume_;   // 1 / V_A per particle (the force gather multiplies)
    std::vector<std::uint8_t> intactRef_; // the flags the reference data were built with
    std::vector<std::int64_t> pairOffset_;  // per particle: start of its (possibly shared) block
    std::vector<std::size_t> blockOwner_;   // per particle: the particle whose block it uses
    std::size_t nUniqueBlocks_ = 0;
    std::vector<double> blocks_;            // the pair blocks (buildPairBlock)
    std::size_t nPairs_ = 0;
    std::vector<std::uint8_t> privateBlock_; // per particle: its block is its own (rebuilt after failure)
    // The order in which the 3D kernel takes the particles: within windows of consecutive particles,
    // the sharers of a block one after the other, so that a block is read from memory once per
    // window rather than once per particle (a thin 3D slope has hundreds of distinct blocks, next
    // to each other in space, each too large to stay in cache from one sharer to the next).
    std::vector<std::size_t> kernelOrder_;
    static constexpr std::size_t orderWindow = 4096;
    std::vector<std::uint8_t> invertedFlag_;   // per particle, written by the thread that updates it
    std::vector<std::size_t> invertedParticles_;
    bool precomputed_ = true;
    mutable std::vector<Vec> t_;          // force state per bond (time-loop work array)
    PerThreadScratch<double> scratch_; // scratchSize() doubles a thread
};

extern template class BondAssociatedModel<2>;
extern template class BondAssociatedModel<3>;

} // namespace periSlide
