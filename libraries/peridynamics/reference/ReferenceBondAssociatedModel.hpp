#pragma once
// The bond-associated correspondence model (sections 2.1-2.3) written plainly, bond by bond, in
// the paper's notation: the readable reference beside the fast BondAssociatedModel, selected with
// `implementation reference;` in constant/peridynamicProperties (the default is `fast`). Both
// compute the same physics, to round-off (tests/peridynamics/ReferenceImplementationTest.cpp); this
// one is slower (O(n^2) per particle with every weight looked up, no vectors, no blocking) and
// meant for reading, checking and extending.
//
// Where each equation is:
//   eq. 12  biased weights omega_xi(xi, xi')                  BiasedWeight.hpp (once, per family)
//   eq. 15  shape tensors K_xi                                ShapeTensor.hpp (once; again after failure)
//   eq. 13-14  N_xi, F_xi = N_xi K_xi^-1                      BondDeformationGradient.hpp (every step)
//   eq. 37-46  Hughes-Winget update, the material's scalar integrate (eq. 43-44 / 32-36)
//                                                             constitutive/HughesWinget.hpp
//   P = J sigma F^-T, eq. 10 and the variational force state  ForceStates.hpp
//   eq. 2   force density                                     ForceDensity.hpp
//
// Failure (section 2.3, driven by MaterialFailure) as in the fast model: a broken bond gets zero
// volume V' in K_xi and N_xi of its particle and in the energy shares and normalisation
// (rebuildReference), carries no force state, and keeps its stress and internal variables; a
// particle whose intact bonds no longer give a regular K_xi, or with an intact bond of
// det F_xi <= 0, is reported to the failure model (invertedParticles).

#include "peridynamics/CorrespondenceModelBase.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace periSlide {

template <int Dim> class ReferenceBondAssociatedModel final : public CorrespondenceModelBase<Dim> {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Mat = Eigen::Matrix<double, Dim, Dim>;
    using Base = CorrespondenceModelBase<Dim>;
    using Base::nParticles, Base::nBonds;

    ReferenceBondAssociatedModel(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                 const ConstitutiveModel& material);

    void computeForces(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f) override;
    void updateBonds(const std::vector<Vec>& x, BondState<Dim>& state) override;
    Vec forceDensity(std::size_t A) const override;
    void forcesFromStress(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f) override;

    std::vector<SymmTensor> averageStress(const BondState<Dim>& state) const override;
    double energyShare(std::size_t, std::size_t bond) const override { return alpha_[bond]; }

    bool supportsFailure() const override { return true; }
    void throwIfInverted() const override;
    const std::vector<std::size_t>& invertedParticles() const override { return invertedParticles_; }
    bool rebuildReference(std::size_t A, const std::vector<std::uint8_t>& intact) override;
    void recomputeForceStates(const std::vector<Vec>& x, BondState<Dim>& state, const std::vector<std::size_t>& particles) override;

    std::string storageSummary() const override;

private:
    using Base::stressUpdate_, Base::properties_, Base::X_, Base::volume_, Base::families_, Base::bondVolume_, Base::influence_;
    // K_xi^-1, m_xi and alpha_xi of A's bonds from the intact flags; throws Error when the K_xi of
    // an intact bond (or S, with the consistent normalisation) is singular.
    void computeReference(std::size_t A, const std::vector<std::uint8_t>& intact);
    // F_xi of A's bonds at x, with `update` their stress update, and their force states; sets
    // `inverted` when an intact bond has det F_xi <= 0.
    void updateParticle(std::size_t A, const std::vector<Vec>& x, BondState<Dim>& state, bool update, bool& inverted);
    // updateParticle for the particles given, invertedParticles_ from them.
    void updateParticles(const std::vector<Vec>& x, BondState<Dim>& state, bool update, const std::vector<std::size_t>& particles);
    std::vector<Vec> referenceBonds(std::size_t A) const; // xi of A's bonds

    std::vector<Eigen::MatrixXd> omega_; // per particle: omega(k, k') = omega_xi_k(xi_k, xi_k') (eq. 12)
    std::vector<double> V_;              // per bond: V' in eq. 14-15 (bondVolume_, zero where broken)
    std::vector<Mat> KInverse_;          // per bond: K_xi^-1 (eq. 15), zero for a broken bond with singular K_xi
    std::vector<Vec> m_;                 // per bond: m_xi of eq. 10 (bondStress)
    std::vector<double> alpha_;          // per bond: energy share V_xi / sum V (variational)
    std::vector<Vec> T_;                 // per bond: the force state of the last update
    std::vector<std::size_t> allParticles_;
    std::vector<std::size_t> invertedParticles_;
};

extern template class ReferenceBondAssociatedModel<2>;
extern template class ReferenceBondAssociatedModel<3>;

} // namespace periSlide
