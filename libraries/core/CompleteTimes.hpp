#pragma once
// Which time directories hold a complete write time. A run killed while writing leaves its last
// time directory empty or with some of its fields (and the hidden temporary copies of the others,
// core/AtomicFile): such a directory must not become a frame without fields, a run-out of zero or
// a missing profile. So the solver writes <time>/uniform/time (OpenFOAM's file: the time's value
// and name) after every other file of a write time; with deferred publication too, since files are
// published in the order they were completed. Readers then take
// - 0/ always (the inputs: pre-processing writes it, and the particles rest in the reference
//   configuration there);
// - in a case where some time directory has uniform/time, those that have it;
// - in a case where none has (written before PeriSlide wrote the marker), those that hold a
//   regular file and no temporary copy of an unfinished write (.NAME.tmpPID-N);
// and say which they skip and why.

#include "core/TimeDirectories.hpp"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace periSlide {

/// The marker of a complete write time: timeDir/uniform/time.
std::filesystem::path timeMarkerPath(const std::filesystem::path& timeDir);

/// Remove it before a time directory is written again (a run resumed from an earlier restart
/// rewrites the later ones): until the new marker, the directory is a partial one.
void removeTimeMarker(const std::filesystem::path& timeDir);

/// Write it (atomically), after every other file of the write time.
void writeTimeMarker(const std::filesystem::path& timeDir, double value, const std::string& name);

/// Whether the time directory holds nothing but its marker (a write time of a restart alone,
/// once that restart is purged).
bool holdsOnlyItsMarker(const std::filesystem::path& timeDir);

/// The complete time directories of `caseDir` (see above), sorted by time; one line to `notes`
/// for each directory skipped.
std::vector<TimeDirectory> completeTimeDirectories(const std::filesystem::path& caseDir, std::ostream& notes);

} // namespace periSlide
