#include "peridynamics/ExplicitSolver.hpp"

#include "peridynamics/DimensionVectors.hpp"

#include <omp.h>

#include <cmath>
#include <cstdint>
#include <numbers>

namespace periSlide {

namespace {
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

template <int Dim> SolverSetup<Dim> withGravity(const Eigen::Matrix<double, Dim, 1>& g)
{
    SolverSetup<Dim> setup;
    setup.gravity = g;
    return setup;
}
} // namespace

template <int Dim>
ExplicitSolver<Dim>::ExplicitSolver(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                    std::unique_ptr<ConstitutiveModel> material, const Vec& g)
    : ExplicitSolver(cloud, properties, std::move(material), withGravity<Dim>(g))
{
}

template <int Dim>
ExplicitSolver<Dim>::ExplicitSolver(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                    std::unique_ptr<ConstitutiveModel> material, SolverSetup<Dim> setup)
    : material_(std::move(material)), modelStorage_(makePeridynamicModel<Dim>(cloud, properties, *material_)), model_(*modelStorage_),
      setup_(std::move(setup))
{
    rho_ = material_->density();
    dx_ = cloud.dx > 0 ? cloud.dx : properties.horizon / properties.horizonFactor;
    horizon_ = properties.horizon;
    const auto [lo, hi] = cloud.boundingBox();
    // The height of the body along gravity (the default geostatic damping's column): the last axis,
    // or the axis of a gravity along another one (a 3D slope extruded from its section along z has
    // y up).
    int up = Dim - 1;
    for (int d = 0; d < Dim; ++d)
        if (setup_.gravity[d] != 0 && setup_.gravity.squaredNorm() == setup_.gravity[d] * setup_.gravity[d]) up = d;
    height_ = hi[up] - lo[up] + dx_;
    state_.x = model_.referencePositions();
    state_.origin = state_.x;
    state_.v.assign(state_.x.size(), Vec::Zero());
    state_.a.assign(state_.x.size(), Vec::Zero());
    state_.bonds = model_.initialState();
    force_.assign(state_.x.size(), Vec::Zero());
    referenceFingerprint_ = referenceFingerprint<Dim>(model_.referencePositions(), model_.volumes());
    if (setup_.contact) useContact(*setup_.contact);
    nonlocalVariable_ = material_->nonlocalVariable();
    if (nonlocalVariable_.target >= 0) {
        std::vector<Vector3> X(model_.referencePositions().size(), Vector3::Zero());
        for (std::size_t i = 0; i < X.size(); ++i) X[i].template head<Dim>() = model_.referencePositions()[i];
        nonlocalAverage_ = NonlocalAverage(model_.families(), X, model_.volumes(),
                                           InfluenceFunction::byName(properties.influenceFunction, properties.horizon));
    }
}

template <int Dim> void ExplicitSolver<Dim>::updateNonlocalVariable()
{
    // v of every particle (the mean over its intact bonds, as the output averages it), its family
    // average, and per bond weight (<v> - v_bond).
    const Families& f = model_.families();
    auto& bonds = state_.bonds;
    const std::size_t stride = bonds.stride;
    const double* v = bonds.internal.data() + static_cast<std::size_t>(nonlocalVariable_.source) * stride;
    double* shift = bonds.internal.data() + static_cast<std::size_t>(nonlocalVariable_.target) * stride;
    const auto n = static_cast<std::int64_t>(f.nParticles());
    particleMean_.resize(f.nParticles());
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
        double sum = 0;
        int count = 0;
        for (std::int64_t b = f.offsets[i]; b < f.offsets[i + 1]; ++b)
            if (bonds.intact[b]) {
                sum += v[b];
                ++count;
            }
        particleMean_[i] = count > 0 ? sum / count : 0.0;
    }
    nonlocalAverage_.apply(particleMean_, nonlocalMean_);
    const double weight = nonlocalVariable_.weight;
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i)
        for (std::int64_t b = f.offsets[i]; b < f.offsets[i + 1]; ++b) shift[b] = weight * (nonlocalMean_[i] - v[b]);
}

template <int Dim> void ExplicitSolver<Dim>::applyParticleFields(const ParticleFields& fields)
{
    applyParticlePropertyFields(fields, *material_, model_.families(), state_.bonds.stride, state_.bonds.internal);
}

template <int Dim> void ExplicitSolver<Dim>::useContact(const ContactSettings& settings)
{
    setup_.contact = settings;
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
    // The model's linearised force where it has one (no bond state); else a state of its own, reset
    // before each evaluation (allocated once).
    BondState<Dim> bonds;
    for (int it = 0; it < iterations; ++it) {
        double norm = 0;
        for (const auto& ui : u) norm += ui.squaredNorm();
        norm = std::sqrt(norm);
        for (std::size_t i = 0; i < n; ++i) x[i] = model_.referencePositions()[i] + (eps / norm) * u[i];
        if (!model_.linearisedForces(x, f)) {
            model_.resetState(bonds);
            model_.computeForces(x, bonds, f);
        }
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
    Vec b = setup_.gravity;
    if (stage.groundMotion && setup_.baseExcitation) setup_.baseExcitation->addFrameAcceleration(tau, b);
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
        setup_.boundaryConditions.applyTo(i, s.v[i]);
        s.x[i] += dt * s.v[i];
        if (setup_.ground) setup_.ground->enforce(s.x[i], s.v[i]);
    });
    // Every bond at the new positions (stress update, eq. 37-46, and force states), then failure
    // (section 2.3): bonds stretched beyond their limit and inverted particles, with the force
    // states of every particle that lost bonds recomputed.
    if (nonlocalVariable_.target >= 0) updateNonlocalVariable();
    model_.updateBonds(s.x, s.bonds);
    if (setup_.failure) {
        const auto events = setup_.failure->apply(s.x, s.bonds, model_);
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
    // (Reciprocals: one division here instead of one per particle and component.)
    const double inverseRho = 1.0 / rho_, inverseDenominator = 1.0 / (1.0 + 0.5 * c * dt);
    const bool withContact = contact_.has_value();
    forEachParticleOnItsThread(model_, [&](std::size_t i) {
        Vec f = model_.forceDensity(i);
        if (withContact) f += contactForce_[i];
        s.a[i] = f * inverseRho + body;
        s.v[i] = (s.v[i] + 0.5 * dt * s.a[i]) * inverseDenominator;
        setup_.boundaryConditions.applyTo(i, s.v[i]);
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
            w += model_.energyShare(A, b) * material_->elasticEnergyDensity(state_.bonds.stressTensor(b));
        }
        e += model_.volumes()[A] * w;
    }
    return e;
}

template class ExplicitSolver<2>;
template class ExplicitSolver<3>;

} // namespace periSlide
