#pragma once
// When a case's run applies its ground motion: the shaking stage of system/controlDict (the first
// dynamic stage with groundMotion true; with no stages the whole run is one such stage), from the
// end of the stages before it to endTime or the stage's own end. pdFoam counts the motion's time
// from the start of that stage (SolverSettings.hpp), so a motion longer than the window is cut:
// prepareGroundMotion says so, with how much of the motion is never applied.

#include "core/Dictionary.hpp"
#include "core/TimeSeriesTable.hpp"

#include <optional>
#include <string>

namespace periSlide {

struct ShakingWindow {
    std::string stage;             // the shaking stage's name
    double start = 0;              // s: its start, the stages before it at their full durations
    bool mayStartSooner = false;   // a geostatic stage before it may end at its kinetic-energy tolerance
    bool mayStartLater = false;    // a stage before it has no duration (it ends at its tolerance)
    double end = 0;                // s: where the run stops applying the motion
    std::string endReason;         // "endTime 38 of system/controlDict" or the stage's duration
};

/// The window of `controlDict`, or nothing where no stage shakes or endTime is not given.
std::optional<ShakingWindow> shakingWindow(const Dictionary& controlDict);

/// The warning for a motion (`table`, shaking until `endOfShaking`, zero padding after) that the
/// window cuts, or an empty string where the whole shaking is applied (to within half a sample).
std::string motionCutWarning(const ShakingWindow& window, const TimeSeriesTable& table, double endOfShaking);

} // namespace periSlide
