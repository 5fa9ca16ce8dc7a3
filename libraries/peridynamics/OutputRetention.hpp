#pragma once
// What of a run's output stays on disk: purgeWrite and purgeRestart of system/controlDict (see
// SolverSettings.hpp). Told of each write time once it is completely on disk, it removes the
// restart/ folders beyond the newest purgeRestart restarts, then the time directories beyond the
// newest purgeWrite write times, except those that hold a restart still kept (so never the newest
// complete restart) and the start time 0 (the initial fields are input). Only the write times it is
// told of are candidates: this run's, and the time the run resumed from.

#include "core/Case.hpp"

#include <cstdint>
#include <deque>
#include <ostream>
#include <string>

namespace periSlide {

class OutputRetention {
public:
    /// purgeWrite, purgeRestart: the newest write times and restarts kept; 0 keeps all.
    OutputRetention(const Case& c, std::int64_t purgeWrite, std::int64_t purgeRestart);

    /// The run resumed from the complete restart in time directory `timeName`: the oldest write
    /// time and restart of this run.
    void resumedFrom(const std::string& timeName);
    /// Write time `timeName` is completely on disk, with a complete restart/ when `restart`: removes
    /// what is no longer kept, each removal a line in `log`. A folder that cannot be removed is a
    /// warning there (the run goes on: e.g. a file in it held open on NFS).
    void published(const std::string& timeName, bool restart, std::ostream& log);

private:
    void remove(const std::filesystem::path& path, const std::string& why, std::ostream& log) const;
    const Case& case_;
    std::int64_t purgeWrite_, purgeRestart_;
    std::deque<std::string> times_;    // oldest first
    std::deque<std::string> restarts_; // the times whose restart/ is kept, oldest first
};

} // namespace periSlide
