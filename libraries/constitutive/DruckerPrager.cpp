// Drucker-Prager (DruckerPrager.hpp), the scalar return bond by bond, which is the model: the
// parameters and their checks, the strength of a bond at its plastic strain, and integrate():
//   eq. 32  elastic predictor          sigma_tr = sigma_n + D^e : Delta eps            integrate()
//   eq. 33  yield check                f_tr = ||s_tr|| - (A c_n - B p_tr)             correct()
//   eq. 34  plastic multiplier         dgamma = f_tr / (2 mu + K B B_psi + ...)       plasticReturn() (Newton
//                                      from eq. 34, exact in one step without phi, psi hardening)
//   eq. 35  return                     sigma = sigma_tr - dgamma (K B_psi I + 2 mu n)  plasticReturn()
//   eq. 36  hardening                  c, phi, psi at epsBar_n + sqrt(2/3) dgamma     strengthAt()
// The same return for sixteen bonds at once, in SIMD lanes, is DruckerPragerBatch.cpp (an
// optimisation; a new material needs only this scalar form).

#include "constitutive/DruckerPrager.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace periSlide {

namespace {
const ConstitutiveModelRegistration registration("druckerPrager",
                                                 [](const Dictionary& d) { return std::make_unique<DruckerPrager>(d); });

constexpr double degree = std::numbers::pi / 180.0;
const double sqrtTwoThirds = std::sqrt(2.0 / 3.0); // d epsBar = sqrt(2/3) d gamma (see the header)

/// x(epsBar) = x0 + H epsBar, bounded by the residual in the direction of H, never pushed back past x0.
struct Evolved {
    double value, slope; // the value and d value / d epsBar (0 where the bound is active)
};
Evolved evolve(double x0, double H, double residual, double epsBar)
{
    const double x = x0 + H * epsBar;
    if (H < 0) {
        const double bound = std::min(residual, x0);
        return x > bound ? Evolved{x, H} : Evolved{bound, 0.0};
    }
    if (H > 0) {
        const double bound = std::max(residual, x0);
        return x < bound ? Evolved{x, H} : Evolved{bound, 0.0};
    }
    return {x0, 0.0};
}

/// The value x0 + H epsBar tends to (the residual in the direction of H, never past x0).
double finalValue(double x0, double H, double residual)
{
    if (H < 0) return std::min(residual, x0);
    if (H > 0) return std::max(residual, x0);
    return x0;
}

double dAdAngle(double x, double beta) // d/dx [2 sqrt6 cos x / (3 + beta sin x)]
{
    const double d = 3.0 + beta * std::sin(x);
    return -2.0 * std::sqrt(6.0) * (3.0 * std::sin(x) + beta) / (d * d);
}
double dBdAngle(double x, double beta) // d/dx [2 sqrt6 sin x / (3 + beta sin x)]
{
    const double d = 3.0 + beta * std::sin(x);
    return 6.0 * std::sqrt(6.0) * std::cos(x) / (d * d);
}

// The plane-strain cone (see the header): the potential's coefficient B_g(psi) = sin psi sqrt(6 / (3 +
// sin^2 psi)), and the yield cone's k(phi) = r / (1 + r b sin(phi) / 2), b = B_g(psi0) / 3,
// r = sqrt(2 / (1 - 3 b^2 / 2)), A = k cos phi, B = k sin phi.
double planeStrainPotential(double x)
{
    const double s = std::sin(x);
    return s * std::sqrt(6.0 / (3.0 + s * s));
}
double dPlaneStrainPotential(double x)
{
    const double s = std::sin(x), d = 3.0 + s * s;
    return 3.0 * std::sqrt(6.0) * std::cos(x) / (d * std::sqrt(d));
}
double planeStrainK(double x, double psi0)
{
    const double b = planeStrainPotential(psi0) / 3.0, r = std::sqrt(2.0 / (1.0 - 1.5 * b * b));
    return r / (1.0 + 0.5 * r * b * std::sin(x));
}

/// The most negative Hc (Pa per unit equivalent plastic strain) for which the local return keeps a
/// unique solution: the consistency residual r(dgamma) of plasticReturn has the slope
///   dr/dgamma = -(2 mu + K B(phi) B(psi) + sqrt(2/3) A(phi) Hc)
/// (phi, psi fixed; with the paper's modulus, eq. 34's denominator 2 mu + K B B + Hc_paper A^2), and
/// once that slope is >= 0 r no longer decreases with dgamma: several returns, or none on the cone,
/// satisfy f = 0. Evaluated at the worst angles a bond of the dictionary can reach: phi sampled over
/// [min(phi0, phi_r), max(phi0, phi_r)] and psi at its smallest value (B(psi) grows with psi), each
/// clamped to psi <= phi. Conservative: phi and psi need not reach those values together.
/// (Softening of phi under compression also lowers the slope, by sqrt(2/3) |Hphi| B'(phi) |p|; that
/// depends on the stress and is not checked here.)
double steepestCohesionSoftening(const DruckerPrager::Parameters& p)
{
    const double K = p.E / (3.0 * (1.0 - 2.0 * p.nu)), mu = p.E / (2.0 * (1.0 + p.nu));
    const double phiEnd = finalValue(p.frictionAngle, p.Hphi, p.residualFrictionAngle);
    const double phiLo = std::min(p.frictionAngle, phiEnd), phiHi = std::max(p.frictionAngle, phiEnd);
    const double psiLo = std::min(p.dilationAngle, finalValue(p.dilationAngle, p.Hpsi, p.residualDilationAngle));
    const int samples = phiHi > phiLo ? 361 : 1;
    double smallest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < samples; ++i) {
        const double phi = samples == 1 ? phiLo : phiLo + (phiHi - phiLo) * i / (samples - 1.0);
        const double psi = std::min(psiLo, phi);
        const auto [A, B] = DruckerPrager::yieldCoefficients(p, phi * degree);
        const double Bpsi = DruckerPrager::potentialCoefficient(p, psi * degree);
        smallest = std::min(smallest, (2.0 * mu + K * B * Bpsi) / (sqrtTwoThirds * A));
    }
    return -smallest;
}

