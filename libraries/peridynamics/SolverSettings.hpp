#pragma once
// Run control of pdFoam, read from system/controlDict:
//
//     deltaT          1e-3;        // optional: default 0.5 x the stable time step
//     allowUnstableDeltaT false;   // a deltaT above the stable estimate is an error unless true
//     endTime         40;
//     writeControl    timeStep;    // timeStep | runTime
//     writeInterval   500;         // steps (timeStep) or seconds (runTime)
//     logInterval     1000;        // steps between log lines
//     startFrom       latestTime;  // startTime | latestTime (resume from the last restart/)
//     stages
//     {
//         geostatic { type geostatic; duration 10; kineticEnergyTolerance 1e-5;
//                     dampingCoefficient 20; resetDisplacement true; elasticOnly true; }
//         shaking   { type dynamic; groundMotion true; }   // to endTime when no duration
//     }
//     boundaryConditions { ... }    // see BoundaryConditions.hpp
//     rigidGround { ... }           // optional, see RigidGround.hpp
//
// Stages run in order; time runs on across them (t = step x deltaT). A geostatic stage applies
// gravity with viscous damping (force -c rho v; c defaults to 2 omega_1 of the lowest vertical mode,
// pi c_p / (2 H)) and ends when the kinetic energy has fallen below kineticEnergyTolerance times its
// peak in the stage, or after its duration. With elasticOnly true it integrates the stresses with
// the material's elastic part alone (the elastic gravity turn-on of geotechnical codes: a slope near
// failure takes its weight elastically, keeps those stresses, and the full model, e.g.
// Drucker-Prager, applies from the next stage on; the first step of that stage returns any stress
// beyond the yield surface to it). A dynamic stage applies gravity and, with
// groundMotion true, the base acceleration a(t) of constant/groundMotion as the body force
// -rho a(t) along its direction: shaking in the frame of the moving base, with t counted from the
// start of the stage and a = 0 after the record ends.

#include "core/Dictionary.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace periSlide {

struct StageSettings {
    std::string name;
    bool geostatic = false;
    double duration = -1;                 // seconds; <= 0: until endTime
    double dampingCoefficient = -1;       // 1/s; < 0: the default 2 omega_1
    double kineticEnergyTolerance = 1e-5;
    bool resetDisplacement = false;       // at the end of the stage: D := 0, v := 0, stresses kept
    bool groundMotion = false;
    bool elasticOnly = false;             // geostatic: integrate with the material's elastic part only
};

struct SolverSettings {
    double deltaT = -1; // <= 0: automatic
    bool allowUnstableDeltaT = false;
    double endTime = 0;
    bool writeByTime = false;
    double writeInterval = 500;
    std::int64_t logInterval = 1000;
    bool startFromLatestTime = false;
    std::vector<StageSettings> stages;

    /// Read the solver keys of system/controlDict (boundaryConditions and rigidGround are read by
    /// the solver itself).
    static SolverSettings read(const Dictionary& controlDict);
    /// Steps between writes for time step dt.
    std::int64_t writeIntervalSteps(double dt) const;
};

} // namespace periSlide
