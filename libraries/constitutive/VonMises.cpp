#include "constitutive/VonMises.hpp"

#include <cmath>
#include <sstream>

namespace periSlide {

namespace {
const ConstitutiveModelRegistration registration("vonMises", [](const Dictionary& d) { return std::make_unique<VonMises>(d); });

double positive(const Dictionary& d, const std::string& key)
{
    const double x = d.get<double>(key);
    if (!(x > 0)) throw InputError(d.valueLocation(key), "'" + key + "' must be positive, got " + formatNumber(x));
    return x;
}
} // namespace

VonMises::VonMises(double rho, double E, double nu, double yieldStress)
    : rho_(rho), E_(E), nu_(nu), yieldStress_(yieldStress), lambda_(E * nu / ((1 + nu) * (1 - 2 * nu))), mu_(E / (2 * (1 + nu)))
{
    if (!(rho > 0) || !(E > 0) || !(nu > -1 && nu < 0.5) || !(yieldStress > 0))
        throw Error("vonMises: need rho > 0, E > 0, -1 < nu < 0.5 and yieldStress > 0");
}

VonMises::VonMises(const Dictionary& d)
    : VonMises(positive(d, "rho"), positive(d, "E"), d.get<double>("nu"), positive(d, "yieldStress"))
{
    if (!(nu_ > -1 && nu_ < 0.5)) throw InputError(d.valueLocation("nu"), "'nu' must lie in (-1, 0.5)");
}

void VonMises::integrate(const Eigen::Matrix3d& gamma, Eigen::Matrix3d& stress, InternalVariables q) const
{
    // Elastic predictor: sigma_tr = sigma_n + lambda tr(gamma) I + 2 mu gamma.
    Eigen::Matrix3d trial = stress + 2.0 * mu_ * gamma;
    trial.diagonal().array() += lambda_ * gamma.trace();
    const double p = trial.trace() / 3.0;
    const Eigen::Matrix3d s = trial - p * Eigen::Matrix3d::Identity();
    const double radius = std::sqrt(2.0 / 3.0) * yieldStress_, sNorm = s.norm();
    if (sNorm <= radius) { // f <= 0: elastic
        stress = trial;
        return;
    }
    // Radial return: d eps^p = dgamma s / ||s||, ||s|| = ||s_tr|| - 2 mu dgamma = radius.
    const double dgamma = (sNorm - radius) / (2.0 * mu_);
    stress = (radius / sNorm) * s;
    stress.diagonal().array() += p;
    q[0] += std::sqrt(2.0 / 3.0) * dgamma;
}

std::string VonMises::describe() const
{
    std::ostringstream os;
    os << "vonMises: rho " << rho_ << " kg/m^3, E " << E_ << " Pa, nu " << nu_ << " (K " << bulkModulus() << " Pa, G " << mu_
       << " Pa), yield stress " << yieldStress_ << " Pa (perfectly plastic)";
    return os.str();
}

} // namespace periSlide
