// The output of ExplicitSolver: the per-particle fields of a write time and the case's timeInfo.

#include "peridynamics/ExplicitSolver.hpp"

#include "core/CompleteTimes.hpp"
#include "parallel/ConcurrentJobs.hpp"
#include "parallel/DeferredPublication.hpp"
#include "core/FoamFile.hpp"
#include "peridynamics/DimensionVectors.hpp"

#include <functional>

namespace periSlide {

template <int Dim> std::vector<std::string> ExplicitSolver<Dim>::outputFieldNames() const
{
    std::vector<std::string> names{"D", "U", "sigma", "damage"};
    if (setup_.failure) names.emplace_back("failed");
    for (const auto& variable : material_->outputVariableNames()) names.push_back(variable);
    return names;
}

template <int Dim>
void ExplicitSolver<Dim>::writeOutputField(const std::filesystem::path& dir, const std::string& name, const FieldWriteOptions& opts) const
{
    if (name == "D") {
        std::vector<Vec> D(state_.x.size());
        for (std::size_t i = 0; i < D.size(); ++i) D[i] = state_.x[i] - state_.origin[i];
        writeField(dir / "D", toVector3<Dim>(D), opts);
    } else if (name == "U") {
        writeField(dir / "U", toVector3<Dim>(state_.v), opts);
    } else if (name == "sigma") {
        writeField(dir / "sigma", model_.averageStress(state_.bonds), opts);
    } else if (name == "damage") {
        writeField(dir / "damage", model_.damage(state_.bonds), opts);
    } else if (name == "failed") {
        writeField(dir / "failed", failedParticles(model_.families(), state_.bonds), opts);
    } else {
        writeField(dir / name,
                   averageInternalVariable(name, *material_, model_.families(), state_.bonds.stride, state_.bonds.internal,
                                           state_.bonds.intact),
                   opts);
    }
}

template <int Dim>
void ExplicitSolver<Dim>::write(const Case& c, const std::string& name, double time, std::ostream& log, const std::vector<bool>& fields,
                                bool withRestart) const
{
    const auto dir = c.timePath(name);
    removeTimeMarker(dir); // rewritten in place: partial until the new marker (core/CompleteTimes)
    const auto opts = c.outputSettings().fieldOptions(name);
    const auto names = outputFieldNames();
    std::vector<std::function<void()>> jobs;
    std::string written;
    for (std::size_t k = 0; k < names.size(); ++k) {
        if (!fields.at(k)) continue;
        jobs.emplace_back([this, &dir, &opts, &field = names[k]] { writeOutputField(dir, field, opts); });
        written += (written.empty() ? "" : " ") + names[k];
    }
    if (withRestart) {
        // The fields with the restart state's files (after them, the largest).
        writeRestart(dir / "restart", time, jobs);
        written += written.empty() ? "restart/" : " and restart/";
    } else {
        std::filesystem::create_directories(dir);
        runConcurrently(jobs);
    }
    writeTimeMarker(dir, time, name); // last: it marks the write time complete (core/CompleteTimes)
    log << "    wrote " << written << " to " << dir.string()
        << (DeferredPublication::current() ? " (synced to disk in the background)" : "") << std::endl; // flushed: a killed run's log ends at its last write time
}

template <int Dim> void ExplicitSolver<Dim>::writeTimeInfo(const Case& c, const SolverSettings& settings, double dt) const
{
    // What the readers of the case need of its times: the step (the -time tolerance is half of it)
    // and the record time 0 of the ground motion (VTK field data, the run-out history).
    Dictionary info;
    info.setValue("deltaT", dt);
    info.setValue("endTime", settings.endTime);
    if (state_.shakingStartStep >= 0) {
        info.setValue("shakingStartTime", static_cast<double>(state_.shakingStartStep) * dt);
        info.setValue("shakingStartStep", state_.shakingStartStep);
    }
    const auto dir = c.postProcessing("pdFoam");
    std::filesystem::create_directories(dir);
    FoamFileHeader h;
    h.object = "timeInfo";
    h.location = "postProcessing/pdFoam";
    writeDictionaryFile(dir / "timeInfo", info, h);
}

template std::vector<std::string> ExplicitSolver<2>::outputFieldNames() const;
template void ExplicitSolver<2>::write(const Case&, const std::string&, double, std::ostream&, const std::vector<bool>&, bool) const;
template void ExplicitSolver<2>::writeTimeInfo(const Case&, const SolverSettings&, double) const;
template std::vector<std::string> ExplicitSolver<3>::outputFieldNames() const;
template void ExplicitSolver<3>::write(const Case&, const std::string&, double, std::ostream&, const std::vector<bool>&, bool) const;
template void ExplicitSolver<3>::writeTimeInfo(const Case&, const SolverSettings&, double) const;

template void ExplicitSolver<2>::writeOutputField(const std::filesystem::path&, const std::string&, const FieldWriteOptions&) const;
template void ExplicitSolver<3>::writeOutputField(const std::filesystem::path&, const std::string&, const FieldWriteOptions&) const;
} // namespace periSlide
