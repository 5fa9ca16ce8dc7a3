#pragma once
// Running one member of a study: its own Allrun, in its folder, with T OpenMP threads, its output
// in cases/<member>/log.Allrun. The runner keeps no state of its own that a kill could corrupt;
// a member's state is read from its folder:
//     finished     postProcessing/study/memberSummary exists (written after its Allrun succeeded)
//     running      another process holds cases/<member>/.pdStudy.lock (an flock held by the
//                  member's Allrun and everything it starts, released when the last of them ends,
//                  however they end)
//     failed       postProcessing/study/memberFailed exists (its exit status and the log's end)
//     interrupted  a time directory holds a complete restart/ (the solver resumes from it)
//     pending      none of these
// A finished member of a study with `keep summary` then keeps only the latest time directory
// (without its restart/), constant/ without the ground-motion table, postProcessing/ and its logs.

#include "studies/StudyManifest.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <sys/types.h>

namespace periSlide {

enum class MemberState { pending, interrupted, running, failed, finished };
const char* toString(MemberState s);

MemberState memberState(const std::filesystem::path& memberDir);

/// The last `lines` lines of the member's log.Allrun (and of the log of the application that
/// failed, when the Allrun names one), for a failure report.
std::string memberLogTail(const std::filesystem::path& memberDir, int lines = 10);

/// A member's Allrun started as a child process.
class MemberProcess {
public:
    /// Start `Allrun` of `memberDir` with `threads` OpenMP threads; nullopt when another process
    /// holds the member's lock (it is running elsewhere).
    static std::optional<MemberProcess> start(const std::filesystem::path& memberDir, int threads);
    pid_t pid() const { return pid_; }
    const std::filesystem::path& memberDir() const { return dir_; }
    double startedAt() const { return started_; }

    /// After the child exited with `waitStatus` (from waitpid): mark the member finished (and
    /// trim it, with keep summary) or failed. Returns whether it finished.
    bool complete(int waitStatus, const std::string& keep, int threads) const;

private:
    pid_t pid_ = -1;
    std::filesystem::path dir_;
    double started_ = 0;
};

/// Run a member in the foreground (start, wait, complete). Returns its state afterwards; a member
/// that is running elsewhere is waited for first, then run (its Allrun resumes where it stopped).
MemberState runMemberNow(const std::filesystem::path& memberDir, int threads, const std::string& keep);

/// Seconds since an arbitrary fixed point (steady clock).
double monotonicSeconds();

/// "1 h 02 min", "5 min 30 s", "12 s".
std::string formatDuration(double seconds);

} // namespace periSlide