double getChecked(const Dictionary& d, const std::string& key, double lo, double hi, bool loOpen, bool hiOpen,
                  const std::string& expected)
{
    const double x = d.get<double>(key);
    const bool ok = (loOpen ? x > lo : x >= lo) && (hiOpen ? x < hi : x <= hi);
    if (!ok)
        throw InputError(d.valueLocation(key), "'" + key + "' must be " + expected + ", got " + formatNumber(x));
    return x;
}

double residualFor(const Dictionary& d, const std::string& modulusKey, double H, const std::string& key, double hi,
                   const std::string& expected)
{
    if (H == 0) {
        if (d.found(key)) d.markUsed(key); // harmless: a residual without a modulus changes nothing
        return 0.0;
    }
    if (!d.found(key))
        throw InputError(d.valueLocation(modulusKey), "'" + modulusKey + "' is non-zero: give '" + key +
                                                          "', the value the property tends to (" + expected + ")");
    return getChecked(d, key, 0.0, hi, false, true, expected);
}
} // namespace

double DruckerPrager::coefficientA(double x, double beta)
{
    return 2.0 * std::sqrt(6.0) * std::cos(x) / (3.0 + beta * std::sin(x));
}

double DruckerPrager::coefficientB(double x, double beta)
{
    return 2.0 * std::sqrt(6.0) * std::sin(x) / (3.0 + beta * std::sin(x));
}

DruckerPrager::Coefficients DruckerPrager::yieldCoefficients(const Parameters& p, double x)
{
    if (p.cone == Cone::corners) return {coefficientA(x, p.beta), coefficientB(x, p.beta)};
    const double k = planeStrainK(x, p.dilationAngle * degree);
    return {k * std::cos(x), k * std::sin(x)};
}

double DruckerPrager::potentialCoefficient(const Parameters& p, double x)
{
    return p.cone == Cone::corners ? coefficientB(x, p.beta) : planeStrainPotential(x);
}

DruckerPrager::Coefficients DruckerPrager::yieldCoefficientSlopes(double x) const
{
    if (par_.cone == Cone::corners) return {dAdAngle(x, par_.beta), dBdAngle(x, par_.beta)};
    // k' = -k^2 b cos(phi) / 2
    const double b = planeStrainPotential(par_.dilationAngle * degree) / 3.0;
    const double k = planeStrainK(x, par_.dilationAngle * degree), dk = -0.5 * k * k * b * std::cos(x);
    return {dk * std::cos(x) - k * std::sin(x), dk * std::sin(x) + k * std::cos(x)};
}

