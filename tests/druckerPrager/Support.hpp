#pragma once
// Helpers of the Drucker-Prager tests (the material-independent ones are in tests/support/
// MaterialTesting.hpp): the textbook coefficients the tests compare with, the hardening law as
// stated, and the soil of most tests.

#include "constitutive/DruckerPrager.hpp"

#include "MaterialTesting.hpp"

#include <algorithm>
#include <cmath>

namespace periSlide::test {

/// Drucker-Prager coefficients written from the Mohr-Coulomb corner matching in terms of sqrt(J2)
/// (de Souza Neto, Peric & Owen 2008, ch. 6): sqrt(J2) + eta p - xi c = 0 with
/// eta = 6 sin / (sqrt3 (3 + beta sin)), xi = 6 cos / (sqrt3 (3 + beta sin)); ||s|| = sqrt(2 J2).
inline double xiCoefficient(double phi, double beta) { return 6 * std::cos(phi) / (std::sqrt(3.0) * (3 + beta * std::sin(phi))); }
inline double etaCoefficient(double phi, double beta) { return 6 * std::sin(phi) / (std::sqrt(3.0) * (3 + beta * std::sin(phi))); }

/// The yield function in sqrt(J2) form, J2 from the stress components (not from ||s||).
inline double textbookYield(const Eigen::Matrix3d& s, double c, double phiDeg, double beta)
{
    const double J2 = ((s(0, 0) - s(1, 1)) * (s(0, 0) - s(1, 1)) + (s(1, 1) - s(2, 2)) * (s(1, 1) - s(2, 2)) +
                       (s(2, 2) - s(0, 0)) * (s(2, 2) - s(0, 0))) / 6.0 +
                      s(0, 1) * s(0, 1) + s(1, 2) * s(1, 2) + s(0, 2) * s(0, 2);
    const double p = (s(0, 0) + s(1, 1) + s(2, 2)) / 3.0;
    const double phi = phiDeg * degree;
    return std::sqrt(J2) + etaCoefficient(phi, beta) * p - xiCoefficient(phi, beta) * c;
}

/// The hardening law as the brief states it: x0 + H epsBar until the residual, never past x0.
inline double hardened(double x0, double H, double residual, double epsBar)
{
    if (H < 0) return std::max(x0 + H * epsBar, std::min(x0, residual));
    if (H > 0) return std::min(x0 + H * epsBar, std::max(x0, residual));
    return x0;
}

/// The soil of most tests: rho 2000, E 30 MPa, nu 0.25, with the given strength (angles in degrees).
inline DruckerPrager::Parameters soilParameters(double c, double phi, double psi, double beta)
{
    DruckerPrager::Parameters p;
    p.rho = 2000;
    p.E = 30e6;
    p.nu = 0.25;
    p.cohesion = c;
    p.frictionAngle = phi;
    p.dilationAngle = psi;
    p.beta = beta;
    return p;
}

} // namespace periSlide::test
