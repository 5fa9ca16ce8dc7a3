#pragma once
// Handing a study's members out, three ways, all running the same member cases the same way (so
// the results are the same bits whichever is used):
//   - locally: N members at once, T OpenMP threads each, a progress line, a log per member;
//   - Slurm: a job-array script, one member per array task (`sbatch --array`), submitted on request;
//   - MPI: `mpirun -np P pdStudy run -parallel`, a task farm over the ranks.
// Finished members are never run again; interrupted ones resume from their latest restart (their
// Allrun's solver has startFrom latestTime); failed ones are left unless asked (retryFailed) and
// are reported with the end of their log.

#include "studies/StudyManifest.hpp"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace periSlide {

struct RunSelection {
    bool retryFailed = false;                 // run failed members again too
    std::vector<std::string> only;            // only these members (empty: all)
};

/// The indices of the members to run: not finished, not failed (unless retryFailed), not running
/// in another process when `skipRunning` (said on `log`), in order. Finished members of a
/// `keep summary` study are trimmed on the way.
std::vector<std::size_t> membersToRun(const std::filesystem::path& root, const StudyManifest& manifest, const RunSelection& selection,
                                      bool skipRunning = false, std::ostream* log = nullptr);

struct LocalRunOptions {
    int workers = 1;
    int threads = 1;
    double progressInterval = 30; // seconds between progress lines while nothing finishes
};

/// The default members-at-once and threads-per-member for `cores` cores (see the .cpp for the
/// measurement it follows).
LocalRunOptions defaultLocalRunOptions(int cores);

/// Run the selected members on this machine. Returns the number that failed.
int runStudyLocally(const std::filesystem::path& root, const StudyManifest& manifest, const RunSelection& selection,
                    const LocalRunOptions& options, std::ostream& log);

struct SlurmOptions {
    int threads = 1;              // --cpus-per-task, and OMP_NUM_THREADS of each member
    int maxConcurrent = 0;        // the array's %M (0: Slurm's limit)
    std::string partition;        // --partition
    std::string timeLimit;        // --time, e.g. 01:00:00
    std::string memoryPerTask;    // --mem, e.g. 2G
    std::string extra;            // further sbatch options, as given
    bool submit = false;          // run sbatch
    bool wait = false;            // sbatch --wait: return when the array has ended
};

/// Write `<study>/slurm/pdStudy.sbatch` for the selected members and, with `submit`, submit it.
/// Returns the script's path; the job id is printed to `log`.
std::filesystem::path runStudyWithSlurm(const std::filesystem::path& root, const StudyManifest& manifest,
                                        const RunSelection& selection, const SlurmOptions& options, std::ostream& log);

/// Under mpirun: rank 0 hands the selected members out one at a time to the ranks that ask (itself
/// included, between its own members), each runs them with `threads` threads. Initialises and
/// finalises MPI. Returns the number of members that failed (on every rank).
int runStudyWithMpi(const std::filesystem::path& root, const StudyManifest& manifest, const RunSelection& selection, int threads,
                    int* argc, char*** argv, std::ostream& log);

} // namespace periSlide
