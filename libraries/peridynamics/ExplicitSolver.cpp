#include "peridynamics/ExplicitSolver.hpp"

#include "core/AtomicFile.hpp"
#include "core/CompleteTimes.hpp"
#include "core/ConcurrentJobs.hpp"
#include "core/DeferredPublication.hpp"
#include "core/FoamFile.hpp"
#include "peridynamics/OutputRetention.hpp"
#include "peridynamics/WriteTimeNames.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <memory>
#include <numbers>

namespace periSlide {

namespace {
// FNV-1a over the bytes of the reference positions and volumes, in particle order: the restart's
// per-particle and per-bond state belongs to these particles in this order only (a constant/particles
// rewritten since, by blockParticles or renumberParticles, has the same counts but other particles
// at the same indices).
template <int Dim>
std::string referenceFingerprint(const std::vector<Eigen::Matrix<double, Dim, 1>>& X, const std::vector<double>& volume)
{
    std::uint64_t hash = 14695981039346656037ull;
    auto add = [&](const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t k = 0; k < bytes; ++k) hash = (hash ^ p[k]) * 1099511628211ull;
    };
    for (const auto& x : X) add(x.data(), Dim * sizeof(double));
    add(volume.data(), volume.size() * sizeof(double));
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

// body(i) for every particle, each thread over the particles model.threadParticles gives it (those
// whose bonds it updates), so that their data stays in its core's caches; per-particle work, so any
// split gives the same bits.
template <int Dim, class Body> void forEachParticleOnItsThread(const PeridynamicModel<Dim>& model, Body&& body)
{
#pragma omp parallel if (static_cast<std::int64_t>(model.nParticles()) >= parallelThreshold)
    {
        const auto [first, last] = model.threadParticles(omp_get_thread_num(), omp_get_num_threads());
        for (std::size_t i = first; i < last; ++i) body(i);
    }
}

template <int Dim> std::vector<Vector3> toVector3(const std::vector<Eigen::Matrix<double, Dim, 1>>& v)
{
    std::vector<Vector3> out(v.size(), Vector3::Zero());
    for (std::size_t i = 0; i < v.size(); ++i) out[i].template head<Dim>() = v[i];
    return out;
}
template <int Dim> std::vector<Eigen::Matrix<double, Dim, 1>> fromVector3(const std::vector<Vector3>& v)
{
    std::vector<Eigen::Matrix<double, Dim, 1>> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i].template head<Dim>();
    return out;
}
} // namespace

template <int Dim>
ExplicitSolver<Dim>::ExplicitSolver(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                    std::unique_ptr<ConstitutiveModel> material, const Vec& g)
    : gravity(g), material_(std::move(material)), modelStorage_(makePeridynamicModel<Dim>(cloud, properties, *material_)),
      model_(*modelStorage_)
{
    rho_ = material_->density();
    dx_ = cloud.dx > 0 ? cloud.dx : properties.horizon / properties.horizonFactor;
    horizon_ = properties.horizon;
    const auto [lo, hi] = cloud.boundingBox();
    height_ = hi[Dim - 1] - lo[Dim - 1] + dx_;
    state_.x = model_.referencePositions();
    state_.origin = state_.x;
    state_.v.assign(state_.x.size(), Vec::Zero());
    state_.a.assign(state_.x.size(), Vec::Zero());
    state_.bonds = model_.initialState();
    force_.assign(state_.x.size(), Vec::Zero());
    referenceFingerprint_ = referenceFingerprint<Dim>(model_.referencePositions(), model_.volumes());
}

template <int Dim> void ExplicitSolver<Dim>::applyParticleFields(const ParticleFields& fields)
{
    applyParticlePropertyFields(fields, *material_, model_.families(), state_.bonds.stride, state_.bonds.internal);
}

template <int Dim> void ExplicitSolver<Dim>::useContact(const ContactSettings& settings)
{
    contact_.emplace(settings, model_, horizon_, dx_);
    contactForce_.assign(state_.x.size(), Vec::Zero());
}

template <int Dim> double ExplicitSolver<Dim>::contactEnergy()
{
    if (!contact_) return 0;
    contact_->prepare(state_.x, state_.bonds.intact);
    return contact_->energy(state_.x, state_.bonds.intact);
}

template <int Dim> double ExplicitSolver<Dim>::cflTimeStep() const
{
    return dx_ / std::sqrt(material_->pWaveModulus() / rho_);
}

