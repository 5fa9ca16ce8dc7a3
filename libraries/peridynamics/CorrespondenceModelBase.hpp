#pragma once
// What the two correspondence models (BondAssociatedModel, ClassicCorrespondenceModel) share: the
// reference configuration of ReferenceBonds (positions, volumes, families, bond volumes, influence
// function), the material and the model that integrates the stresses (the material, or its
// elastic part in an elasticOnly stage), the fresh per-bond state, the damage, and the gathering of
// the force density over all particles.

#include "peridynamics/PeridynamicModel.hpp"
#include "peridynamics/ReferenceBonds.hpp"

#include <string>
#include <vector>

namespace periSlide {

template <int Dim> class CorrespondenceModelBase : public PeridynamicModel<Dim> {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Mat = Eigen::Matrix<double, Dim, Dim>;

    std::size_t nParticles() const final { return X_.size(); }
    std::size_t nBonds() const final { return families_.nBonds(); }
    const Families& families() const final { return families_; }
    const std::vector<Vec>& referencePositions() const final { return X_; }
    const std::vector<double>& volumes() const final { return volume_; }
    const ConstitutiveModel& material() const final { return material_; }
    void useStressUpdate(const ConstitutiveModel* model) final { stressUpdate_ = model ? model : &material_; }

    /// Zero stress, the material's initial internal variables, F = I, all bonds intact.
    BondState<Dim> initialState() const final;
    void resetState(BondState<Dim>& state) const final;
    /// 1 - intact / initial bonds per particle.
    std::vector<double> damage(const BondState<Dim>& state) const final;

protected:
    /// `model` names the caller in messages.
    CorrespondenceModelBase(const ParticleCloud& cloud, const PeridynamicProperties& properties, const ConstitutiveModel& material,
                            const std::string& model);
    /// f[A] = forceDensity(A) for every particle (each by one thread: any thread count, same bits).
    void gatherForces(std::vector<Vec>& f) const;
    /// The mean Cauchy stress of each particle's intact bonds (the output of the bond-associated
    /// models, fast and reference alike).
    std::vector<SymmTensor> meanIntactBondStress(const BondState<Dim>& state) const;
    /// The arrays of the reference configuration above (positions, volumes, families, bond
    /// volumes, influence), for the models' arrays().
    std::vector<ModelArray> referenceArrays() const;

    const ConstitutiveModel& material_;
    const ConstitutiveModel* stressUpdate_; // material_, or its elastic part in an elasticOnly stage
    PeridynamicProperties properties_;
    std::vector<Vec> X_;
    std::vector<double> volume_;
    Families families_;
    std::vector<double> bondVolume_; // V_B times the partial-volume factor, per bond
    std::vector<double> influence_;  // omega(|xi|) per bond
    int maxFamily_ = 0;
};

extern template class CorrespondenceModelBase<2>;
extern template class CorrespondenceModelBase<3>;

} // namespace periSlide
