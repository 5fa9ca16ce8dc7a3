#pragma once
// Linear isotropic (hypo)elasticity: Delta sigma = D^e : gamma (eq. 43) with Lame constants from
// E and nu; together with the Hughes-Winget rotation it is objective for large rotations.
//
// constant/materialProperties:
//     model linearElastic;
//     rho   2500;     // kg/m^3
//     E     30e6;     // Pa
//     nu    0.25;

#include "constitutive/ConstitutiveModel.hpp"

namespace periSlide {

class LinearElastic : public ConstitutiveModel {
public:
    LinearElastic(double rho, double E, double nu);
    explicit LinearElastic(const Dictionary& dict);

    std::string type() const override { return "linearElastic"; }
    double density() const override { return rho_; }
    double bulkModulus() const override { return E_ / (3.0 * (1.0 - 2.0 * nu_)); }
    double shearModulus() const override { return mu_; }

    void integrate(const Eigen::Matrix3d& strainIncrement, Eigen::Matrix3d& stress, InternalVariables q) const override;
    void integrate(const Batch& batch) const override;
    std::string describe() const override;

private:
    double rho_, E_, nu_, lambda_, mu_;
};

} // namespace periSlide
