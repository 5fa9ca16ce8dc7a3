#include "peridynamics/SolverSettings.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace periSlide {

namespace {
std::int64_t readCount(const Dictionary& d, const std::string& key, std::int64_t fallback, const std::string& meaning)
{
    return d.getOrDefault<std::int64_t>(key, fallback, Range::nonNegative().meaning("(" + meaning + "; 0 keeps all)"));
}

void readDiskControl(const Dictionary& d, SolverSettings& s)
{
    s.purgeWrite = readCount(d, "purgeWrite", 0, "the number of newest write times kept");
    s.purgeRestart = readCount(d, "purgeRestart", 1, "the number of newest restarts kept");
    s.writeAllFieldsAtEnd = d.getOrDefault<bool>("writeAllFieldsAtEnd", true);
    if (d.found("restartInterval")) {
        s.restartInterval = d.get<double>("restartInterval");
        // A restart is written at a write time: at every k-th one.
        const double k = s.restartInterval / s.writeInterval;
        const double whole = std::round(k);
        if (!(whole >= 1) || std::abs(k - whole) > 1e-9 * whole) {
            auto text = [](double x) { // 3 x 0.1 as 0.3
                std::ostringstream os;
                os << std::setprecision(10) << x;
                return os.str();
            };
            const std::string w = text(s.writeInterval);
            throw InputError(d.entry("restartInterval").where,
                             "restartInterval " + formatNumber(s.restartInterval) + " must be a whole multiple of writeInterval " + w +
                                 " (" + w + ", " + text(2 * s.writeInterval) + ", " + text(3 * s.writeInterval) +
                                 ", ...): restarts are written at write times");
        }
    }
    d.markUsed("writeFields");
    if (!d.found("writeFields")) return;
    const Entry& e = d.entry("writeFields");
    const auto names = d.get<std::vector<std::string>>("writeFields");
    SolverSettings::FieldSelection selection;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const SourceLocation& where = e.values.front().items[i].where;
        if (std::find(selection.names.begin(), selection.names.end(), names[i]) != selection.names.end())
            throw InputError(where, "writeFields lists " + names[i] + " twice");
        selection.names.push_back(names[i]);
        selection.where.push_back(where);
    }
    s.writeFields = std::move(selection);
}
} // namespace

SolverSettings SolverSettings::read(const Dictionary& d)
{
    SolverSettings s;
    // Without deltaT the solver takes a fraction of the stable step (-1: not given).
    s.deltaT = d.getOrDefault<double>("deltaT", -1.0, Range::positive().meaning("(s; leave deltaT out for the stable step)"));
    s.allowUnstableDeltaT = d.getOrDefault<bool>("allowUnstableDeltaT", false);
    s.endTime = d.get<double>("endTime", Range::positive().meaning("(s)"));
    s.writeByTime = d.getWordOrDefault("writeControl", "timeStep", {"timeStep", "runTime"}) == "runTime";
    s.writeInterval = d.getOrDefault<double>("writeInterval", s.writeByTime ? s.endTime / 10 : 500.0,
                                             s.writeByTime ? Range::positive().meaning("(s)") : Range::atLeast(1).meaning("(steps)"));
    s.logInterval = d.getOrDefault<std::int64_t>("logInterval", 1000, Range::atLeast(1).meaning("(steps)"));
    s.startFromLatestTime = d.getWordOrDefault("startFrom", "startTime", {"startTime", "latestTime"}) == "latestTime";
    readDiskControl(d, s);
    if (!d.found("stages")) {
        StageSettings st;
        st.name = "dynamic";
        s.stages.push_back(st);
        return s;
    }
    const Dictionary& stages = d.subDict("stages");
    for (const auto& name : stages.subDictKeys()) {
        const Dictionary& sd = stages.subDict(name);
        StageSettings st;
        st.name = name;
        st.geostatic = sd.getWord("type", {"geostatic", "dynamic"}) == "geostatic";
        st.duration = sd.getOrDefault<double>("duration", -1.0, Range::positive().meaning("(s; leave it out to run to endTime)"));
        if (st.geostatic) {
            st.dampingCoefficient = sd.getOrDefault<double>("dampingCoefficient", -1.0, Range::nonNegative().meaning("(1/s)"));
            st.kineticEnergyTolerance = sd.getOrDefault<double>("kineticEnergyTolerance", 1e-5, Range::nonNegative().meaning("(0 runs the whole duration)"));
            st.elasticOnly = sd.getOrDefault<bool>("elasticOnly", false);
        } else {
            st.dampingCoefficient = sd.getOrDefault<double>("dampingCoefficient", 0.0, Range::nonNegative().meaning("(1/s)"));
            st.groundMotion = sd.getOrDefault<bool>("groundMotion", false);
        }
        st.resetDisplacement = sd.getOrDefault<bool>("resetDisplacement", false);
        s.stages.push_back(st);
    }
    if (s.stages.empty()) throw InputError(stages.where(), "'stages' lists no stage");
    return s;
}

