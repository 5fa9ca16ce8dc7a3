#pragma once
// What slopeStability analyses, each input from one source: the case's own files by default, an
// entry of system/slopeStabilityDict only where it is given (and then it wins):
//
//   ground   the upper boundary of the regions of system/blockParticlesDict (the body the particles
//            fill), the firm base at their lowest point  | surface ((x y) ...); baseLevel y;
//   soil     cohesion, frictionAngle, rho of constant/materialProperties  | soil { cohesion; frictionAngle; density; }
//   g        |value| of constant/g (9.81 where the case has none)          | soil { g; }
//   search   the box of trial centres: above the ground, over its width     | search { centreMin; centreMax; ... }
//
// An override that disagrees with the case's file is reported as a warning naming both files and
// values (a limit-equilibrium check at another strength or on another profile can be meant); a g that
// disagrees with constant/g is refused (the slope's weight is the particle model's: another g is
// always a mistake). A per-particle field (0/cohesion, 0/frictionAngle of setCohesionField) is not
// used: Bishop takes the uniform strength of materialProperties, the field's target mean, so that F
// does not depend on whether setCohesionField ran before (its sample mean is reported beside it).

#include "limitEquilibrium/BishopSimplified.hpp"

#include "core/Dictionary.hpp"

#include <filesystem>
#include <iosfwd>
#include <optional>

namespace periSlide {

struct SlopeStabilityInputs {
    GroundProfile ground;
    SoilStrength soil;
    double density = 0;        // rho [kg/m^3]
    double g = 9.81;           // |g| [m/s^2]
    CircleSearch search;
};

/// The inputs of `dict` (system/slopeStabilityDict) and of the case at `caseRoot`; says on `log`
/// where each came from, and warns there about an override that disagrees with the case.
/// InputErrors (file:line) for a missing input, a bad value or a g that disagrees with constant/g.
SlopeStabilityInputs readSlopeStabilityInputs(const Dictionary& dict, const std::filesystem::path& caseRoot, std::ostream& log);

/// The ground of the regions of a blockParticlesDict (2D polygons and boxes): GroundProfile::ofPolygons.
GroundProfile groundOfBlockParticlesDict(const Dictionary& blockParticlesDict);

} // namespace periSlide