template <int Dim> double ExplicitSolver<Dim>::defaultDamping() const
{
    return 2.0 * std::numbers::pi * std::sqrt(material_->pWaveModulus() / rho_) / (2.0 * height_);
}

template <int Dim> double ExplicitSolver<Dim>::stableTimeStep(int iterations)
{
    // Power iteration on u -> -f(X + eps u) / (rho eps): its largest eigenvalue is omega_max^2 of
    // the linearised (elastic, unstressed) discretisation; Verlet is stable for dt < 2 / omega_max.
    const std::size_t n = model_.nParticles();
    std::vector<Vec> u(n), x(n), f;
    std::uint64_t seed = 12345;
    for (auto& ui : u)
        for (int d = 0; d < Dim; ++d) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            ui[d] = static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5;
        }
    const double eps = 1e-9 * dx_;
    double lambda = 0;
    for (int it = 0; it < iterations; ++it) {
        double norm = 0;
        for (const auto& ui : u) norm += ui.squaredNorm();
        norm = std::sqrt(norm);
        for (std::size_t i = 0; i < n; ++i) x[i] = model_.referencePositions()[i] + (eps / norm) * u[i];
        auto bonds = model_.initialState();
        model_.computeForces(x, bonds, f);
        double fnorm = 0;
        for (std::size_t i = 0; i < n; ++i) {
            u[i] = -f[i] / rho_;
            fnorm += u[i].squaredNorm();
        }
        lambda = std::sqrt(fnorm) / eps;
    }
    if (contact_) return 2.0 / std::sqrt(lambda + contact_->omegaSquaredBound());
    return 2.0 / std::sqrt(lambda);
}

template <int Dim> auto ExplicitSolver<Dim>::bodyAcceleration(const StageSettings& stage, double tau) const -> Vec
{
    Vec b = gravity;
    if (stage.groundMotion && groundMotion) b -= (*groundMotion)(tau) * groundMotion->direction.template head<Dim>();
    return b;
}

template <int Dim> void ExplicitSolver<Dim>::initialiseAccelerations(const Vec& body)
{
    model_.forcesFromStress(state_.x, state_.bonds, force_);
    if (contact_) {
        // Normal forces only: the friction needs the time step, and starts with the first step.
        contact_->prepare(state_.x, state_.bonds.intact);
        contact_->computeForces(state_.x, state_.v, state_.bonds.intact, 0.0, contactForce_);
        for (std::size_t i = 0; i < force_.size(); ++i) force_[i] += contactForce_[i];
    }
    const double inverseRho = 1.0 / rho_; // as step() does: the same bits
    for (std::size_t i = 0; i < force_.size(); ++i) state_.a[i] = force_[i] * inverseRho + body; // the damping force enters in step()
}

template <int Dim> void ExplicitSolver<Dim>::step(double dt, double c, const Vec& body)
{
    auto& s = state_;
    // Half kick (the damping force -c rho v of the first half-step uses v_n), velocity
    // constraints, drift, and the ground contact (section 2.5): one pass over the particles.
    forEachParticleOnItsThread(model_, [&](std::size_t i) {
        s.v[i] += 0.5 * dt * (s.a[i] - c * s.v[i]);
        boundaryConditions.applyTo(i, s.v[i]);
        s.x[i] += dt * s.v[i];
        if (ground) ground->enforce(s.x[i], s.v[i]);
    });
    // Every bond at the new positions (stress update, eq. 37-46, and force states), then failure
    // (section 2.3): bonds stretched beyond their limit and inverted particles, with the force
    // states of every particle that lost bonds recomputed.
    model_.updateBonds(s.x, s.bonds);
    if (failure) {
        const auto events = failure->apply(s.x, s.bonds, model_);
        if (events.failedParticles > 0 && firstFailure_ < 0) firstFailure_ = events.firstFailed;
    } else {
        model_.throwIfInverted();
    }
    // Contact between unbonded particles at the new positions, friction from v_n+1/2 (before the
    // loop below changes any velocity).
    if (contact_) {
        contact_->prepare(s.x, s.bonds.intact);
        contact_->computeForces(s.x, s.v, s.bonds.intact, dt, contactForce_);
    }
    // Forces gathered per particle, second half kick (damping implicit in v_n+1), constraints.
    // (Reciprocals: a division per particle and component was about 1 % of a step.)
    const double inverseRho = 1.0 / rho_, inverseDenominator = 1.0 / (1.0 + 0.5 * c * dt);
    const bool withContact = contact_.has_value();
    forEachParticleOnItsThread(model_, [&](std::size_t i) {
        Vec f = model_.forceDensity(i);
        if (withContact) f += contactForce_[i];
        s.a[i] = f * inverseRho + body;
        s.v[i] = (s.v[i] + 0.5 * dt * s.a[i]) * inverseDenominator;
        boundaryConditions.applyTo(i, s.v[i]);
    });
    ++s.step;
}

