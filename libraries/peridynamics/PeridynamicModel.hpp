#pragma once
// What the explicit solver needs of a peridynamic model: the families, the per-bond state, one
// step's force states (updateBonds) and the force density gathered per particle (forceDensity),
// and the per-particle output. Two models implement it, chosen by name, `formulation` in
// constant/peridynamicProperties (makePeridynamicModel, PeridynamicModelRegistry):
//   bondAssociated  BondAssociatedModel: one F per bond (eq. 12-15), the default; with
//                   `implementation reference` ReferenceBondAssociatedModel instead, the same
//                   physics written plainly bond by bond (peridynamics/reference/);
//   correspondence  ClassicCorrespondenceModel: one F per particle (eq. 5-7) with a zero-energy
//                   stabilisation chosen by name (CorrespondenceStabilisation).
// A new formulation is one new file (its class, or a registration beside it) with
//     const bool registered2 = PeridynamicModelRegistry<2>::add("name", "one line", make<2>);   // and <3>
// make<Dim>(cloud, properties, material) returning a std::unique_ptr<PeridynamicModel<Dim>>.
// The solver calls through this interface (one virtual call per particle and step, no change of
// any arithmetic), so the bond-associated path gives the same bits as when it was called directly.

#include "constitutive/ConstitutiveModel.hpp"
#include "core/Field.hpp"
#include "core/Registry.hpp"
#include "particles/ParticleCloud.hpp"
#include "peridynamics/BondState.hpp"
#include "peridynamics/Families.hpp"
#include "peridynamics/PeridynamicProperties.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace periSlide {

/// One array a model holds, for the memory report (pdBenchmark): its name and the bytes it holds
/// (the vector's capacity).
struct ModelArray {
    std::string name;
    std::size_t bytes = 0;
};

template <int Dim> class PeridynamicModel {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Mat = Eigen::Matrix<double, Dim, Dim>;

    virtual ~PeridynamicModel() = default;

    virtual std::size_t nParticles() const = 0;
    virtual std::size_t nBonds() const = 0;
    virtual const Families& families() const = 0;
    virtual const std::vector<Vec>& referencePositions() const = 0;
    virtual const std::vector<double>& volumes() const = 0;
    virtual const ConstitutiveModel& material() const = 0;

    /// A fresh state: zero stress, initial internal variables, F = I, all bonds intact.
    virtual BondState<Dim> initialState() const = 0;
    /// The same values in a state of this model, without allocating (its rows keep their size).
    virtual void resetState(BondState<Dim>& state) const = 0;
    /// One step: new deformation gradients from x, stress update from state.F (eq. 37-46), force
    /// states, and the internal force density f (N/m^3) of every particle.
    virtual void computeForces(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f) = 0;
    /// The first half of computeForces: deformation gradients, stress update and force states.
    virtual void updateBonds(const std::vector<Vec>& x, BondState<Dim>& state) = 0;
    /// The second half: the force density on particle A from the force states (any thread).
    virtual Vec forceDensity(std::size_t A) const = 0;
    /// The particles [first, last) that thread `thread` of `nThreads` should take in the solver's own
    /// loops over the particles (the kick, drift and gather): those whose bonds it updates in
    /// updateBonds, as far as the model knows them in advance, so that a particle's data stays on
    /// one core. Any split gives the same results. Default: the equal split of a static schedule.
    virtual std::pair<std::size_t, std::size_t> threadParticles(int thread, int nThreads) const;
    /// Deformation gradients at x into state.F and the force density from the current stresses,
    /// without updating them (start-up, restart).
    virtual void forcesFromStress(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f) = 0;
    /// The force density at x of the body linearised about its unstressed reference configuration
    /// with the material's elastic moduli (sigma = lambda tr(eps) I + 2 mu eps, eps = sym(F_xi - I),
    /// P = sigma), without a bond state: the stable-time-step estimate's force. False (f untouched)
    /// where the model has no such path; the estimate then steps a bond state of its own.
    virtual bool linearisedForces(const std::vector<Vec>& /*x*/, std::vector<Vec>& /*f*/) { return false; }

    /// Per-particle Cauchy stress and damage 1 - intact/initial bonds.
    virtual std::vector<SymmTensor> averageStress(const BondState<Dim>& state) const = 0;
    virtual std::vector<double> damage(const BondState<Dim>& state) const = 0;
    /// The share of bond `bond` (one of particle A's) in A's stored energy (sums to 1 over a family).
    virtual double energyShare(std::size_t A, std::size_t bond) const = 0;

    /// Integrate the bonds' stresses with `model` instead of the material (nullptr: the material
    /// again), e.g. its elastic part in an elasticOnly geostatic stage. The bonds keep the
    /// material's internal variables, which `model` must leave alone.
    virtual void useStressUpdate(const ConstitutiveModel* model) = 0;

    /// Failure (section 2.3), where the model supports it (the bond-associated one): after
    /// updateBonds, the particles with a bond of det F_xi <= 0 (updateBonds does not throw there;
    /// computeForces and forcesFromStress do); rebuildReference(A, intact) recomputes A's K_xi and
    /// pair data from the intact flags and returns false when the K_xi of an intact bond is singular
    /// (too few intact bonds left: particle failure); recomputeForceStates(x, state, particles)
    /// then stores the F_xi of those particles at x with their new reference and recomputes their
    /// force states from the stresses they have (no stress update; invertedParticles() then lists
    /// those of them with an inverted bond).
    virtual bool supportsFailure() const { return false; }
    /// An Error naming the inverted particles of the last updateBonds, if there are any.
    virtual void throwIfInverted() const {}
    virtual const std::vector<std::size_t>& invertedParticles() const;
    virtual bool rebuildReference(std::size_t A, const std::vector<std::uint8_t>& intact);
    virtual void recomputeForceStates(const std::vector<Vec>& x, BondState<Dim>& state, const std::vector<std::size_t>& particles);

    /// One line on the model's reference data (storage, stabilisation) for the solver's log.
    virtual std::string storageSummary() const = 0;
    /// Bond-associated only (0 / false for the classic model): the precomputed pair blocks.
    virtual bool pairsPrecomputed() const { return false; }
    virtual std::size_t pairBytes() const { return 0; }
    virtual std::size_t nPairs() const { return 0; }
    virtual std::size_t nUniqueBlocks() const { return 0; }
    /// The model's arrays (reference data, pair blocks, work arrays) and their bytes; empty where
    /// the model does not list them. The per-bond state is the solver's (BondState::bytes).
    virtual std::vector<ModelArray> arrays() const { return {}; }
};

/// The formulations by name (the tables in PeridynamicModel.cpp, so that one registered by another
/// library or a test is seen by the solver).
template <int Dim>
using PeridynamicModelRegistry = Registry<PeridynamicModel<Dim>, const ParticleCloud&, const PeridynamicProperties&, const ConstitutiveModel&>;
extern template class Registry<PeridynamicModel<2>, const ParticleCloud&, const PeridynamicProperties&, const ConstitutiveModel&>;
extern template class Registry<PeridynamicModel<3>, const ParticleCloud&, const PeridynamicProperties&, const ConstitutiveModel&>;

/// The model of properties.formulation; an unknown name is an InputError listing the known ones.
template <int Dim>
std::unique_ptr<PeridynamicModel<Dim>> makePeridynamicModel(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                                            const ConstitutiveModel& material);

extern template class PeridynamicModel<2>;
extern template class PeridynamicModel<3>;

} // namespace periSlide
