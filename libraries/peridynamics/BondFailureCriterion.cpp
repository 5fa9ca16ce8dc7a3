#include "peridynamics/BondFailureCriterion.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <numbers>

namespace periSlide {

double criticalStretchFromEnergyReleaseRate(double Gc, double E, double nu, double delta, int dimension, bool planeStress)
{
    if (!(Gc > 0) || !(E > 0) || !(delta > 0)) throw Error("critical stretch: need Gc > 0, E > 0 and a positive horizon");
    switch (dimension) {
    case 3: return std::sqrt(5.0 * Gc / (9.0 * (E / (3.0 * (1.0 - 2.0 * nu))) * delta));
    case 2: {
        const double kappa = planeStress ? E / (2.0 * (1.0 - nu)) : E / (2.0 * (1.0 - nu - 2.0 * nu * nu));
        return std::sqrt(std::numbers::pi * Gc / (3.0 * kappa * delta));
    }
    case 1: return std::sqrt(3.0 * Gc / (E * delta));
    default: throw Error("critical stretch: dimension must be 1, 2 or 3");
    }
}

} // namespace periSlide
