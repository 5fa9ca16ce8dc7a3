#pragma once
// The write times of one run of the explicit solver (the disk control of SolverSettings.hpp):
// what each holds (the writeFields; a restart every restartInterval and at the end; every field at
// the end with writeAllFieldsAtEnd; at a time already written, only what it lacks), their
// publication in the background while the steps go on (parallel/DeferredPublication: the next write
// time, and the end of the run, waits for the last one first and reports a failure of it), and,
// once one is on disk, what purgeWrite and purgeRestart no longer keep (OutputRetention; a kill in
// between leaves more on disk, never less than a complete write time and a complete restart).

#include "core/Case.hpp"
#include "parallel/DeferredPublication.hpp"
#include "peridynamics/OutputRetention.hpp"
#include "peridynamics/SolverSettings.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace periSlide {

class WriteTimes {
public:
    /// Writes one write time: (its name, the fields chosen, whether with a restart).
    using Writer = std::function<void(const std::string& name, const std::vector<bool>& fields, bool restart)>;

    /// For case c (nullptr: nothing is written), time step dt and the solver's fields `fieldNames`
    /// (a writeFields name not among them is an InputError here).
    /// timePrecision: the digits of the folder names (distinctTimeNamePrecision's, WriteTimeNames.hpp).
    WriteTimes(const Case* c, const SolverSettings& settings, double dt, int timePrecision, const std::vector<std::string>& fieldNames);

    /// The run resumed from the restart in time directory `name` of the case; `atCurrentTime`: it
    /// is the state now (a run that ends there need not rewrite it).
    void resumedFrom(const std::string& name, std::int64_t step, double partial, bool atCurrentTime);
    /// Whether (step, partial) is an ordinary write time (every writeInterval).
    bool due(std::int64_t step, double partial) const { return partial == 0 && step % writeEvery_ == 0; }
    /// The write time at (step, partial), time t; `last`: the run's last (a restart, and every field
    /// with writeAllFieldsAtEnd).
    void write(bool last, std::int64_t step, double partial, double t, const Writer& writer, std::ostream& log);
    /// Wait for the last write time to be on disk (and remove what is no longer kept).
    void finish(std::ostream& log);

    int timePrecision() const { return timePrecision_; }
    /// The steps' wait for the write times (s), and the number of write times of this run.
    double seconds() const { return seconds_; }
    int count() const { return count_; }

private:
    struct WriteTime {
        std::int64_t step = -1;
        double partial = 0;
        std::string name;
        bool restart = false;
        std::vector<bool> fields;
    };
    void waitForPublication(std::ostream& log);

    const Case* case_;
    bool writeAllFieldsAtEnd_;
    std::int64_t writeEvery_, restartEvery_;
    int timePrecision_;
    std::vector<bool> selected_, every_;
    std::optional<OutputRetention> retention_;
    std::unique_ptr<DeferredPublication> publishing_;
    WriteTime newest_;   // the newest write time of this run, with all that was written into it
    WriteTime inFlight_; // what its last write added, being published
    double seconds_ = 0;
    int count_ = 0;
};

} // namespace periSlide