double DruckerPrager::potentialCoefficientSlope(double x) const
{
    return par_.cone == Cone::corners ? dBdAngle(x, par_.beta) : dPlaneStrainPotential(x);
}

DruckerPrager::DruckerPrager(const Parameters& p) : par_(p)
{
    if (!(p.rho > 0) || !(p.E > 0) || !(p.nu > -1 && p.nu < 0.5))
        throw Error("DruckerPrager: need rho > 0, E > 0 and -1 < nu < 0.5");
    if (!(p.cohesion >= 0) || !(p.frictionAngle >= 0 && p.frictionAngle < 90) ||
        !(p.dilationAngle >= 0 && p.dilationAngle <= p.frictionAngle) || !(p.beta >= -1 && p.beta <= 1))
        throw Error("DruckerPrager: need c >= 0, 0 <= phi < 90 degrees, 0 <= psi <= phi, -1 <= beta <= 1");
    if ((p.Hc != 0 && !(p.residualCohesion >= 0)) ||
        (p.Hphi != 0 && !(p.residualFrictionAngle >= 0 && p.residualFrictionAngle < 90)) ||
        (p.Hpsi != 0 && !(p.residualDilationAngle >= 0 && p.residualDilationAngle < 90)))
        throw Error("DruckerPrager: residual cohesion must be >= 0 and residual angles in [0, 90) degrees");
    if (finalValue(p.dilationAngle, p.Hpsi, p.residualDilationAngle) >
        finalValue(p.frictionAngle, p.Hphi, p.residualFrictionAngle))
        throw Error("DruckerPrager: the dilation angle the soil tends to exceeds the friction angle it tends to");
    if (p.Hc < 0 && !(p.Hc > steepestCohesionSoftening(p)))
        throw Error("DruckerPrager: Hc " + formatNumber(p.Hc) + " softens too steeply for a unique return (need Hc > " +
                    formatNumber(steepestCohesionSoftening(p)) + ")");
    if (!(p.tensionCutoff >= 0)) throw Error("DruckerPrager: the tension cut-off must be >= 0");
    if (!(p.nonlocalWeight >= 0 && p.nonlocalWeight <= 10)) throw Error("DruckerPrager: the nonlocal weight must be in [0, 10]");
    phi0Coefficients_ = yieldCoefficients(p, p.frictionAngle * degree);
    psi0Coefficients_ = yieldCoefficients(p, p.dilationAngle * degree);
    phi0Potential_ = potentialCoefficient(p, p.frictionAngle * degree);
    psi0Potential_ = potentialCoefficient(p, p.dilationAngle * degree);
    K_ = p.E / (3.0 * (1.0 - 2.0 * p.nu));
    mu_ = p.E / (2.0 * (1.0 + p.nu));
    lambda_ = K_ - 2.0 * mu_ / 3.0;
}

