#include "peridynamics/OutputRetention.hpp"

#include "core/CompleteTimes.hpp"

#include <algorithm>
#include <system_error>

namespace periSlide {

namespace {
bool contains(const std::deque<std::string>& names, const std::string& name)
{
    return std::find(names.begin(), names.end(), name) != names.end();
}
} // namespace

OutputRetention::OutputRetention(const Case& c, std::int64_t purgeWrite, std::int64_t purgeRestart)
    : case_(c), purgeWrite_(purgeWrite), purgeRestart_(purgeRestart)
{
}

void OutputRetention::resumedFrom(const std::string& timeName)
{
    times_.push_front(timeName);
    restarts_.push_front(timeName);
}

void OutputRetention::published(const std::string& timeName, bool restart, std::ostream& log)
{
    if (!contains(times_, timeName)) times_.push_back(timeName);
    if (restart) {
        // (Already there only when rewritten in place, e.g. the time resumed from: now the newest.)
        restarts_.erase(std::remove(restarts_.begin(), restarts_.end(), timeName), restarts_.end());
        restarts_.push_back(timeName);
    }
    while (purgeRestart_ > 0 && static_cast<std::int64_t>(restarts_.size()) > purgeRestart_) {
        const std::string old = restarts_.front();
        restarts_.pop_front();
        const std::string why = "purgeRestart " + std::to_string(purgeRestart_);
        remove(case_.timePath(old) / "restart", why, log);
        // A time that held the restart only (writeFields ()) goes with it (and with its marker).
        if (old != "0" && holdsOnlyItsMarker(case_.timePath(old))) {
            remove(case_.timePath(old), why, log);
            times_.erase(std::remove(times_.begin(), times_.end(), old), times_.end());
        }
    }
    if (purgeWrite_ <= 0) return;
    // The newest purgeWrite stay; of the older ones those with a kept restart stay (and go once
    // their restart does).
    for (std::size_t i = 0; static_cast<std::int64_t>(times_.size() - i) > purgeWrite_;) {
        const std::string& name = times_[i];
        if (contains(restarts_, name) || name == "0") {
            ++i;
            continue;
        }
        remove(case_.timePath(name), "purgeWrite " + std::to_string(purgeWrite_), log);
        times_.erase(times_.begin() + static_cast<std::ptrdiff_t>(i));
    }
}

void OutputRetention::remove(const std::filesystem::path& path, const std::string& why, std::ostream& log) const
{
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
    if (ec) log << "    warning: could not remove " << path.string() << " (" << why << "): " << ec.message() << "\n";
    else log << "    removed " << path.string() << " (" << why << ")\n";
}

} // namespace periSlide
