#pragma once
// The classic correspondence model (Silling et al. 2007): one deformation gradient per particle,
//   F_A = N_A K_A^-1  (eq. 5-7, ParticleDeformationGradient, influence function by name),
// the particle's stress from F_n to F_n+1 by the Hughes-Winget update (eq. 37-46), P = J sigma F^-T,
// the force state of eq. 10 with the particle's P,
//   T_A<xi> = omega(|xi|) P_A K_A^-1 xi  (+ the stabilisation's force state),
// and the force density of eq. 2, f_A = sum_B (T_A<xi_AB> - T_B<xi_BA>) V_B. This is the gradient
// of sum_A V_A W(F_A): the model is variational (energy conserving) like the bond-associated one,
// but F_A is blind to the zero-energy modes, which a CorrespondenceStabilisation chosen by name
// controls. `formulation correspondence` in constant/peridynamicProperties; for comparison with the
// default bond-associated model.
//
// State: the solver's per-bond BondState, so that restart, output and per-particle material fields
// work unchanged: every bond of particle A holds A's stress, internal variables and F (the first
// bond's are the ones the update reads; all are written identical), and each bond's energy share
// is 1 / (family size).

#include "peridynamics/CorrespondenceStabilisation.hpp"
#include "peridynamics/ParticleDeformationGradient.hpp"
#include "peridynamics/CorrespondenceModelBase.hpp"
#include "peridynamics/PerThreadScratch.hpp"

#include <memory>
#include <optional>

namespace periSlide {

template <int Dim> class ClassicCorrespondenceModel final : public CorrespondenceModelBase<Dim> {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Mat = Eigen::Matrix<double, Dim, Dim>;
    using Base = CorrespondenceModelBase<Dim>;
    using Base::nParticles, Base::nBonds;

    ClassicCorrespondenceModel(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                               const ConstitutiveModel& material);
    ClassicCorrespondenceModel(const ClassicCorrespondenceModel&) = delete; // gradient_ refers to families_
    ClassicCorrespondenceModel& operator=(const ClassicCorrespondenceModel&) = delete;


    void computeForces(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f) override;
    void updateBonds(const std::vector<Vec>& x, BondState<Dim>& state) override { runKernel(x, state, true); }
    Vec forceDensity(std::size_t A) const override;
    void forcesFromStress(const std::vector<Vec>& x, BondState<Dim>& state, std::vector<Vec>& f) override;

    std::vector<SymmTensor> averageStress(const BondState<Dim>& state) const override;
    double energyShare(std::size_t, std::size_t bond) const override { return share_[bond]; }
    std::string storageSummary() const override;

    /// F_A of every particle at x (eq. 5-6).
    void deformationGradients(const std::vector<Vec>& x, std::vector<Mat>& F) const { gradient_->compute(x, F); }
    /// The stabilisation's stored energy sum_A V_A W_s,A at positions x (J per m in 2D, J in 3D).
    double stabilisationEnergy(const std::vector<Vec>& x) const;
    const CorrespondenceStabilisation<Dim>& stabilisation() const { return *stabilisation_; }

private:
    using Base::material_, Base::stressUpdate_, Base::properties_, Base::X_, Base::volume_, Base::families_, Base::bondVolume_,
        Base::influence_, Base::maxFamily_, Base::gatherForces;
    void runKernel(const std::vector<Vec>& x, BondState<Dim>& state, bool update);
    FamilyView<Dim> familyView(std::size_t A, const std::vector<Vec>& x, const Mat& F, std::vector<Vec>& xi,
                               std::vector<Vec>& Y) const;

    std::vector<double> share_;      // 1 / family size, per bond
    double micromodulus_ = 0;        // FamilyView::micromodulus
    std::optional<ParticleDeformationGradient<Dim>> gradient_;
    std::unique_ptr<CorrespondenceStabilisation<Dim>> stabilisation_;
    std::vector<Vec> t_; // force state per bond (time-loop work array)
    PerThreadScratch<Vec> scratch_; // xi and Y of one family
};

extern template class ClassicCorrespondenceModel<2>;
extern template class ClassicCorrespondenceModel<3>;

} // namespace periSlide
