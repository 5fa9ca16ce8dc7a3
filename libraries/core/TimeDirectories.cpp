#include "core/TimeDirectories.hpp"

#include "core/CompleteTimes.hpp"

#include "core/Dictionary.hpp"
#include "core/FoamFile.hpp"
#include "core/Token.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace periSlide {

std::string timeName(double t, int precision)
{
    std::ostringstream os;
    os << std::setprecision(precision) << t;
    std::string s = os.str();
    return s == "-0" ? "0" : s;
}

namespace {
bool parseTime(const std::string& s, double& out)
{
    if (!isNumber(s)) return false;
    const char* first = s.data();
    if (*first == '+') ++first;
    auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), out);
    return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}
} // namespace

std::vector<TimeDirectory> listTimeDirectories(const std::filesystem::path& caseDir)
{
    std::vector<TimeDirectory> out;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(caseDir, ec)) {
        if (!entry.is_directory()) continue;
        std::string name = entry.path().filename().string();
        double t = 0;
        if (parseTime(name, t)) out.push_back({t, name});
    }
    if (ec) throw IOError(caseDir.string(), "cannot list the case folder: " + ec.message());
    std::sort(out.begin(), out.end(), [](const TimeDirectory& a, const TimeDirectory& b) { return a.value < b.value; });
    return out;
}

TimeSelection TimeSelection::parse(const std::string& spec)
{
    TimeSelection sel;
    std::stringstream ss(spec);
    std::string item;
    while (std::getline(ss, item, ',')) {
        item.erase(std::remove_if(item.begin(), item.end(), ::isspace), item.end());
        if (item.empty()) continue;
        auto colon = item.find(':');
        Range r{};
        if (colon == std::string::npos) {
            double t = 0;
            if (!parseTime(item, t)) throw Error("-time: '" + item + "' is not a time or a range a:b");
            r = {t, t};
        } else {
            std::string a = item.substr(0, colon), b = item.substr(colon + 1);
            r.lo = -HUGE_VAL;
            r.hi = HUGE_VAL;
            if (!a.empty() && !parseTime(a, r.lo)) throw Error("-time: '" + a + "' in '" + item + "' is not a time");
            if (!b.empty() && !parseTime(b, r.hi)) throw Error("-time: '" + b + "' in '" + item + "' is not a time");
            if (r.lo > r.hi) throw Error("-time: the range '" + item + "' is empty (start after end)");
        }
        sel.ranges_.push_back(r);
    }
    if (sel.ranges_.empty()) throw Error("-time: no time given (expected e.g. 0.5, 0.5:2, :2 or 1,2,3)");
    return sel;
}

bool TimeSelection::selects(double t, double tolerance) const
{
    // Names are rounded to timePrecision and a step may not land on the time asked for: half a
    // step of it is the time directory asked for.
    for (const auto& r : ranges_) {
        const double tolLo = tolerance > 0 ? tolerance : std::max(1e-12, 1e-6 * std::abs(r.lo));
        const double tolHi = tolerance > 0 ? tolerance : std::max(1e-12, 1e-6 * std::abs(r.hi));
        if (t >= r.lo - tolLo && t <= r.hi + tolHi) return true;
    }
    return false;
}

std::vector<TimeDirectory> selectTimes(const std::vector<TimeDirectory>& all, const TimeSelectOptions& options)
{
    std::vector<TimeDirectory> out;
    for (const auto& t : all) {
        if (options.noZero && t.value == 0.0) continue;
        bool chosen = !options.times && !options.latestTime;
        if (options.times && options.times->selects(t.value, options.tolerance)) chosen = true;
        if (chosen) out.push_back(t);
    }
    if (options.latestTime && !all.empty()) {
        const auto& last = all.back();
        bool present = std::any_of(out.begin(), out.end(), [&](const TimeDirectory& t) { return t.name == last.name; });
        if (!present && !(options.noZero && last.value == 0.0)) out.push_back(last);
    }
    return out;
}

} // namespace periSlide

namespace periSlide {

namespace {
std::optional<double> timeInfoEntry(const std::filesystem::path& caseDir, const std::string& key)
{
    const auto file = caseDir / "postProcessing" / "pdFoam" / "timeInfo";
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return std::nullopt;
    try {
        const Dictionary info = readDictionaryFile(file);
        if (!info.found(key)) return std::nullopt;
        return info.get<double>(key);
    } catch (const Error&) {
        return std::nullopt; // unreadable: as if absent
    }
}
} // namespace

double caseTimeStep(const std::filesystem::path& caseDir)
{
    const auto dt = timeInfoEntry(caseDir, "deltaT");
    return dt && *dt > 0 ? *dt : -1;
}

std::optional<double> caseShakingStartTime(const std::filesystem::path& caseDir)
{
    return timeInfoEntry(caseDir, "shakingStartTime");
}

std::vector<TimeDirectory> selectCaseTimes(const std::filesystem::path& caseDir, TimeSelectOptions options, std::ostream* notes)
{
    const auto all = notes ? completeTimeDirectories(caseDir, *notes) : listTimeDirectories(caseDir);
    const double dt = caseTimeStep(caseDir);
    if (options.tolerance <= 0 && dt > 0) options.tolerance = 0.5 * dt;
    auto chosen = selectTimes(all, options);
    if (chosen.empty() && (options.times || options.latestTime)) {
        std::string message = std::string(options.times ? "-time" : "-latestTime") + " selects no time directory of " +
                              caseDir.string() + " (";
        message += dt > 0 ? "tolerance half a step, " + timeName(0.5 * dt, 3) + " s" : std::string("tolerance 1e-6 relative");
        message += options.noZero ? ", without 0" : "";
        message += "); it has";
        if (all.empty()) message += " none";
        for (const auto& t : all) message += " " + t.name;
        throw Error(message);
    }
    return chosen;
}

} // namespace periSlide