SolverSettings::TimeStep SolverSettings::adjustedDeltaT(double dt) const
{
    if (!writeByTime) return {dt, ""};
    const double ratio = writeInterval / dt, whole = std::round(ratio);
    if (whole >= 1 && std::abs(ratio - whole) <= 1e-9 * whole) return {dt, ""};
    const double n = std::ceil(ratio);
    const double adjusted = writeInterval / n;
    std::ostringstream why;
    why << std::setprecision(6) << "shortened from " << dt << " s to writeInterval " << writeInterval << " s / "
        << static_cast<std::int64_t>(n) << " steps, so that every write time is a whole number of steps";
    return {adjusted, why.str()};
}

SolverSettings::EndSteps SolverSettings::endSteps(double dt) const
{
    const double n = endTime / dt, whole = std::round(n);
    if (std::abs(n - whole) <= 1e-6) return {std::llround(whole), 0.0};
    const auto full = static_cast<std::int64_t>(std::floor(n));
    return {full, endTime - static_cast<double>(full) * dt};
}

std::int64_t SolverSettings::writeIntervalSteps(double dt) const
{
    if (!writeByTime) return std::max<std::int64_t>(1, std::llround(writeInterval));
    return std::max<std::int64_t>(1, std::llround(writeInterval / dt));
}

std::int64_t SolverSettings::restartIntervalSteps(double dt) const
{
    const std::int64_t writes = restartInterval > 0 ? std::max<std::int64_t>(1, std::llround(restartInterval / writeInterval)) : 1;
    return writes * writeIntervalSteps(dt);
}

std::vector<bool> SolverSettings::fieldsToWrite(const std::vector<std::string>& available) const
{
    if (!writeFields) return std::vector<bool>(available.size(), true);
    std::vector<bool> chosen(available.size(), false);
    for (std::size_t i = 0; i < writeFields->names.size(); ++i) {
        const auto& name = writeFields->names[i];
        const auto at = std::find(available.begin(), available.end(), name);
        if (at == available.end()) {
            std::string message = "writeFields: this case has no field '" + name + "'; it writes:";
            for (const auto& a : available) message += " " + a;
            const std::string guess = closestMatch(name, available);
            if (!guess.empty()) message += "; did you mean '" + guess + "'?";
            throw InputError(writeFields->where[i], message);
        }
        chosen[static_cast<std::size_t>(at - available.begin())] = true;
    }
    return chosen;
}


std::string SolverSettings::describeOutput(double dt, const std::vector<std::string>& available) const
{
    const auto chosen = fieldsToWrite(available);
    std::string fields;
    for (std::size_t k = 0; k < available.size(); ++k)
        if (chosen[k]) fields += (fields.empty() ? "" : " ") + available[k];
    const bool partial = std::find(chosen.begin(), chosen.end(), false) != chosen.end();
    std::string line = "Writing " + (fields.empty() ? std::string("no fields") : fields) + " every " +
                       std::to_string(writeIntervalSteps(dt)) + " steps" +
                       (partial && writeAllFieldsAtEnd ? " (every field at the end)" : "") + ", restart/ every " +
                       std::to_string(restartIntervalSteps(dt)) + " steps and at the end; keeping ";
    line += purgeWrite > 0 ? "the newest " + std::to_string(purgeWrite) + " write times" : std::string("every write time");
    line += purgeRestart == 0   ? std::string(" and every restart")
            : purgeRestart == 1 ? std::string(" and the newest restart")
                                : " and the newest " + std::to_string(purgeRestart) + " restarts";
    return line;
}

} // namespace periSlide
