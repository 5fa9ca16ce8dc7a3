#pragma once
// Bond failure criteria (section 2.3), chosen by name in constant/peridynamicProperties:
//
//     bondFailure
//     {
//         type              criticalStretch;   // eq. 16-17
//         criticalStretch   0.05;              // s0 given directly, or
//         energyReleaseRate 30;                // Gc (J/m^2): s0 from eq. 17 with the material's E, nu
//         planeStress       false;             // 2D only: kappa' of plane stress (default: plane strain,
//     }                                        // the solver's 2D kinematics)
//
// A criterion looks at the bonds of one particle at once (one virtual call per particle and step):
// their reference and current lengths and the bonds' internal variables (so that a criterion on,
// say, the equivalent plastic strain is one new file). A bond breaks for both of its particles when
// either side's criterion says so; a broken bond never heals. A new criterion is one new file that
// registers itself with BondFailureRegistry.

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace periSlide {

/// What a criterion may need to know of the model when it is built.
struct BondFailureContext {
    int dimension = 2;       // 2: plane strain unless planeStress, 3: 3D
    double horizon = 0;      // delta (m)
    double youngsModulus = 0;
    double poissonsRatio = 0;
};

class BondFailureCriterion {
public:
    virtual ~BondFailureCriterion() = default;
    /// For the n bonds of one particle: reference lengths L, current lengths l, and the bonds'
    /// internal variables (variable k of bond j at internal[k * internalStride + j]); sets
    /// breaks[j] = 1 for each bond that fails.
    virtual void findBreakingBonds(int n, const double* L, const double* l, const double* internal, std::size_t internalStride,
                                   std::uint8_t* breaks) const = 0;
    virtual std::string describe() const = 0;
};

using BondFailureRegistry = Registry<BondFailureCriterion, const Dictionary&, const BondFailureContext&>;

/// Eq. 17 (Bobaru et al. 2016): the critical stretch of a bond for the energy release rate Gc,
///   3D:  sqrt(5 Gc / (9 kappa delta)),    kappa  = E / (3 (1 - 2 nu));
///   2D:  sqrt(pi Gc / (3 kappa' delta)),  kappa' = E / (2 (1 - nu)) in plane stress,
///                                         kappa' = E / (2 (1 - nu - 2 nu^2)) in plane strain;
///   1D:  sqrt(3 Gc / (E delta)).
double criticalStretchFromEnergyReleaseRate(double Gc, double E, double nu, double horizon, int dimension, bool planeStress);

} // namespace periSlide
