#include "peridynamics/SolverSettings.hpp"

#include <cmath>

namespace periSlide {

SolverSettings SolverSettings::read(const Dictionary& d)
{
    SolverSettings s;
    s.deltaT = d.getOrDefault<double>("deltaT", -1.0);
    s.allowUnstableDeltaT = d.getOrDefault<bool>("allowUnstableDeltaT", false);
    s.endTime = d.get<double>("endTime");
    if (!(s.endTime > 0)) throw InputError(d.entry("endTime").where, "endTime must be positive");
    s.writeByTime = d.getWordOrDefault("writeControl", "timeStep", {"timeStep", "runTime"}) == "runTime";
    s.writeInterval = d.getOrDefault<double>("writeInterval", s.writeByTime ? s.endTime / 10 : 500.0);
    if (!(s.writeInterval > 0)) throw InputError(d.entry("writeInterval").where, "writeInterval must be positive");
    s.logInterval = d.getOrDefault<std::int64_t>("logInterval", 1000);
    if (s.logInterval < 1) throw InputError(d.entry("logInterval").where, "logInterval must be >= 1");
    s.startFromLatestTime = d.getWordOrDefault("startFrom", "startTime", {"startTime", "latestTime"}) == "latestTime";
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
        st.duration = sd.getOrDefault<double>("duration", -1.0);
        if (st.geostatic) {
            st.dampingCoefficient = sd.getOrDefault<double>("dampingCoefficient", -1.0);
            st.kineticEnergyTolerance = sd.getOrDefault<double>("kineticEnergyTolerance", 1e-5);
            st.elasticOnly = sd.getOrDefault<bool>("elasticOnly", false);
        } else {
            st.dampingCoefficient = sd.getOrDefault<double>("dampingCoefficient", 0.0);
            st.groundMotion = sd.getOrDefault<bool>("groundMotion", false);
        }
        st.resetDisplacement = sd.getOrDefault<bool>("resetDisplacement", false);
        s.stages.push_back(st);
    }
    if (s.stages.empty()) throw InputError(stages.where(), "'stages' lists no stage");
    return s;
}

std::int64_t SolverSettings::writeIntervalSteps(double dt) const
{
    if (!writeByTime) return std::max<std::int64_t>(1, std::llround(writeInterval));
    return std::max<std::int64_t>(1, std::llround(writeInterval / dt));
}

} // namespace periSlide