template <int Dim> double ExplicitSolver<Dim>::kineticEnergy() const
{
    // A serial sum in particle order: the same bits for any number of threads.
    double e = 0;
    for (std::size_t i = 0; i < state_.v.size(); ++i) e += 0.5 * mass(i) * state_.v[i].squaredNorm();
    return e;
}

template <int Dim> double ExplicitSolver<Dim>::maxSpeed() const
{
    double m = 0;
    for (const auto& v : state_.v) m = std::max(m, v.norm());
    return m;
}

template <int Dim> double ExplicitSolver<Dim>::elasticEnergy() const
{
    // The stored energy of the variational force state, sum_A V_A sum_xi alpha_xi W(sigma_xi),
    // with W the complementary energy density 1/2 sigma : D^-1 : sigma of the bond's stress.
    const auto& fam = model_.families();
    double e = 0;
    for (std::size_t A = 0; A < model_.nParticles(); ++A) {
        double w = 0;
        for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1]; ++b) {
            if (!state_.bonds.intact[b]) continue;
            w += model_.energyShare(b) * material_->elasticEnergyDensity(state_.bonds.stressTensor(b));
        }
        e += model_.volumes()[A] * w;
    }
    return e;
}

template <int Dim> void ExplicitSolver<Dim>::useStageMaterial(const StageSettings& stage)
{
    if (stage.elasticOnly && !elasticPart_) elasticPart_ = material_->elasticPart();
    model_.useStressUpdate(stage.elasticOnly ? elasticPart_.get() : nullptr);
}