namespace {
DruckerPrager::Parameters readParameters(const Dictionary& d)
{
    const double inf = std::numeric_limits<double>::infinity();
    DruckerPrager::Parameters p;
    p.rho = getChecked(d, "rho", 0, inf, true, true, "positive (kg/m^3)");
    p.E = getChecked(d, "E", 0, inf, true, true, "positive (Pa)");
    p.nu = getChecked(d, "nu", -1, 0.5, true, true, "in (-1, 0.5)");
    p.cohesion = getChecked(d, "cohesion", 0, inf, false, true, ">= 0 (Pa)");
    p.frictionAngle = getChecked(d, "frictionAngle", 0, 90, false, true, "in [0, 90) degrees");
    p.dilationAngle = getChecked(d, "dilationAngle", 0, p.frictionAngle, false, false,
                                 "in [0, frictionAngle] degrees");
    const std::string cone = d.getWordOrDefault("cone", "corners", {"corners", "planeStrain"});
    p.cone = cone == "planeStrain" ? DruckerPrager::Cone::planeStrain : DruckerPrager::Cone::corners;
    if (p.cone == DruckerPrager::Cone::planeStrain) {
        if (d.found("beta"))
            throw InputError(d.valueLocation("beta"), "'beta' places the cone between the Mohr-Coulomb corners: it applies to "
                                                      "'cone corners' only, not to 'cone planeStrain'");
    } else {
        p.beta = getChecked(d, "beta", -1, 1, false, false,
                            "in [-1, 1] (-1: Mohr-Coulomb triaxial compression corners, +1: extension corners)");
    }
    if (d.found("softeningDisplacement")) {
        // Softening per unit displacement: the moduli come from regularise(); here the residuals.
        for (const char* modulus : {"Hc", "Hphi", "Hpsi"})
            if (d.found(modulus))
                throw InputError(d.valueLocation(modulus), std::string("'") + modulus +
                                                               "' and 'softeningDisplacement' both give the softening: keep one");
        p.softeningDisplacement = getChecked(d, "softeningDisplacement", 0, inf, true, true, "positive (m)");
        if (d.found("softeningBandWidth"))
            p.softeningBandWidth = getChecked(d, "softeningBandWidth", 0, 100, true, false, "in (0, 100] horizons");
        if (!d.found("residualCohesion") && !d.found("residualFrictionAngle") && !d.found("residualDilationAngle"))
            throw InputError(d.valueLocation("softeningDisplacement"),
                             "'softeningDisplacement' softens to the residual values: give residualCohesion, "
                             "residualFrictionAngle or residualDilationAngle");
        p.residualCohesion = d.found("residualCohesion") ? getChecked(d, "residualCohesion", 0, p.cohesion, false, false,
                                                                      "in [0, cohesion] Pa")
                                                         : p.cohesion;
        p.residualFrictionAngle = d.found("residualFrictionAngle") ? getChecked(d, "residualFrictionAngle", 0, p.frictionAngle,
                                                                                false, false, "in [0, frictionAngle] degrees")
                                                                   : p.frictionAngle;
        p.residualDilationAngle = d.found("residualDilationAngle") ? getChecked(d, "residualDilationAngle", 0, p.dilationAngle,
                                                                                false, false, "in [0, dilationAngle] degrees")
                                                                   : p.dilationAngle;
    } else {
        p.Hc = d.getOrDefault<double>("Hc", 0.0);
        p.Hphi = d.getOrDefault<double>("Hphi", 0.0);
        p.Hpsi = d.getOrDefault<double>("Hpsi", 0.0);
        p.residualCohesion = residualFor(d, "Hc", p.Hc, "residualCohesion", inf, ">= 0 Pa");
        p.residualFrictionAngle =
            residualFor(d, "Hphi", p.Hphi, "residualFrictionAngle", 90, "in [0, 90) degrees");
        p.residualDilationAngle =
            residualFor(d, "Hpsi", p.Hpsi, "residualDilationAngle", 90, "in [0, 90) degrees");
        if (d.found("softeningBandWidth"))
            throw InputError(d.valueLocation("softeningBandWidth"), "'softeningBandWidth' needs 'softeningDisplacement'");
    }
    // psi <= phi also at the end of softening/hardening (strengthAt clamps psi to phi on the way).
    const double phiEnd = finalValue(p.frictionAngle, p.Hphi, p.residualFrictionAngle);
    const double psiEnd = finalValue(p.dilationAngle, p.Hpsi, p.residualDilationAngle);
    if (psiEnd > phiEnd) {
        if (p.Hpsi != 0)
            throw InputError(d.valueLocation("residualDilationAngle"),
                             "'residualDilationAngle' must not exceed the friction angle the soil tends to (" +
                                 formatNumber(phiEnd) + " degrees), got " + formatNumber(p.residualDilationAngle));
        throw InputError(d.valueLocation("residualFrictionAngle"),
                         "'residualFrictionAngle' must be >= the dilation angle (" + formatNumber(p.dilationAngle) +
                             " degrees, constant since Hpsi is 0), got " + formatNumber(p.residualFrictionAngle));
    }
    if (p.Hc < 0) {
        const double limit = steepestCohesionSoftening(p);
        if (!(p.Hc > limit))
            throw InputError(d.valueLocation("Hc"),
                             "'Hc' softens too steeply: the return mapping has no unique solution unless Hc > " +
                                 formatNumber(limit) + " Pa (2 mu + K B(phi) B(psi) + sqrt(2/3) A(phi) Hc > 0), got " +
                                 formatNumber(p.Hc));
    }
    p.tensionCutoff = d.found("tensionCutoff") ? getChecked(d, "tensionCutoff", 0, inf, false, false, ">= 0 (Pa)") : inf;
    if (d.found("nonlocalSoftening")) {
        const Dictionary& n = d.subDict("nonlocalSoftening");
        n.getWord("averaging", {"family"});
        p.nonlocalWeight = getChecked(n, "weight", 0, 10, true, false, "in (0, 10] (1: the nonlocal average, 2: over-nonlocal, the usual)");
        if (p.Hc == 0 && p.Hphi == 0 && p.Hpsi == 0 && !(p.softeningDisplacement > 0))
            throw InputError(d.entry("nonlocalSoftening").where,
                             "'nonlocalSoftening' needs a softening or hardening (softeningDisplacement, or Hc, Hphi, Hpsi)");
    }
    return p;
}
} // namespace

