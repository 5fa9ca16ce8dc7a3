#pragma once
// Time directories of a case: folders whose names are numbers (0, 0.6, 1.2, ...), listed and
// sorted by value, selected as OpenFOAM's -time, -latestTime and -noZero do, and named with
// timePrecision significant digits.

#include "core/Error.hpp"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace periSlide {

struct TimeDirectory {
    double value = 0;
    std::string name;
};

/// The name of time t with `precision` significant digits, OpenFOAM's way (general format).
std::string timeName(double t, int precision = 6);

/// Every numeric folder of `caseDir`, sorted by time value.
std::vector<TimeDirectory> listTimeDirectories(const std::filesystem::path& caseDir);

/// A -time selection: a comma-separated list of times and ranges "a:b", ":b", "a:".
class TimeSelection {
public:
    TimeSelection() = default;
    /// Parse the -time argument; a bad item is an Error naming it.
    static TimeSelection parse(const std::string& spec);
    /// Whether t lies in a range widened by `tolerance` (> 0: seconds; <= 0: 1e-6 x the time
    /// asked for, the names' 6 significant digits).
    bool selects(double t, double tolerance = -1) const;
    bool empty() const { return ranges_.empty(); }

private:
    struct Range {
        double lo, hi;
    };
    std::vector<Range> ranges_;
};

struct TimeSelectOptions {
    std::optional<TimeSelection> times;  // -time
    bool latestTime = false;             // -latestTime
    bool noZero = false;                 // -noZero
    bool constant = false;               // reserved: OpenFOAM's -constant
    double tolerance = -1;               // of -time, see TimeSelection::selects
};

/// Apply -time / -latestTime / -noZero to a sorted list. -latestTime with -time keeps both.
std::vector<TimeDirectory> selectTimes(const std::vector<TimeDirectory>& all, const TimeSelectOptions& options);

/// The time step of the run that wrote caseDir's times (pdFoam's postProcessing/pdFoam/timeInfo),
/// or -1 when unknown.
double caseTimeStep(const std::filesystem::path& caseDir);

/// The time the case's ground motion began (its record time 0: pdFoam's shakingStartTime in
/// postProcessing/pdFoam/timeInfo), when a shaking stage has begun.
std::optional<double> caseShakingStartTime(const std::filesystem::path& caseDir);

/// The time directories of caseDir that `options` select, -time with a tolerance of half the
/// case's time step (1e-6 relative when it is unknown). A -time or -latestTime that selects
/// nothing is an Error listing the times there are (so that nothing is written from it). With
/// `notes` (the readers of fields) only complete time directories count (core/CompleteTimes), and
/// each one skipped is noted there; without, every numeric folder (pdListTimes).
std::vector<TimeDirectory> selectCaseTimes(const std::filesystem::path& caseDir, TimeSelectOptions options,
                                           std::ostream* notes = nullptr);

} // namespace periSlide
