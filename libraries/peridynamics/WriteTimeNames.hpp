#pragma once
// Write times are folders named with timePrecision significant digits: too few, and two write
// times get one name, the later overwriting the earlier (t = 0.1 and 0.15 are both "0.1" at
// timePrecision 1). As OpenFOAM does, the solver raises the precision, before the run, to the
// least that tells every write time (and 0/, the inputs) apart, and says so.

#include "peridynamics/SolverSettings.hpp"

#include <string>

namespace periSlide {

struct TimeNamePrecision {
    int precision = 6;
    std::string note; // why it was raised, or "" when `precision` is the controlDict's
};

/// The least precision >= `precision` (at most 17) under which the write times of `settings`
/// at step dt (every writeInterval and endTime) and 0 have distinct names.
TimeNamePrecision distinctTimeNamePrecision(const SolverSettings& settings, double dt, int precision);

} // namespace periSlide
