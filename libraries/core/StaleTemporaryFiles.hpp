#pragma once
// A writer killed between writing its temporary copy and renaming it (core/AtomicFile) leaves
// .NAME.tmpPID-N behind, up to the size of the largest field. At the next start of an application
// on the case they go: only that pattern, only where PeriSlide writes (the case's own folder,
// constant/, system/, the time directories and postProcessing/, not a nested case such as a
// study's members), and only those whose process is gone (a live writer's, e.g. a solver running
// beside a post-processing utility, stay).

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

namespace periSlide {

/// The PID in a temporary file's name (.NAME.tmpPID-N), or nullopt when it is not one.
std::optional<long> temporaryFileWriter(const std::string& fileName);

/// Remove the temporary files of writers that no longer run; one line each to `notes`. Returns
/// how many were removed.
int removeStaleTemporaryFiles(const std::filesystem::path& caseDir, std::ostream& notes);

} // namespace periSlide
