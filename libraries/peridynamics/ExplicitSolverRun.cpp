// The time loop of ExplicitSolver: the stages in order, each step's checks and log line; the
// write times through WriteTimes.

#include "peridynamics/ExplicitSolver.hpp"

#include "core/TimeDirectories.hpp"
#include "peridynamics/WriteTimeNames.hpp"
#include "peridynamics/WriteTimes.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>

namespace periSlide {

template <int Dim> void ExplicitSolver<Dim>::useStageMaterial(const StageSettings& stage)
{
    if (stage.elasticOnly && !elasticPart_) elasticPart_ = material_->elasticPart();
    model_.useStressUpdate(stage.elasticOnly ? elasticPart_.get() : nullptr);
}

template <int Dim> std::string ExplicitSolver<Dim>::failureSummary() const
{
    if (!setup_.failure) return "";
    std::int64_t broken = 0;
    for (const auto flag : state_.bonds.intact) broken += !flag;
    const auto failed = failedParticles(model_.families(), state_.bonds);
    std::int64_t nFailed = 0;
    for (const double f : failed) nFailed += f > 0;
    return "  broken bonds " + std::to_string(broken / 2) + "  failed particles " + std::to_string(nFailed);
}

template <int Dim> std::string ExplicitSolver<Dim>::contactSummary() const
{
    if (!contact_) return "";
    return "  contacts " + std::to_string(contact_->nContacts()) + " (list builds " + std::to_string(contact_->nBuilds()) + ")";
}

template <int Dim> void ExplicitSolver<Dim>::advanceStage(const SolverSettings& settings, std::ostream& log)
{
    auto& s = state_;
    const StageSettings& done = settings.stages[s.stage];
    if (done.resetDisplacement) {
        s.origin = s.x;
        for (auto& v : s.v) v.setZero();
        log << "    displacement and velocity reset to zero at the end of stage " << done.name << " (stresses kept)\n";
    }
    ++s.stage;
    s.stageStartStep = s.step;
    s.peakKineticEnergy = 0;
    if (s.stage < static_cast<std::int64_t>(settings.stages.size()))
        log << "Stage " << settings.stages[s.stage].name << " starts at step " << s.step << "\n";
}

template <int Dim> void ExplicitSolver<Dim>::run(const SolverSettings& settings, double dt, const Case* c, std::ostream& log)
{
    auto& s = state_;
    // endTime in whole steps, and what remains as a shorter last step (none when it is whole).
    const auto [nTotal, lastStep] = settings.endSteps(dt);
    auto now = [&] { return static_cast<double>(s.step) * dt + s.partial; };
    auto atEnd = [&] { return s.step > nTotal || (s.step == nTotal && s.partial >= lastStep); };
    if (!restartRead_.empty() && restartTime_ >= 0) {
        // The restart counts steps: of another deltaT (another deltaT or writeInterval in the
        // controlDict since), they would be another time.
        if (std::abs(restartTime_ - now()) > 1e-6 * dt)
            throw IOError(restartRead_.string(), "restart state at t = " + formatNumber(restartTime_) + " s is step " +
                                                     std::to_string(s.step) + ", t = " + formatNumber(now()) +
                                                     " s with this deltaT " + formatNumber(dt) +
                                                     " s: written with another time step (deltaT or writeInterval changed "
                                                     "since?); set them back, or start again from t = 0 (Allclean)");
        restartTime_ = -1; // checked once: a later run() of this solver goes on from its own state
    }
    auto dampingOf = [&](const StageSettings& st) {
        return st.geostatic && st.dampingCoefficient < 0 ? defaultDamping() : std::max(0.0, st.dampingCoefficient);
    };
    const auto wall0 = std::chrono::steady_clock::now();
    const std::int64_t firstStep = s.step;
    // (Without a case nothing is written.)
    const auto names = c ? distinctTimeNamePrecision(settings, dt, c->outputSettings().timePrecision) : TimeNamePrecision{};
    if (!names.note.empty()) log << "    note: " << names.note << "\n";
    WriteTimes writes(c, settings, dt, names.precision, outputFieldNames());
    if (c) {
        const std::string resumed = resumedTimeIn(*c);
        if (!resumed.empty()) writes.resumedFrom(resumed, s.step, s.partial, resumed == timeName(now(), writes.timePrecision()));
    }
    auto writeNow = [&](bool last) {
        writes.write(last, s.step, s.partial, now(),
                     [&](const std::string& name, const std::vector<bool>& fields, bool restart) {
                         write(*c, name, now(), log, fields, restart);
                     },
                     log);
    };
    std::int64_t announced = -1;
    const auto nStages = static_cast<std::int64_t>(settings.stages.size());
    if (c) writeTimeInfo(*c, settings, dt);
    while (!atEnd() && s.stage < nStages) {
        const StageSettings& st = settings.stages[s.stage];
        // A stage with a duration ends on the step nearest to it; one without runs to endTime.
        const std::int64_t stageEnd =
            st.duration > 0 ? s.stageStartStep + std::llround(st.duration / dt) : std::numeric_limits<std::int64_t>::max();
        if (announced != s.stage) {
            log << "    stage " << st.name << (st.geostatic ? " (geostatic)" : " (dynamic)") << ": damping " << dampingOf(st)
                << " 1/s" << (st.groundMotion ? ", ground motion on" : "")
                << (st.elasticOnly ? ", elastic part of " + material_->type() + " only" : std::string()) << "\n";
            useStageMaterial(st);
            announced = s.stage;
            if (st.groundMotion && setup_.baseExcitation) {
                if (s.shakingStartStep < 0) {
                    s.shakingStartStep = s.stageStartStep;
                    if (c) writeTimeInfo(*c, settings, dt);
                }
                // The record against what the stage applies of it: from its start to its duration or endTime.
                const double start = static_cast<double>(s.stageStartStep) * dt;
                const double stop = st.duration > 0 ? std::min(settings.endTime, static_cast<double>(stageEnd) * dt) : settings.endTime;
                // The motion ends at its last non-zero acceleration (the table may go on in zeros:
                // prepareGroundMotion pads it).
                const double record = setup_.baseExcitation->duration();
                const double applied = std::max(0.0, stop - start);
                log << "    ground motion: record time 0 is t = " << start << " s (shakingStartTime)\n";
                if (record > applied + 0.5 * dt)
                    log << "    warning: the ground motion is cut by " << (st.duration > 0 && stop < settings.endTime ? "the stage's duration" : "endTime")
                        << ": its acceleration lasts " << record << " s (record time), stage " << st.name << " applies its first "
                        << applied << " s (t = " << start << " to " << stop << " s); its last " << record - applied
                        << " s are never applied\n";
            }
        }
        if (s.step >= stageEnd) {
            advanceStage(settings, log);
            continue;
        }
        // Steps of dt; the last one, to an endTime between steps, shorter (and, resumed from such an
        // end with a longer endTime, the first one completes it).
        double h = dt;
        const bool shortLast = s.step == nTotal;
        if (shortLast) h = lastStep - s.partial;
        else if (s.partial > 0) h = dt - s.partial;
        const double damping = dampingOf(st);
        const double tau = h == dt && s.partial == 0 ? static_cast<double>(s.step + 1 - s.stageStartStep) * dt
                                                     : static_cast<double>(s.step - s.stageStartStep) * dt + s.partial + h;
        step(h, damping, bodyAcceleration(st, tau));
        if (shortLast) {
            --s.step; // step() counts whole steps
            s.partial = lastStep;
        } else {
            s.partial = 0;
        }
        if (firstFailure_ >= 0 && !failureAnnounced_) {
            log << "    t = " << now() << ": first particle failure (section 2.3), particle " << firstFailure_ << " at ("
                << model_.referencePositions()[firstFailure_].transpose() << ") in the reference configuration\n";
            failureAnnounced_ = true;
        }
        bool stageDone = false;
        if (!st.geostatic) {
            const double ke = kineticEnergy();
            if (ke > s.peakDynamicKineticEnergy) {
                s.peakDynamicKineticEnergy = ke;
                s.peakDynamicTime = now();
            }
        }
        if (st.geostatic) {
            const double ke = kineticEnergy();
            s.peakKineticEnergy = std::max(s.peakKineticEnergy, ke);
            if (s.step - s.stageStartStep > 10 && ke <= st.kineticEnergyTolerance * s.peakKineticEnergy) {
                log << "    stage " << st.name << " converged: kinetic energy " << ke << " J <= "
                    << st.kineticEnergyTolerance << " x its peak " << s.peakKineticEnergy << " J\n";
                stageDone = true;
            }
        }
        if ((s.partial == 0 && s.step % settings.logInterval == 0) || atEnd()) {
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
            const double perStep = elapsed / static_cast<double>(std::max<std::int64_t>(1, s.step - firstStep));
            log << "t = " << std::setprecision(6) << now() << "  step " << s.step << "  stage " << st.name
                << "  kinetic energy " << kineticEnergy() << " J  max |U| " << maxSpeed() << " m/s  ETA "
                << std::setprecision(3) << perStep * static_cast<double>(nTotal - s.step) << " s" << failureSummary() << contactSummary() << std::endl // flushed: a log file shows the progress
                << std::setprecision(6);
        }
        // A converged stage ends before the write, so that a restart written here resumes in the
        // next stage exactly as the uninterrupted run goes on.
        if (stageDone) advanceStage(settings, log);
        // The run's last step: endTime, or the end of the last stage (whose end, e.g. a
        // displacement reset, follows at the next pass, after this write, as it always has).
        const bool runEnds = atEnd() || s.stage == nStages || (!stageDone && s.stage == nStages - 1 && s.step >= stageEnd);
        if (writes.due(s.step, s.partial) || runEnds) writeNow(runEnds);
    }
    if (s.peakDynamicKineticEnergy > 0) {
        const double ke = kineticEnergy(), fraction = ke / s.peakDynamicKineticEnergy;
        if (fraction > restKineticEnergyFraction)
            log << "    warning: the run ends before the slope comes to rest: kinetic energy " << ke << " J at t = " << now()
                << " s is " << fraction << " of its peak " << s.peakDynamicKineticEnergy << " J (t = " << s.peakDynamicTime
                << " s) in the dynamic stages, above " << restKineticEnergyFraction << " (at rest), max |U| " << maxSpeed()
                << " m/s; a longer endTime lets it settle (an undamped elastic body rings on: compare the run-out's last write times)\n";
        else
            log << "    at rest at the end: kinetic energy " << ke << " J, " << fraction << " of its peak " << s.peakDynamicKineticEnergy
                << " J (t = " << s.peakDynamicTime << " s), below " << restKineticEnergyFraction << "\n";
    }
    writeNow(true);
    writes.finish(log);
    model_.useStressUpdate(nullptr); // the material itself again, whichever stage the run ended in
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double steps = static_cast<double>(s.step - firstStep);
    log << "\nEnd: " << steps << " steps in " << wall << " s wall time, "
        << (wall > 0 ? steps * static_cast<double>(model_.nBonds()) / wall : 0.0) << " bond updates per second ("
        << model_.nBonds() << " bonds, " << omp_get_max_threads() << " threads)\n"
        << "    of which writing " << writes.seconds() << " s (" << writes.count() << " write times)" << std::endl;
}

template void ExplicitSolver<2>::run(const SolverSettings&, double, const Case*, std::ostream&);
template void ExplicitSolver<3>::run(const SolverSettings&, double, const Case*, std::ostream&);

template void ExplicitSolver<2>::useStageMaterial(const StageSettings&);
template std::string ExplicitSolver<2>::failureSummary() const;
template std::string ExplicitSolver<2>::contactSummary() const;
template void ExplicitSolver<2>::advanceStage(const SolverSettings&, std::ostream&);
template void ExplicitSolver<3>::useStageMaterial(const StageSettings&);
template std::string ExplicitSolver<3>::failureSummary() const;
template std::string ExplicitSolver<3>::contactSummary() const;
template void ExplicitSolver<3>::advanceStage(const SolverSettings&, std::ostream&);
} // namespace periSlide
