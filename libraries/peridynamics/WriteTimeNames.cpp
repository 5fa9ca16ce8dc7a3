#include "peridynamics/WriteTimeNames.hpp"

#include "core/TimeDirectories.hpp"

#include <algorithm>
#include <cstdint>
#include <set>
#include <vector>

namespace periSlide {

namespace {
// The times to tell apart: 0, every write interval and endTime. Names collide first where the
// times are largest (the spacing is the same, the digits go to the integer part): of a very long
// series only the last two million are checked.
std::vector<double> writeTimes(const SolverSettings& settings, double dt)
{
    const auto end = settings.endSteps(dt);
    const std::int64_t every = settings.writeIntervalSteps(dt);
    const std::int64_t count = end.fullSteps / every;
    constexpr std::int64_t most = 2000000;
    std::vector<double> t{0.0};
    for (std::int64_t k = std::max<std::int64_t>(1, count - most); k <= count; ++k) t.push_back(static_cast<double>(k * every) * dt);
    const double last = static_cast<double>(end.fullSteps) * dt + end.lastStep;
    if (last > t.back()) t.push_back(last);
    return t;
}

bool distinct(const std::vector<double>& times, int precision, std::string& clash)
{
    std::set<std::string> names;
    for (double t : times) {
        const std::string name = timeName(t, precision);
        if (!names.insert(name).second) {
            clash = name;
            return false;
        }
    }
    return true;
}
} // namespace

TimeNamePrecision distinctTimeNamePrecision(const SolverSettings& settings, double dt, int precision)
{
    const std::vector<double> times = writeTimes(settings, dt);
    std::string clash;
    if (distinct(times, precision, clash)) return {precision, ""};
    const std::string first = clash;
    int p = precision;
    while (p < 17 && !distinct(times, p, clash)) ++p;
    return {p, "timePrecision raised from " + std::to_string(precision) + " to " + std::to_string(p) +
                   ": at " + std::to_string(precision) + " significant digits two write times would both be named " + first +
                   " (the later overwriting the earlier)"};
}

} // namespace periSlide
