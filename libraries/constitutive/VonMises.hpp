#pragma once
// Von Mises (J2) perfectly plastic solid: linear isotropic elasticity (eq. 43) with the yield
// function f = ||s|| - sqrt(2/3) sigma_y (sigma_y the uniaxial yield stress, s the deviator),
// integrated by the radial return of Wilkins (1964): elastic predictor, and where f > 0 the
// deviator scaled back onto the cylinder, the mean stress unchanged (plastic flow is deviatoric).
// Pressure-insensitive, so not a soil model; it is here as the smallest example of a new material:
// it implements only the scalar integrate() and leaves the batch to ConstitutiveModel's default,
// which the fast 2D kernel then calls (tests/constitutive/VonMisesTest.cpp,
// tests/peridynamics/ScalarOnlyMaterialTest.cpp).
//
// constant/materialProperties:
//     model        vonMises;
//     rho          2500;     // kg/m^3
//     E            30e6;     // Pa
//     nu           0.25;
//     yieldStress  50e3;     // Pa, uniaxial
//
// INTERNAL VARIABLES per bond: 0 equivalentPlasticStrain (-), sqrt(2/3) ||plastic strain||.

#include "constitutive/ConstitutiveModel.hpp"

namespace periSlide {

class VonMises : public ConstitutiveModel {
public:
    VonMises(double rho, double E, double nu, double yieldStress);
    explicit VonMises(const Dictionary& dict);

    std::string type() const override { return "vonMises"; }
    double density() const override { return rho_; }
    double bulkModulus() const override { return E_ / (3.0 * (1.0 - 2.0 * nu_)); }
    double shearModulus() const override { return mu_; }
    double yieldStress() const { return yieldStress_; }

    int nInternalVariables() const override { return 1; }
    std::vector<std::string> internalVariableNames() const override { return {"equivalentPlasticStrain"}; }
    void initialiseInternalVariables(InternalVariables q) const override { q[0] = 0.0; }
    std::vector<std::string> outputVariableNames() const override { return {"equivalentPlasticStrain"}; }

    using ConstitutiveModel::integrate; // the default batch: this scalar update lane by lane
    void integrate(const Eigen::Matrix3d& strainIncrement, Eigen::Matrix3d& stress, InternalVariables q) const override;
    std::string describe() const override;

private:
    double rho_, E_, nu_, yieldStress_, lambda_, mu_;
};

} // namespace periSlide
