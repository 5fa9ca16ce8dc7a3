#include "constitutive/LinearElastic.hpp"

#include <sstream>

namespace periSlide {

namespace {
const ConstitutiveModelRegistration registration("linearElastic",
                                                 [](const Dictionary& d) { return std::make_unique<LinearElastic>(d); });

double positive(const Dictionary& d, const std::string& key) { return d.get<double>(key, Range::positive()); }
} // namespace

LinearElastic::LinearElastic(double rho, double E, double nu)
    : rho_(rho), E_(E), nu_(nu), lambda_(E * nu / ((1 + nu) * (1 - 2 * nu))), mu_(E / (2 * (1 + nu)))
{
    if (!(rho > 0) || !(E > 0) || !(nu > -1 && nu < 0.5))
        throw Error("linearElastic: need rho > 0, E > 0 and -1 < nu < 0.5");
}

LinearElastic::LinearElastic(const Dictionary& d)
    : LinearElastic(positive(d, "rho"), positive(d, "E"), d.get<double>("nu", Range::inRange(-1, 0.5).openBelow().openAbove()))
{
}

void LinearElastic::integrate(const Eigen::Matrix3d& gamma, Eigen::Matrix3d& stress, InternalVariables /*q*/) const
{
    // Eq. 43-44 with D^e isotropic: Delta sigma = lambda tr(gamma) I + 2 mu gamma.
    stress += 2.0 * mu_ * gamma;
    stress.diagonal().array() += lambda_ * gamma.trace();
}

void LinearElastic::integrate(const Batch& b) const
{
    // The same update, all lanes at once (lanes past count hold padding and are ignored); in plane
    // strain without the out-of-plane rows (zero).
    if (b.planeStrain) {
        // (Written out: a loop over the rows {0, 1, 3} inside this one did not vectorise.)
#pragma omp simd
        for (int c = 0; c < b.width; ++c) {
            const double exx = b.strainIncrement[0][c], exy = b.strainIncrement[1][c], eyy = b.strainIncrement[3][c];
            const double trace = exx + eyy;
            b.stress[0][c] = (b.stress[0][c] + 2.0 * mu_ * exx) + lambda_ * trace;
            b.stress[1][c] += 2.0 * mu_ * exy;
            b.stress[3][c] = (b.stress[3][c] + 2.0 * mu_ * eyy) + lambda_ * trace;
            b.stress[5][c] += lambda_ * trace;
        }
        return;
    }
#pragma omp simd
    for (int c = 0; c < b.width; ++c) {
        const double trace = b.strainIncrement[0][c] + b.strainIncrement[3][c] + b.strainIncrement[5][c];
        for (int k = 0; k < 6; ++k) b.stress[k][c] += 2.0 * mu_ * b.strainIncrement[k][c];
        b.stress[0][c] += lambda_ * trace;
        b.stress[3][c] += lambda_ * trace;
        b.stress[5][c] += lambda_ * trace;
    }
}

std::string LinearElastic::describe() const
{
    std::ostringstream os;
    os << "linearElastic: rho " << rho_ << " kg/m^3, E " << E_ << " Pa, nu " << nu_ << " (K " << bulkModulus()
       << " Pa, G " << mu_ << " Pa, M " << pWaveModulus() << " Pa)";
    return os.str();
}

} // namespace periSlide