DruckerPrager::DruckerPrager(const Dictionary& d) : DruckerPrager(readParameters(d))
{
    if (par_.softeningDisplacement > 0) softeningWhere_ = d.valueLocation("softeningDisplacement");
}

void DruckerPrager::regularise(double horizon)
{
    if (!(par_.softeningDisplacement > 0)) return;
    if (!(horizon > 0)) throw Error("DruckerPrager::regularise: the horizon must be positive");
    // epsBar at the residual: gamma_r / sqrt(3), gamma_r = u_r / w.
    const double width = par_.softeningBandWidth * horizon;
    const double epsBarResidual = par_.softeningDisplacement / (std::sqrt(3.0) * width);
    Parameters p = par_;
    p.Hc = (p.residualCohesion - p.cohesion) / epsBarResidual;
    p.Hphi = (p.residualFrictionAngle - p.frictionAngle) / epsBarResidual;
    p.Hpsi = (p.residualDilationAngle - p.dilationAngle) / epsBarResidual;
    if (p.Hc < 0) {
        const double limit = steepestCohesionSoftening(p); // Hc must exceed it; Hc scales as 1 / u_r
        if (!(p.Hc > limit)) {
            throw InputError(softeningWhere_, "'softeningDisplacement' " + formatNumber(p.softeningDisplacement) +
                             " m softens too steeply for a unique return at a band of " + formatNumber(width) +
                             " m (softeningBandWidth x delta): it must exceed " +
                             formatNumber(p.softeningDisplacement * p.Hc / limit) + " m");
        }
    }
    par_ = p;
    regularisedHorizon_ = horizon;
}

DruckerPrager::Coefficients DruckerPrager::coefficients(double degrees) const
{
    // Most bonds keep the dictionary's angles: no trigonometry for them (half the cost of a step).
    if (degrees == par_.frictionAngle) return phi0Coefficients_;
    if (degrees == par_.dilationAngle) return psi0Coefficients_;
    return yieldCoefficients(par_, degrees * degree);
}

double DruckerPrager::potentialCoefficient(double degrees) const
{
    if (degrees == par_.frictionAngle) return phi0Potential_;
    if (degrees == par_.dilationAngle) return psi0Potential_;
    return potentialCoefficient(par_, degrees * degree);
}

std::vector<std::string> DruckerPrager::internalVariableNames() const
{
    std::vector<std::string> names{"initialCohesion", "initialFrictionAngle", "initialDilationAngle", "equivalentPlasticStrain",
                                   "cohesion",        "frictionAngle",        "dilationAngle"};
    if (par_.nonlocalWeight > 0) names.push_back("nonlocalShift");
    return names;
}

ConstitutiveModel::NonlocalVariable DruckerPrager::nonlocalVariable() const
{
    if (!(par_.nonlocalWeight > 0)) return {};
    return {equivalentPlasticStrain, nonlocalShift, par_.nonlocalWeight};
}

void DruckerPrager::initialiseInternalVariables(InternalVariables q) const
{
    setInitialStrength(q, par_.cohesion, par_.frictionAngle, par_.dilationAngle);
}

