#pragma once
// The explicit NOSBPD solver: velocity Verlet with particle masses rho V, gravity and the base
// excitation as body forces, velocity constraints on particle sets, rigid-ground contact,
// short-range contact between unbonded particles (optional, ShortRangeContact.hpp), stages, output
// of per-particle fields and a bit-exact restart state. Templated on the dimension. Given its
// model (PeridynamicProperties, the material) and its set-up (SolverSetup: gravity, constraints,
// ground, excitation, contact, failure) as objects; run() takes the run control (SolverSettings).
// In pieces: ExplicitSolver.cpp (set-up, the step, energies, time-step estimates),
// ExplicitSolverRun.cpp (the time loop over the stages), ExplicitSolverOutput.cpp (the fields of
// a write time; the write times' schedule and retention in WriteTimes), ExplicitSolverRestart.cpp.

#include "core/Case.hpp"
#include "core/TimeSeriesTable.hpp"
#include "peridynamics/BondAssociatedModel.hpp"
#include "peridynamics/NonlocalAverage.hpp"
#include "peridynamics/PeridynamicModel.hpp"
#include "peridynamics/ParticlePropertyFields.hpp"
#include "peridynamics/SolverSetup.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>

namespace periSlide {

template <int Dim> struct SolverState {
    using Vec = Eigen::Matrix<double, Dim, 1>;
    std::int64_t step = 0;
    std::int64_t stage = 0;
    std::int64_t stageStartStep = 0;
    double peakKineticEnergy = 0; // in the current (geostatic) stage
    // Time is step x deltaT + partial: partial > 0 only after a shortened last step (an endTime
    // that is not a whole number of steps), 0 <= partial < deltaT.
    double partial = 0;
    std::int64_t shakingStartStep = -1;  // the step the first ground-motion stage began at; -1: none yet
    double peakDynamicKineticEnergy = 0; // in the dynamic stages, for the at-rest check at the end
    double peakDynamicTime = 0;
    std::vector<Vec> x, v, a;
    std::vector<Vec> origin;      // D = x - origin (origin = X, or x after a displacement reset)
    BondState<Dim> bonds;
};

/// FNV-1a over the bytes of the reference positions and volumes (ExplicitSolverRestart.cpp): the
/// particles, in their order, that a restart state belongs to.
template <int Dim>
std::string referenceFingerprint(const std::vector<Eigen::Matrix<double, Dim, 1>>& X, const std::vector<double>& volume);

/// The run ends "at rest" when its kinetic energy is below this fraction of its peak in the
/// dynamic stages; above it, pdFoam's log warns that the slope is still moving. Not lower: an
/// undamped elastic body rings on after the slide has stopped (the seismic slope keeps 4.7e-3 of
/// its peak at 38 s while its run-out no longer changes).
inline constexpr double restKineticEnergyFraction = 1e-2;

template <int Dim> class ExplicitSolver {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;

    ExplicitSolver(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                   std::unique_ptr<ConstitutiveModel> material, SolverSetup<Dim> setup);
    /// With gravity only (no constraints, ground, excitation, contact or failure: setup() adds them).
    ExplicitSolver(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                   std::unique_ptr<ConstitutiveModel> material, const Vec& gravity);

    PeridynamicModel<Dim>& model() { return model_; }
    SolverState<Dim>& state() { return state_; }
    const SolverState<Dim>& state() const { return state_; }
    /// Gravity, constraints, ground, excitation, failure (and contact, through useContact), before
    /// the first step; the failure model refers to model(), so it is added once the solver exists.
    SolverSetup<Dim>& setup() { return setup_; }
    const SolverSetup<Dim>& setup() const { return setup_; }

    /// Short-range contact between particles not bonded to each other (none by default); the
    /// constructor calls it for setup.contact.
    void useContact(const ContactSettings& settings);
    const ShortRangeContact<Dim>* contact() const { return contact_ ? &*contact_ : nullptr; }

    /// Time step estimates: the CFL rule dx / c_p of the method paper, and the bound 2 / omega_max
    /// of this discretisation from a power iteration on its stiffness (the one checked); with
    /// contact, 2 / sqrt(omega_max^2 + omega_c^2) with the contact springs' bound omega_c.
    double cflTimeStep() const;
    double stableTimeStep(int iterations = 30);
    /// Default damping of a geostatic stage: 2 omega_1, omega_1 = pi c_p / (2 H).
    double defaultDamping() const;

    /// Per-particle material properties (e.g. 0/cohesion) into every bond's internal variables;
    /// before the first step of a run that does not restart.
    void applyParticleFields(const ParticleFields& fields);

    /// Accelerations from the current state (after set-up or restart).
    void initialiseAccelerations(const Vec& body);
    /// One velocity-Verlet step with viscous damping c and body acceleration `body` at the new time.
    void step(double dt, double damping, const Vec& body);
    /// The body acceleration of a stage at stage-relative time tau.
    Vec bodyAcceleration(const StageSettings& stage, double tau) const;

    double kineticEnergy() const;
    double elasticEnergy() const;
    /// The energy in the contact springs at the current positions (0 without contact).
    double contactEnergy();
    double maxSpeed() const;
    double mass(std::size_t i) const { return rho_ * model_.volumes()[i]; }

    /// Run all stages to settings.endTime, logging to `log`; writes into the case when given.
    /// Steps of dt (pdFoam passes SolverSettings::adjustedDeltaT), and a shorter last one when
    /// endTime is not a whole number of them. In the log: a warning when the ground motion outlasts
    /// its stage, and one when the run ends before the kinetic energy has fallen below
    /// restKineticEnergyFraction of its peak in the dynamic stages.
    void run(const SolverSettings& settings, double dt, const Case* c, std::ostream& log);

    /// The per-particle fields a write time can hold, in the order written: D, U, sigma, damage,
    /// failed (with failure on), the material's output variables.
    std::vector<std::string> outputFieldNames() const;
    /// The fields of outputFieldNames() chosen by `fields` into <case>/<timeName>/ and, when
    /// `withRestart`, the restart state into <case>/<timeName>/restart/ (binary, its marker last).
    void write(const Case& c, const std::string& timeName, double time, std::ostream& log, const std::vector<bool>& fields,
               bool withRestart) const;
    /// The restart state into dir (binary), `alsoWrite`'s files written alongside (the other jobs of
    /// a write time), restartProperties after all of them.
    void writeRestart(const std::filesystem::path& dir, double time, const std::vector<std::function<void()>>& alsoWrite = {}) const;
    /// Reads the restart state in dir; run() then counts dir's time directory (when in its case)
    /// as the oldest of the run's write times and restarts (purgeWrite, purgeRestart).
    void readRestart(const std::filesystem::path& dir);

private:
    /// Removes dir/restartProperties (if any) before its restart is rewritten.
    void removeRestartMarker(const std::filesystem::path& dir) const;
    /// Written after the arrays: a restart/ is complete when it has this file.
    void writeRestartProperties(const std::filesystem::path& dir) const;
    void advanceStage(const SolverSettings& settings, std::ostream& log);
    void useStageMaterial(const StageSettings& stage);
    std::string failureSummary() const;
    std::string contactSummary() const;
    void writeOutputField(const std::filesystem::path& dir, const std::string& name, const FieldWriteOptions& options) const;
    /// The name of the time directory of case c that the restart read came from, or "".
    std::string resumedTimeIn(const Case& c) const;
    std::unique_ptr<ConstitutiveModel> material_; // before model_, which refers to it
    std::unique_ptr<ConstitutiveModel> elasticPart_; // material_'s elastic part, for elasticOnly stages
    std::unique_ptr<PeridynamicModel<Dim>> modelStorage_; // formulation of PeridynamicProperties
    PeridynamicModel<Dim>& model_;
    SolverSetup<Dim> setup_;
    SolverState<Dim> state_;
    std::vector<Vec> force_;
    std::optional<ShortRangeContact<Dim>> contact_;
    /// The material's over-nonlocal variable (ConstitutiveModel::nonlocalVariable), set before each
    /// step from the previous step's values; none when the material has none.
    void updateNonlocalVariable();
    ConstitutiveModel::NonlocalVariable nonlocalVariable_;
    NonlocalAverage nonlocalAverage_;
    std::vector<double> particleMean_, nonlocalMean_;
    std::vector<Vec> contactForce_; // contact force density of the step
    double rho_ = 0, dx_ = 0, height_ = 0, horizon_ = 0;
    std::string referenceFingerprint_; // of the reference positions and volumes, for the restarts
    std::int64_t firstFailure_ = -1;  // the first particle to fail in this run (announced once in the log)
    bool failureAnnounced_ = false;
    std::filesystem::path restartRead_; // the restart/ folder the state was read from, if any
    double restartTime_ = -1;           // the time the restart read was written at
    /// <case>/postProcessing/pdFoam/timeInfo: deltaT and (once known) the shaking stage's start.
    void writeTimeInfo(const Case& c, const SolverSettings& settings, double dt) const;
};

extern template class ExplicitSolver<2>;
extern template class ExplicitSolver<3>;

} // namespace periSlide