template <int Dim> std::string ExplicitSolver<Dim>::failureSummary() const
{
    if (!failure) return "";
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
    const std::int64_t writeEvery = settings.writeIntervalSteps(dt);
    // (Without a case nothing is written.)
    const auto names = c ? distinctTimeNamePrecision(settings, dt, c->outputSettings().timePrecision) : TimeNamePrecision{};
    if (!names.note.empty()) log << "    note: " << names.note << "\n";
    const int timePrecision = names.precision;
    auto dampingOf = [&](const StageSettings& st) {
        return st.geostatic && st.dampingCoefficient < 0 ? defaultDamping() : std::max(0.0, st.dampingCoefficient);
    };
    const auto wall0 = std::chrono::steady_clock::now();
    const std::int64_t firstStep = s.step;
    // A write time's files reach the disk in the background while the steps go on; the next write
    // time (and the end of the run) waits for them first, and reports a failure of theirs. Only
    // then does what purgeWrite and purgeRestart no longer keep go (a kill in between leaves more
    // on disk, never less than a complete write time and a complete restart).
    std::unique_ptr<DeferredPublication> publishing;
    const std::int64_t restartEvery = settings.restartIntervalSteps(dt);
    const auto fieldNames = outputFieldNames();
    const std::vector<bool> selected = settings.fieldsToWrite(fieldNames), every(fieldNames.size(), true);
    std::optional<OutputRetention> retention;
    struct WriteTime {
        std::int64_t step = -1;
        double partial = 0;
        std::string name;
        bool restart = false;
        std::vector<bool> fields;
    };
    WriteTime newest;   // the newest write time of this run, with all that was written into it
    WriteTime inFlight; // what its last write added, being published
    if (c) {
        retention.emplace(*c, settings.purgeWrite, settings.purgeRestart);
        const std::string resumed = resumedTimeIn(*c);
        if (!resumed.empty()) {
            retention->resumedFrom(resumed);
            // Its restart is the state now: a run that ends here need not rewrite it.
            if (resumed == timeName(now(), timePrecision))
                newest = {s.step, s.partial, resumed, true, std::vector<bool>(fieldNames.size(), false)};
        }
    }
    auto secondsSince = [](std::chrono::steady_clock::time_point start) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    double writingSeconds = 0; // the steps' wait for the write times, in the summary
    int writeTimes = 0;
    auto waitForPublication = [&] {
        if (!publishing) return;
        publishing->wait();
        publishing.reset();
        retention->published(inFlight.name, inFlight.restart, log);
    };
    // The run's last write time has a restart (a longer endTime resumes from it) and, with
    // writeAllFieldsAtEnd, every field; at a time already written (the time a run resumed at its
    // end from, or written as the last in the loop), only what it lacks.
    auto writeNow = [&](bool last) {
        if (!c) return;
        const bool again = newest.step == s.step && newest.partial == s.partial;
        bool restart = last || (s.partial == 0 && s.step % restartEvery == 0);
        std::vector<bool> fields = last && settings.writeAllFieldsAtEnd ? every : selected;
        if (again) {
            restart = restart && !newest.restart;
            for (std::size_t k = 0; k < fields.size(); ++k) fields[k] = fields[k] && !newest.fields[k];
        }
        if (!restart && std::find(fields.begin(), fields.end(), true) == fields.end()) return;
        const auto start = std::chrono::steady_clock::now();
        waitForPublication();
        const std::string name = timeName(now(), timePrecision);
        if (!again && !restart) {
            // A restart/ already there is another run's (or an incomplete one): beside this run's
            // fields it would resume another history.
            std::error_code ec;
            std::filesystem::remove_all(c->timePath(name) / "restart", ec);
            if (ec) throw IOError((c->timePath(name) / "restart").string(), "cannot remove an earlier run's restart: " + ec.message());
        }
        publishing = std::make_unique<DeferredPublication>();
        write(*c, name, now(), log, fields, restart);
        publishing->publishInBackground();
        inFlight = {s.step, s.partial, name, restart, fields};
        if (again) {
            newest.restart = newest.restart || restart;
            for (std::size_t k = 0; k < fields.size(); ++k) newest.fields[k] = newest.fields[k] || fields[k];
        } else {
            newest = inFlight;
            ++writeTimes;
        }
        writingSeconds += secondsSince(start);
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
            if (st.groundMotion && groundMotion) {
                if (s.shakingStartStep < 0) {
                    s.shakingStartStep = s.stageStartStep;
                    if (c) writeTimeInfo(*c, settings, dt);
                }
                // The record against what the stage applies of it: from its start to its duration or endTime.
                const double start = static_cast<double>(s.stageStartStep) * dt;
                const double stop = st.duration > 0 ? std::min(settings.endTime, static_cast<double>(stageEnd) * dt) : settings.endTime;
                // The motion ends at its last non-zero acceleration (the table may go on in zeros:
                // prepareGroundMotion pads it).
                const auto& values = groundMotion->values();
                const auto& times = groundMotion->times();
                std::size_t last = values.size();
                while (last > 0 && values[last - 1] == 0.0) --last;
                const double record = last == 0 ? 0.0 : times[std::min(last, times.size() - 1)];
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
            const double elapsed = secondsSince(wall0);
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
        if ((s.partial == 0 && s.step % writeEvery == 0) || runEnds) writeNow(runEnds);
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
    const auto start = std::chrono::steady_clock::now();
    waitForPublication();
    writingSeconds += secondsSince(start);
    model_.useStressUpdate(nullptr); // the material itself again, whichever stage the run ended in
    const double wall = secondsSince(wall0);
    const double steps = static_cast<double>(s.step - firstStep);
    log << "\nEnd: " << steps << " steps in " << wall << " s wall time, "
        << (wall > 0 ? steps * static_cast<double>(model_.nBonds()) / wall : 0.0) << " bond updates per second ("
        << model_.nBonds() << " bonds, " << omp_get_max_threads() << " threads)\n"
        << "    of which writing " << writingSeconds << " s (" << writeTimes << " write times)" << std::endl;
}

template <int Dim> std::vector<std::string> ExplicitSolver<Dim>::outputFieldNames() const
{
    std::vector<std::string> names{"D", "U", "sigma", "damage"};
    if (failure) names.emplace_back("failed");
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

template <int Dim>
void ExplicitSolver<Dim>::writeRestart(const std::filesystem::path& dir, double time,
                                       const std::vector<std::function<void()>>& alsoWrite) const
{
    std::filesystem::create_directories(dir);
    removeRestartMarker(dir);
    // All files at once on the solver's threads, the per-bond arrays (about 6 MB of the tutorial's
    // 6.3 a write time) first; restartProperties, which marks the restart complete, after all of them.
    static const FieldWriteOptions bin{WriteFormat::binary, 17, "restart"};
    const auto& s = state_;
    std::vector<std::function<void()>> files;
    files.emplace_back([&] { writeField(dir / "bondInternal", s.bonds.internalByBond(), bin); });
    files.emplace_back([&] {
        std::vector<SymmTensor> stress(model_.nBonds());
        for (std::size_t b = 0; b < stress.size(); ++b)
            for (int k = 0; k < 6; ++k) stress[b].component[k] = s.bonds.stress[k * s.bonds.stride + b];
        writeField(dir / "bondStress", stress, bin);
    });
    files.emplace_back([&] { writeField(dir / "bondIntact", std::vector<label>(s.bonds.intact.begin(), s.bonds.intact.end()), bin); });
    files.emplace_back([&] { writeField(dir / "x", toVector3<Dim>(s.x), bin); });
    files.emplace_back([&] { writeField(dir / "v", toVector3<Dim>(s.v), bin); });
    files.emplace_back([&] { writeField(dir / "a", toVector3<Dim>(s.a), bin); });
    files.emplace_back([&] { writeField(dir / "origin", toVector3<Dim>(s.origin), bin); });
    files.emplace_back([&] { writeField(dir / "counters", std::vector<label>{s.step, s.stage, s.stageStartStep, s.shakingStartStep}, bin); });
    files.emplace_back([&] {
        writeField(dir / "scalars", std::vector<double>{s.peakKineticEnergy, time, s.partial, s.peakDynamicKineticEnergy, s.peakDynamicTime}, bin);
    });
    if (contact_) files.emplace_back([&] { writeField(dir / "contactDistance", contact_->pairDistances(), bin); });
    files.insert(files.end(), alsoWrite.begin(), alsoWrite.end());
    runConcurrently(files);
    writeRestartProperties(dir);
}

template <int Dim> void ExplicitSolver<Dim>::removeRestartMarker(const std::filesystem::path& dir) const
{
    // A restart/ rewritten in place (a run again over its own time folders) is incomplete until its
    // new restartProperties appears: the old one goes first, so that a rewrite that fails or is
    // killed half-way never leaves the old marker beside a mixture of old and new arrays.
    std::error_code ec;
    std::filesystem::remove(dir / "restartProperties", ec);
    if (ec) throw IOError((dir / "restartProperties").string(), "cannot remove the old restart marker: " + ec.message());
}

template <int Dim> void ExplicitSolver<Dim>::writeRestartProperties(const std::filesystem::path& dir) const
{
    const auto& s = state_;
    Dictionary info;
    info.setValue("nDim", Dim);
    info.setValue("nParticles", static_cast<std::int64_t>(model_.nParticles()));
    info.setValue("nBonds", static_cast<std::int64_t>(model_.nBonds()));
    info.setValue("model", material_->type());
    info.setValue("nInternalVariables", s.bonds.nInternal);
    info.setValue("referenceFingerprint", referenceFingerprint_);
    info.setValue("step", s.step);
    info.setValue("stage", s.stage);
    writeDictionaryFile(dir / "restartProperties", info, {"dictionary", "restartProperties", "restart"});
}

template <int Dim> void ExplicitSolver<Dim>::readRestart(const std::filesystem::path& dir)
{
    const Dictionary info = readDictionaryFile(dir / "restartProperties");
    auto expect = [&](const std::string& key, std::int64_t value) {
        if (info.get<std::int64_t>(key) != value)
            throw InputError(info.entry(key).where, "restart state has " + key + " " + std::to_string(info.get<std::int64_t>(key)) +
                                                        ", this case has " + std::to_string(value) + ": it belongs to another set-up");
    };
    expect("nDim", Dim);
    expect("nParticles", static_cast<std::int64_t>(model_.nParticles()));
    expect("nBonds", static_cast<std::int64_t>(model_.nBonds()));
    expect("nInternalVariables", state_.bonds.nInternal);
    if (info.get<std::string>("model") != material_->type())
        throw InputError(info.entry("model").where, "restart state was written with model " + info.get<std::string>("model"));
    if (!info.found("referenceFingerprint"))
        throw IOError((dir / "restartProperties").string(),
                      "no referenceFingerprint: written by an earlier PeriSlide, for particles perhaps in another order "
                      "(blockParticles now writes them column by column); start again from t = 0 (Allclean)");
    if (info.get<std::string>("referenceFingerprint") != referenceFingerprint_)
        throw InputError(info.entry("referenceFingerprint").where,
                         "restart state was written for other reference particles (other positions, volumes or order: "
                         "constant/particles rewritten since, e.g. by blockParticles or renumberParticles); start again "
                         "from t = 0 (Allclean)");
    info.markUsed("step");
    info.markUsed("stage");
    auto& s = state_;
    s.x = fromVector3<Dim>(readField<Vector3>(dir / "x"));
    s.v = fromVector3<Dim>(readField<Vector3>(dir / "v"));
    s.a = fromVector3<Dim>(readField<Vector3>(dir / "a"));
    s.origin = fromVector3<Dim>(readField<Vector3>(dir / "origin"));
    const auto stress = readField<SymmTensor>(dir / "bondStress");
    if (stress.size() != model_.nBonds())
        throw IOError((dir / "bondStress").string(), "restart state has " + std::to_string(stress.size()) + " bonds, this case " +
                                                         std::to_string(model_.nBonds()));
    for (std::size_t b = 0; b < stress.size(); ++b) {
        // Plane strain has no out-of-plane shear, and its stress update relies on it (it neither
        // reads nor writes sigma_xz, sigma_yz).
        if (Dim == 2 && (stress[b].component[2] != 0.0 || stress[b].component[4] != 0.0))
            throw IOError((dir / "bondStress").string(), "bond " + std::to_string(b) +
                                                             " has an out-of-plane shear stress (xz or yz), impossible in plane strain");
        for (int k = 0; k < 6; ++k) s.bonds.stress[k * s.bonds.stride + b] = stress[b].component[k];
    }
    const auto internal = readField<double>(dir / "bondInternal");
    const auto intact = readField<label>(dir / "bondIntact");
    if (internal.size() != static_cast<std::size_t>(s.bonds.nInternal) * s.bonds.nBonds || intact.size() != s.bonds.intact.size())
        throw IOError(dir.string(), "restart state: bondInternal or bondIntact is of another size than this case's bonds");
    s.bonds.setInternalByBond(internal);
    for (std::size_t b = 0; b < intact.size(); ++b) s.bonds.intact[b] = static_cast<std::uint8_t>(intact[b]);
    const auto counters = readField<label>(dir / "counters");
    const auto scalars = readField<double>(dir / "scalars");
    // (3 counters and 2 scalars: written before the shortened last step and the shaking start.)
    if ((counters.size() != 3 && counters.size() != 4) || (scalars.size() != 2 && scalars.size() != 5) || s.x.size() != model_.nParticles())
        throw IOError((dir).string(), "restart state is incomplete or of another size");
    s.step = counters[0];
    s.stage = counters[1];
    s.stageStartStep = counters[2];
    s.shakingStartStep = counters.size() > 3 ? counters[3] : -1;
    s.peakKineticEnergy = scalars[0];
    restartTime_ = scalars[1];
    s.partial = scalars.size() > 2 ? scalars[2] : 0.0;
    s.peakDynamicKineticEnergy = scalars.size() > 2 ? scalars[3] : 0.0;
    s.peakDynamicTime = scalars.size() > 2 ? scalars[4] : 0.0;
    // The reference data of particles that lost bonds, rebuilt from the intact flags (each depends
    // on its own flags only: the same bits as in the run that wrote the state).
    const auto& fam = model_.families();
    for (std::size_t A = 0; A < fam.nParticles(); ++A) {
        bool lost = false;
        for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1] && !lost; ++b) lost = !s.bonds.intact[b];
        if (lost && !model_.rebuildReference(A, s.bonds.intact))
            throw IOError(dir.string(), "restart state: particle " + std::to_string(A) + " has intact bonds with a singular K_xi");
    }
    // The contact distances of the bonded pairs, when the run that wrote it had contact (else the
    // first step sets them from the positions, as at the start of a run).
    if (contact_ && std::filesystem::exists(dir / "contactDistance"))
        contact_->setPairDistances(readField<double>(dir / "contactDistance"));
    // F of the last step, recomputed from x by the same kernel that produced it: the same bits.
    std::vector<Vec> f;
    model_.forcesFromStress(s.x, s.bonds, f);
    restartRead_ = dir;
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

template <int Dim> std::string ExplicitSolver<Dim>::resumedTimeIn(const Case& c) const
{
    if (restartRead_.empty()) return "";
    auto restart = std::filesystem::absolute(restartRead_).lexically_normal();
    if (restart.filename().empty()) restart = restart.parent_path(); // written with a trailing '/'
    const auto timeDir = restart.parent_path();
    std::error_code ec;
    if (!std::filesystem::equivalent(timeDir.parent_path(), c.root(), ec) || ec) return "";
    return timeDir.filename().string();
}

template class ExplicitSolver<2>;
template class ExplicitSolver<3>;

} // namespace periSlide