void DruckerPrager::setInitialStrength(InternalVariables q, double c0, double phi0, double psi0) const
{
    q[initialCohesion] = q[cohesion] = c0;
    q[initialFrictionAngle] = q[frictionAngle] = phi0;
    q[initialDilationAngle] = psi0;
    q[dilationAngle] = std::min(psi0, phi0); // as strengthAt() gives it: no dilation beyond friction
    q[equivalentPlasticStrain] = 0.0;
    if (par_.nonlocalWeight > 0) q[nonlocalShift] = 0.0;
}

void DruckerPrager::applyParticleField(const std::string& name, double value, InternalVariables q) const
{
    double c0 = q[initialCohesion], phi0 = q[initialFrictionAngle], psi0 = q[initialDilationAngle];
    if (name == "cohesion") c0 = value;
    else if (name == "frictionAngle") phi0 = value;
    else if (name == "dilationAngle") psi0 = value;
    else throw Error("DruckerPrager: no per-particle field '" + name + "' (cohesion, frictionAngle, dilationAngle)");
    if (!(c0 >= 0) || !(phi0 >= 0 && phi0 < 90) || !(psi0 >= 0 && psi0 <= 90))
        throw Error("DruckerPrager: per-particle " + name + " = " + std::to_string(value) +
                    " is out of range (cohesion >= 0 Pa, angles in degrees within [0, 90))");
    setInitialStrength(q, c0, phi0, psi0);
}

std::array<double, 3> DruckerPrager::strengthAt(InternalVariables q, double plasticStrain) const
{
    const double epsBar = softeningVariable(q, plasticStrain);
    const double phi = evolve(q[initialFrictionAngle], par_.Hphi, par_.residualFrictionAngle, epsBar).value;
    const double psi = evolve(q[initialDilationAngle], par_.Hpsi, par_.residualDilationAngle, epsBar).value;
    // psi <= phi on the whole path (softening phi can pass a slower-softening psi; a per-bond psi0 may
    // exceed phi0): dilation beyond friction is not admitted.
    return {evolve(q[initialCohesion], par_.Hc, par_.residualCohesion, epsBar).value, phi, std::min(psi, phi)};
}

double DruckerPrager::yieldFunction(const Eigen::Matrix3d& stress, InternalVariables q) const
{
    const double p = stress.trace() / 3.0; // tension positive
    const Eigen::Matrix3d s = stress - p * Eigen::Matrix3d::Identity();
    const auto [c, phiDegrees, psi] = strengthAt(q, q[equivalentPlasticStrain]);
    const auto [A, B] = yieldCoefficients(par_, phiDegrees * degree);
    return s.norm() - (A * c - B * p); // eq. 18
}

void DruckerPrager::integrate(const Eigen::Matrix3d& strainIncrement, Eigen::Matrix3d& stress, InternalVariables q) const
{
    // Elastic predictor, eq. 32.
    Eigen::Matrix3d trial = stress + 2.0 * mu_ * strainIncrement;
    trial.diagonal().array() += lambda_ * strainIncrement.trace();
    // The strength of the previous step (recomputed from the initial values and epsBar, so that a
    // solver may set the initial values alone, by name).
    const auto [cN, phiN, psiN] = strengthAt(q, q[equivalentPlasticStrain]);
    correct(trial, cN, phiN, psiN, coefficients(phiN), stress, q);
}

