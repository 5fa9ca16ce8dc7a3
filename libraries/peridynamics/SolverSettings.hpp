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
//     writeFields     (D U damage); // fields of a write time; default: all the solver writes
//     writeAllFieldsAtEnd true;    // the run's last write time gets every field (default true)
//     restartInterval 2000;        // units of writeInterval, a whole multiple of it; default: = writeInterval
//     purgeRestart    1;           // keep the newest N restarts; 0: all (default 1)
//     purgeWrite      0;           // keep the newest N write times of this run; 0: all (default 0)
//     stages
//     {
//         geostatic { type geostatic; duration 10; kineticEnergyTolerance 1e-5;
//                     dampingCoefficient 20; resetDisplacement true; elasticOnly true; }
//         shaking   { type dynamic; groundMotion true; }   // to endTime when no duration
//     }
//     boundaryConditions { ... }    // see BoundaryConditions.hpp
//     rigidGround { ... }           // optional, see RigidGround.hpp
//     baseExcitation { ... }        // optional, see BaseExcitation.hpp (default: constant/groundMotion)
//     contact { type shortRange; friction 0.5; }   // optional (off without it or with type none):
//                                   // contact between unbonded particles, see ShortRangeContact.hpp
//                                   // (stiffnessFactor 4, radiusFactor 0.9, referenceFactor 0.9, skin 0.3)
//
// Stages run in order; time runs on across them (t = step x deltaT, deltaT as adjustedDeltaT
// makes it; an endTime between steps is reached by a shortened last step, see endSteps). A geostatic stage applies
// gravity with viscous damping (force -c rho v; c defaults to 2 omega_1 of the lowest vertical mode,
// pi c_p / (2 H)) and ends when the kinetic energy has fallen below kineticEnergyTolerance times its
// peak in the stage, or after its duration. With elasticOnly true it integrates the stresses with
// the material's elastic part alone (the elastic gravity turn-on of geotechnical codes: a slope near
// failure takes its weight elastically, keeps those stresses, and the full model, e.g.
// Drucker-Prager, applies from the next stage on; the first step of that stage returns any stress
// beyond the yield surface to it). A dynamic stage applies gravity and, with
// groundMotion true, the base acceleration a(t) (constant/groundMotion, or the baseExcitation) as
// the body force -rho a(t): shaking in the frame of the moving base, with t counted from the
// start of the stage and a = 0 after the record ends.
//
// Disk control. A write time (every writeInterval, and the run's last time) holds the writeFields
// (names of the fields the solver writes; an unknown one is an error listing them), the last one
// every field with writeAllFieldsAtEnd; a restart/ (the binary solver state, 6.5 of the tutorial's 6.8 MB a write time) is added every
// restartInterval (so at every k-th write time, k = restartInterval / writeInterval) and always at
// the run's last time, so that a longer endTime resumes from it. Once a write time is completely on
// disk (parallel/DeferredPublication: at the next write time, or at the end), the solver removes
//   - the restart/ folders beyond the newest purgeRestart restarts (purgeRestart 0 keeps all);
//   - the time directories beyond the newest purgeWrite write times (OpenFOAM's purgeWrite; 0
//     keeps all), except a time directory that holds a restart purgeRestart keeps (the newest
//     complete restart is never removed) and the start time 0.
// Only this run's write times and restarts are removed, and the time the run resumed from (as the
// oldest of them); the time directories of earlier runs stay. A write time without a restart/
// removes a restart/ folder that was there (another run's, or an incomplete one), which would
// otherwise resume a history other than the fields beside it; a time directory left empty by the
// removal of its restart/ (writeFields ()) goes too.

#include "core/Dictionary.hpp"

#include <cstdint>
#include <optional>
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
    // Disk control (see above).
    std::int64_t purgeWrite = 0;     // the newest write times kept; 0: all
    double restartInterval = -1;     // in the units of writeInterval, a whole multiple of it; <= 0: writeInterval
    std::int64_t purgeRestart = 1;   // the newest restarts kept; 0: all
    struct FieldSelection {
        std::vector<std::string> names;
        std::vector<SourceLocation> where; // of each name, for the error about one the solver does not write
    };
    std::optional<FieldSelection> writeFields; // none: every field
    bool writeAllFieldsAtEnd = true;

    /// Read the solver keys of system/controlDict (boundaryConditions, rigidGround and contact are
    /// read by the solver itself).
    static SolverSettings read(const Dictionary& controlDict);
    /// The time step the run takes for a wanted (user's or stable) dt: with writeControl runTime,
    /// dt shortened once to writeInterval / ceil(writeInterval / dt), so that every write time is a
    /// whole number of steps (never longer than dt; dt itself when it divides writeInterval to
    /// 1e-9); with timeStep, dt. `why` says what was done, for the log ("" when dt is kept).
    struct TimeStep {
        double deltaT;
        std::string why;
    };
    TimeStep adjustedDeltaT(double dt) const;
    /// endTime as whole steps of dt and the remainder, a shortened last step (0 when endTime is a
    /// whole number of steps to 1e-6 of a step).
    struct EndSteps {
        std::int64_t fullSteps;
        double lastStep;
    };
    EndSteps endSteps(double dt) const;
    /// Steps between writes for time step dt.
    std::int64_t writeIntervalSteps(double dt) const;
    /// Steps between restarts: a whole multiple of writeIntervalSteps(dt), so restarts fall on write times.
    std::int64_t restartIntervalSteps(double dt) const;
    /// Which of the fields `available` (the solver's, in its order) an ordinary write time writes;
    /// a name in writeFields that is not among them is an InputError at that name, listing them.
    std::vector<bool> fieldsToWrite(const std::vector<std::string>& available) const;
    /// One line for the log: what a write time holds and what is kept, for time step dt.
    std::string describeOutput(double dt, const std::vector<std::string>& available) const;
};

} // namespace periSlide
