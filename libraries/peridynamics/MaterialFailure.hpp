#pragma once
// Bond and particle failure (section 2.3), applied by the explicit solver after the stress update
// of each step (the step's increment is integrated with the reference the bonds had before):
//  1. every intact bond is tested at the new positions by the bond failure criterion (eq. 16-17,
//     by name: BondFailureCriterion.hpp); a bond that breaks for either of its two particles
//     breaks for both;
//  2. a particle with a bond of det F_xi <= 0 fails (section 2.3);
//  3. every particle that lost a bond has its K_xi and pair data rebuilt from the intact bonds;
//     when the K_xi of an intact bond is singular (too few intact bonds left, section 2.3) the
//     particle fails;
//  4. the rebuilt particles store their F_xi with the new reference and their force states are
//     recomputed from their stresses (a rebuilt particle that now inverts fails in turn).
// A failed particle loses all its bonds (both directions), so its force state is zero and no
// neighbour pulls on it: it moves as a free body under gravity, the ground motion and the ground
// contact. Losing its bonds can fail neighbours in turn; the cascade runs until it stops, in a
// fixed (serial) order, so the result does not depend on the thread count.
//
// constant/peridynamicProperties:
//     bondFailure { type criticalStretch; criticalStretch 0.05; }   // optional: none without it
//     particleFailure true;     // default true; false: an inverted bond stops the run with an error
// Both need formulation bondAssociated (the classic model has one K per particle and no failure).

#include "constitutive/ConstitutiveModel.hpp"
#include "peridynamics/BondFailureCriterion.hpp"
#include "peridynamics/PerThreadScratch.hpp"
#include "peridynamics/PeridynamicModel.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace periSlide {

template <int Dim> class MaterialFailure {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;

    /// `criterion` may be null (particle failure only).
    MaterialFailure(const PeridynamicModel<Dim>& model, std::unique_ptr<BondFailureCriterion> criterion, bool particleFailure);

    /// bondFailure and particleFailure of constant/peridynamicProperties; nothing when neither
    /// applies (the classic model without failure keys).
    static std::optional<MaterialFailure> read(const Dictionary& peridynamicProperties, const PeridynamicProperties& properties,
                                               const PeridynamicModel<Dim>& model);

    struct Events {
        std::int64_t brokenBonds = 0, failedParticles = 0;
        std::int64_t firstFailed = -1; // a particle that failed (the first in index order), or -1
    };
    /// Steps 1-4 above, after model.updateBonds(x, state).
    Events apply(const std::vector<Vec>& x, BondState<Dim>& state, PeridynamicModel<Dim>& model);
    /// Break the given bonds (indices into the families; both directions), e.g. a pre-existing
    /// crack, with steps 3-4; the forces then belong to positions x.
    Events breakBonds(const std::vector<std::int64_t>& bonds, const std::vector<Vec>& x, BondState<Dim>& state,
                      PeridynamicModel<Dim>& model);

    bool particleFailure() const { return particleFailure_; }
    std::string describe() const;

private:
    void failParticle(std::size_t A, BondState<Dim>& state, std::vector<std::size_t>& touched, Events& events) const;
    /// Steps 3-4 for the particles in `queue` and for every particle a failure touches.
    void settle(std::vector<std::size_t> queue, const std::vector<Vec>& x, BondState<Dim>& state, PeridynamicModel<Dim>& model,
                Events& events);

    const Families* families_ = nullptr;
    std::unique_ptr<BondFailureCriterion> criterion_;
    bool particleFailure_ = true;
    std::vector<double> referenceLength_; // |xi| per bond
    std::vector<std::uint8_t> breaks_;    // per bond: the criterion's verdict for this step
    std::vector<std::uint8_t> queued_;    // per particle, for settle()
    PerThreadScratch<double> currentLength_; // |Y| of one family
};

/// Particles with bonds and none of them intact (written as the `failed` field).
template <int Dim> std::vector<double> failedParticles(const Families& families, const BondState<Dim>& state);

extern template class MaterialFailure<2>;
extern template class MaterialFailure<3>;

} // namespace periSlide