void DruckerPrager::correct(const Eigen::Matrix3d& trial, double cN, double phiN, double psiN, Coefficients atN,
                            Eigen::Matrix3d& stress, InternalVariables q) const
{
    const double pTrial = trial.trace() / 3.0;
    const Eigen::Matrix3d sTrial = trial - pTrial * Eigen::Matrix3d::Identity();
    const double sNorm = sTrial.norm();

    // Yield check, eq. 33, with the strength of the previous step.
    const double fTrial = sNorm - (atN.A * cN - atN.B * pTrial);
    const double cutoff = par_.tensionCutoff;
    if (fTrial <= 0.0 && pTrial <= cutoff) {
        stress = trial;
        q[cohesion] = cN; // unchanged unless a solver has just set the initial values by name
        q[frictionAngle] = phiN;
        q[dilationAngle] = psiN;
        return;
    }

    // Return to the cone (or its apex); then, where that leaves p above the tension cut-off, return
    // again from the trial state with p held at the cut-off (the corner of cone and cut-off plane, or
    // the plane alone). Koiter's rule for the two surfaces: the cone-only return is the answer when
    // it is admissible, the corner otherwise.
    double epsBar = q[equivalentPlasticStrain];
    stress = trial;
    if (fTrial > 0.0) epsBar = plasticReturn(sTrial, sNorm, pTrial, q, false, stress);
    if (stress.trace() / 3.0 > cutoff) epsBar = plasticReturn(sTrial, sNorm, pTrial, q, true, stress);

    const auto [c, phi, psi] = strengthAt(q, epsBar); // eq. 36
    q[equivalentPlasticStrain] = epsBar;
    q[cohesion] = c;
    q[frictionAngle] = phi;
    q[dilationAngle] = psi;
}

double DruckerPrager::plasticReturn(const Eigen::Matrix3d& sTrial, double sNorm, double pTrial, InternalVariables q,
                                    bool onCutoff, Eigen::Matrix3d& stress) const
{
    // With d eps^p = dgamma (n + B(psi)/3 I) (eq. 24) the returned stress is
    // sigma = trial - dgamma (2 mu n + K B(psi) I) (eq. 35): ||s|| = ||s_tr|| - 2 mu dgamma and
    // p = p_tr - K B(psi) dgamma, with n = s_tr/||s_tr|| unchanged. On the tension cut-off the
    // mean stress is held at the cut-off instead (the cut-off's own plastic strain is volumetric
    // and adds no equivalent plastic strain). The consistency condition f = 0 at the strength of
    // epsBar_n + sqrt(2/3) dgamma is one scalar equation r(dgamma) = 0.
    const double epsBarN = q[equivalentPlasticStrain];
    struct Residual {
        double r, drdGamma;
    };
    auto residual = [&](double dgamma) {
        const double epsBar = softeningVariable(q, epsBarN + sqrtTwoThirds * dgamma);
        const Evolved c = evolve(q[initialCohesion], par_.Hc, par_.residualCohesion, epsBar);
        const Evolved phi = evolve(q[initialFrictionAngle], par_.Hphi, par_.residualFrictionAngle, epsBar);
        Evolved psi = evolve(q[initialDilationAngle], par_.Hpsi, par_.residualDilationAngle, epsBar);
        if (psi.value > phi.value) psi = phi; // psi <= phi, as in strengthAt (then psi moves with phi)
        const Coefficients ofPhi = coefficients(phi.value);
        const double A = ofPhi.A, B = ofPhi.B, Bpsi = potentialCoefficient(psi.value);
        const double p = onCutoff ? par_.tensionCutoff : pTrial - K_ * Bpsi * dgamma;
        double dpdGamma = onCutoff ? 0.0 : -K_ * Bpsi;
        if (!onCutoff && psi.slope != 0.0)
            dpdGamma -= K_ * potentialCoefficientSlope(psi.value * degree) * psi.slope * degree * sqrtTwoThirds * dgamma;
        const double r = sNorm - 2.0 * mu_ * dgamma - (A * c.value - B * p);
        double drdGamma = -2.0 * mu_ + B * dpdGamma - sqrtTwoThirds * A * c.slope;
        if (phi.slope != 0.0) {
            const Coefficients slope = yieldCoefficientSlopes(phi.value * degree);
            drdGamma += sqrtTwoThirds * (-slope.A * c.value + slope.B * p) * phi.slope * degree;
        }
        return Residual{r, drdGamma};
    };

    // At dgamma_apex the deviator vanishes; if f is still positive there, the trial lies beyond the
    // apex and the cone has no point to return to: the stress goes to the apex p = A c / B.
    const double dgammaApex = sNorm / (2.0 * mu_);
    if (residual(dgammaApex).r > 0.0) {
        const double epsBar = epsBarN + sqrtTwoThirds * dgammaApex;
        const auto [c, phi, psi] = strengthAt(q, epsBar);
        // B > 0 here: with B = 0 the residual at the apex is -A c <= 0.
        const Coefficients ofPhi = coefficients(phi);
        stress = (ofPhi.A * c / ofPhi.B) * Eigen::Matrix3d::Identity();
        return epsBar;
    }

    // Return to the cone: r(0) > 0 >= r(dgamma_apex) (on the cut-off r(0) <= 0 means the plane
    // alone: dgamma = 0). Newton from the closed form of the linear case (eq. 34, exact when only c
    // hardens linearly), kept inside the bracket by bisection (the hardening laws are piecewise
    // linear: their kinks are where Newton alone could stall).
    const Residual atZero = residual(0.0);
    double dgamma = 0.0;
    if (atZero.r > 0.0) {
        double lo = 0.0, hi = dgammaApex;
        // Round-off of r is that of its largest terms.
        const auto [cN, phiN, psiN] = strengthAt(q, epsBarN);
        const Coefficients atN = coefficients(phiN);
        const double p = onCutoff ? par_.tensionCutoff : pTrial;
        const double scale = sNorm + atN.A * cN + std::abs(atN.B * p);
        const double tolerance = 8.0 * std::numeric_limits<double>::epsilon() * scale;
        dgamma = atZero.r / -atZero.drdGamma;
        if (!(dgamma > lo && dgamma < hi)) dgamma = 0.5 * (lo + hi);
        for (int iteration = 0; iteration < 100; ++iteration) {
            const Residual e = residual(dgamma);
            if (std::abs(e.r) <= tolerance) break;
            (e.r > 0 ? lo : hi) = dgamma;
            const double newton = dgamma - e.r / e.drdGamma;
            dgamma = (e.drdGamma < 0 && newton > lo && newton < hi) ? newton : 0.5 * (lo + hi);
            if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi) break;
        }
    }

    const double epsBar = epsBarN + sqrtTwoThirds * dgamma;
    // eq. 35, deviatoric part (dgamma > 0 implies sNorm > 0: otherwise the apex branch was taken)
    stress = (dgamma > 0.0 ? 1.0 - dgamma * 2.0 * mu_ / sNorm : 1.0) * sTrial;
    if (onCutoff) {
        stress.diagonal().array() += par_.tensionCutoff;
    } else {
        const double psi = strengthAt(q, epsBar)[2];
        stress.diagonal().array() += pTrial - dgamma * K_ * potentialCoefficient(psi); // eq. 35, volumetric part
    }
    return epsBar;
}

