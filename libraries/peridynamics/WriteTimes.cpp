#include "peridynamics/WriteTimes.hpp"

#include "core/Error.hpp"
#include "core/TimeDirectories.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace periSlide {

namespace {
double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

WriteTimes::WriteTimes(const Case* c, const SolverSettings& settings, double dt, int timePrecision,
                       const std::vector<std::string>& fieldNames)
    : case_(c), writeAllFieldsAtEnd_(settings.writeAllFieldsAtEnd), writeEvery_(settings.writeIntervalSteps(dt)),
      restartEvery_(settings.restartIntervalSteps(dt)), timePrecision_(timePrecision),
      selected_(settings.fieldsToWrite(fieldNames)), every_(fieldNames.size(), true)
{
    if (c) retention_.emplace(*c, settings.purgeWrite, settings.purgeRestart);
}

void WriteTimes::resumedFrom(const std::string& name, std::int64_t step, double partial, bool atCurrentTime)
{
    if (!retention_) return;
    retention_->resumedFrom(name);
    if (atCurrentTime) newest_ = {step, partial, name, true, std::vector<bool>(every_.size(), false)};
}

void WriteTimes::waitForPublication(std::ostream& log)
{
    if (!publishing_) return;
    publishing_->wait();
    publishing_.reset();
    retention_->published(inFlight_.name, inFlight_.restart, log);
}

void WriteTimes::write(bool last, std::int64_t step, double partial, double t, const Writer& writer, std::ostream& log)
{
    if (!case_) return;
    // The run's last write time has a restart (a longer endTime resumes from it) and, with
    // writeAllFieldsAtEnd, every field; at a time already written (the time a run resumed at its
    // end from, or written as the last in the loop), only what it lacks.
    const bool again = newest_.step == step && newest_.partial == partial;
    bool restart = last || (partial == 0 && step % restartEvery_ == 0);
    std::vector<bool> fields = last && writeAllFieldsAtEnd_ ? every_ : selected_;
    if (again) {
        restart = restart && !newest_.restart;
        for (std::size_t k = 0; k < fields.size(); ++k) fields[k] = fields[k] && !newest_.fields[k];
    }
    if (!restart && std::find(fields.begin(), fields.end(), true) == fields.end()) return;
    const auto start = std::chrono::steady_clock::now();
    waitForPublication(log);
    const std::string name = timeName(t, timePrecision_);
    if (!again && !restart) {
        // A restart/ already there is another run's (or an incomplete one): beside this run's
        // fields it would resume another history.
        std::error_code ec;
        std::filesystem::remove_all(case_->timePath(name) / "restart", ec);
        if (ec) throw IOError((case_->timePath(name) / "restart").string(), "cannot remove an earlier run's restart: " + ec.message());
    }
    publishing_ = std::make_unique<DeferredPublication>();
    writer(name, fields, restart);
    publishing_->publishInBackground();
    inFlight_ = {step, partial, name, restart, fields};
    if (again) {
        newest_.restart = newest_.restart || restart;
        for (std::size_t k = 0; k < fields.size(); ++k) newest_.fields[k] = newest_.fields[k] || fields[k];
    } else {
        newest_ = inFlight_;
        ++count_;
    }
    seconds_ += secondsSince(start);
}

void WriteTimes::finish(std::ostream& log)
{
    const auto start = std::chrono::steady_clock::now();
    waitForPublication(log);
    seconds_ += secondsSince(start);
}

} // namespace periSlide