std::string DruckerPrager::describe() const
{
    std::ostringstream os;
    os << "DruckerPrager: rho " << par_.rho << " kg/m^3, E " << par_.E << " Pa, nu " << par_.nu << " (K " << K_
       << " Pa, G " << mu_ << " Pa), c " << par_.cohesion << " Pa, phi " << par_.frictionAngle << " deg, psi "
       << par_.dilationAngle << " deg, "
       << (par_.cone == Cone::corners ? "beta " + formatNumber(par_.beta) : std::string("cone planeStrain")) << " (A "
       << phi0Coefficients_.A << ", B " << phi0Coefficients_.B << "; stress and p = tr(sigma)/3 tension positive)";
    if (par_.Hc != 0) os << ", Hc " << par_.Hc << " Pa -> residual c " << par_.residualCohesion << " Pa";
    if (par_.Hphi != 0) os << ", Hphi " << par_.Hphi << " deg -> residual phi " << par_.residualFrictionAngle << " deg";
    if (par_.Hpsi != 0) os << ", Hpsi " << par_.Hpsi << " deg -> residual psi " << par_.residualDilationAngle << " deg";
    os << " (moduli per unit equivalent plastic strain";
    if (par_.softeningDisplacement > 0)
        os << ", from softeningDisplacement " << par_.softeningDisplacement << " m across a band of "
           << par_.softeningBandWidth << " x delta = " << par_.softeningBandWidth * regularisedHorizon_ << " m";
    os << ")";
    if (std::isfinite(par_.tensionCutoff)) os << ", tension cut-off p <= " << par_.tensionCutoff << " Pa";
    if (par_.nonlocalWeight > 0)
        os << ", nonlocal softening: strength of (1 - m) epsBar + m <epsBar>_delta, m " << par_.nonlocalWeight;
    return os.str();
}

} // namespace periSlide
