// Short-range contact between unbonded particles (ShortRangeContact.hpp) against closed forms and
// conservation laws: blocks that meet do not pass through each other (the gap against the
// impedance estimate of the impact), a block sliding on a fixed layer decelerates at mu g, a
// frictionless collision keeps its energy (to the Verlet error of the contact's frequency) and its
// momentum (to round-off), friction only takes energy away, one and two threads and a restart give
// the same bits, and bad input names the file, line and allowed range.

#include "ErrorOf.hpp"
#include "Lattice.hpp"
#include "RestartSupport.hpp"
#include "TemporaryDirectory.hpp"

#include "constitutive/LinearElastic.hpp"
#include "core/Dictionary.hpp"
#include "peridynamics/ExplicitSolver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>

using namespace periSlide;

namespace {

constexpr double rho = 2500, E = 30e6, nu = 0.25;

// The in-plane bulk modulus kappa = K + G/3 of the material and c_sr of stiffnessFactor 1.
double planeStrainBulkModulus() { return E / (2 * (1 + nu) * (1 - 2 * nu)); }

// Two blocks of nx x ny particles (spacing dx), the second `offset` from the first (its reference
// positions shifted by offset).
ParticleCloud twoBlocks(int nx1, int ny1, int nx2, int ny2, double dx, const Eigen::Vector2d& offset)
{
    ParticleCloud c = test::squareLattice(nx1, ny1, dx);
    const ParticleCloud b = test::squareLattice(nx2, ny2, dx);
    for (std::size_t i = 0; i < b.size(); ++i) {
        c.positions.push_back(b.positions[i] + Vector3(offset.x(), offset.y(), 0));
        c.volumes.push_back(b.volumes[i]);
        c.material.push_back(0);
        c.globalId.push_back(static_cast<label>(c.globalId.size()));
    }
    return c;
}

std::unique_ptr<ExplicitSolver<2>> makeSolver(const ParticleCloud& cloud, const Eigen::Vector2d& g, double horizonFactor = 3)
{
    PeridynamicProperties p;
    p.horizon = horizonFactor * cloud.dx;
    p.horizonFactor = horizonFactor;
    return std::make_unique<ExplicitSolver<2>>(cloud, p, std::make_unique<LinearElastic>(rho, E, nu), g);
}

ContactSettings contactWith(double friction)
{
    ContactSettings s;
    s.friction = friction;
    return s;
}

// The bonds between particles [0, n1) and [n1, n) (so that the two bodies are separate), broken.
void separateBodies(ExplicitSolver<2>& solver, std::size_t n1)
{
    const auto& fam = solver.model().families();
    std::vector<std::int64_t> crossing;
    for (std::size_t A = 0; A < n1; ++A)
        for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1]; ++b)
            if (static_cast<std::size_t>(fam.neighbours[b]) >= n1) crossing.push_back(b);
    if (crossing.empty()) return;
    MaterialFailure<2> failure(solver.model(), nullptr, false);
    auto& s = solver.state();
    failure.breakBonds(crossing, s.x, s.bonds, solver.model());
}

} // namespace

TEST(Contact, ABlockDroppedOnABlockDoesNotPassThroughIt)
{
    // A 10 x 4 block thrown down at v0 onto a 10 x 4 block on a fixed base, both elastic, no bond
    // between them (their rows 5 dx apart, beyond the horizon); it meets the other at
    // v = sqrt(v0^2 + 2 g h), h = 5 dx - d of fall. The contact stress of an elastic block striking
    // at v is at most sigma = rho c_p v, its value against a rigid wall (two equal free blocks give
    // half of it; the fixed base behind the lower one raises it towards the wall's), and one
    // contact spring k = c_sr dx^4 / delta carries each surface particle's share sigma dx, so the
    // overlap d - r stays below sigma dx / k. The particles of the two blocks must stay farther apart
    // than d - sigma dx / k, and than dx / 2 (no particle of one block reaches the middle between
    // two rows of the other). Without contact the blocks pass through each other (the control).
    const double dx = 0.1, v0 = 2.0, g = 9.81;
    const int nx = 10, ny = 4;
    const std::size_t n1 = nx * ny;
    auto cloud = twoBlocks(nx, ny, nx, ny, dx, Eigen::Vector2d(0, (ny + 4) * dx)); // rows 3.5 dx and 8.5 dx
    ContactSettings settings; // the defaults
    auto closestOf = [&](bool withContact) {
        auto solver = makeSolver(cloud, Eigen::Vector2d(0, -g));
        if (withContact) solver->useContact(settings);
        std::vector<label> base;
        for (std::size_t i = 0; i < n1; ++i)
            if (cloud.positions[i].y() < dx) base.push_back(static_cast<label>(i));
        solver->setup().boundaryConditions.addFixed(base);
        for (std::size_t i = n1; i < cloud.size(); ++i) solver->state().v[i] = Eigen::Vector2d(0, -v0);
        solver->initialiseAccelerations(Eigen::Vector2d(0, -g));
        const double dt = 0.5 * solver->stableTimeStep();
        double closest = 1e9;
        const int steps = static_cast<int>(0.3 / dt); // the fall (0.16 s), the impact and the rebound
        for (int n = 0; n < steps; ++n) {
            solver->step(dt, 0, Eigen::Vector2d(0, -g));
            const auto& x = solver->state().x;
            for (std::size_t i = 0; i < n1; ++i)
                for (std::size_t j = n1; j < cloud.size(); ++j) closest = std::min(closest, (x[j] - x[i]).norm());
        }
        return closest;
    };
    const double closest = closestOf(true), closestWithout = closestOf(false);
    const double d = settings.radiusFactor * dx, delta = 3 * dx;
    const double v = std::sqrt(v0 * v0 + 2 * g * (5 * dx - d)), cp = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho);
    const double csr = settings.stiffnessFactor * 12 * planeStrainBulkModulus() / (std::numbers::pi * std::pow(delta, 3));
    const double k = csr * std::pow(dx, 4) / delta, overlap = rho * cp * v * dx / k;
    std::cout << "dropped block: closest particles " << closest / dx << " dx (contact distance " << d / dx << " dx, impact at "
              << v << " m/s, overlap at most " << overlap / dx << " dx); without contact " << closestWithout / dx << " dx\n";
    EXPECT_GT(closest, d - overlap);
    EXPECT_GT(closest, 0.5 * dx);
    EXPECT_LT(closestWithout, 0.1 * dx) << "the control: without contact the blocks should interpenetrate";
}

TEST(Contact, ABlockSlidingOnAFixedLayerDeceleratesAtMuG)
{
    // Coulomb's law through the contact friction: a 16 x 5 elastic block (dx) on two fixed rows of
    // finer particles (spacing s = 0.45 dx, so that the block's particles meet the layer at every
    // phase), no bond between them, under gravity; settled onto the layer (damped), then pushed to
    // v0 and left undamped. Newton's second law with the friction mu N, N = M g, gives v0 - mu g t.
    // A surface of particles is not flat: a contact's normal leans by up to theta_max, sin theta_max
    // = (s / 2) / d, and over a slope +-theta a Coulomb contact resists with mu (1 + tan^2 theta) /
    // (1 - mu^2 tan^2 theta) per unit weight (climbing (mu + t) / (1 - mu t), descending (mu - t) /
    // (1 + mu t)). So the friction's deceleration, measured against the same block sliding without
    // friction (which takes out the bumps' own drag), must lie between mu g and that factor at
    // theta_max, each widened for the normal force that rings about M g after the push: its
    // impulse moves the horizontal velocity by mu times the block's vertical velocity, at most
    // mu max |v_y|, which moves a least-squares slope over [0, T] by at most 3 mu max |v_y| / T.
    const double dx = 0.1, g = 9.81, mu = 0.3, v0 = 0.4, fine = 0.45 * dx;
    const int nLayer = static_cast<int>(22 * dx / fine);
    ParticleCloud cloud = test::squareLattice(nLayer, 2, fine);
    const std::size_t n1 = cloud.size();
    const double layerTop = 1.5 * fine;
    // The block's lowest row r_i + r_j above the layer's top row (so that referenceFactor |X_j - X_i|
    // is not below radiusFactor (r_i + r_j): the pairs' contact distance is the same wherever they
    // meet); it settles by the remaining 10 % onto the layer.
    const double gap = 0.5 * dx + 0.5 * fine;
    const ParticleCloud block = test::squareLattice(16, 5, dx);
    for (std::size_t i = 0; i < block.size(); ++i) {
        cloud.positions.push_back(block.positions[i] + Vector3(3 * dx, layerTop + gap - 0.5 * dx, 0));
        cloud.volumes.push_back(block.volumes[i]);
        cloud.material.push_back(0);
        cloud.globalId.push_back(static_cast<label>(cloud.globalId.size()));
    }
    cloud.dx = dx;
    const double tEnd = 0.8 * v0 / (mu * g); // before it stops
    double d = 0, ringing = 0;
    // The least-squares slope of the block's mean horizontal velocity against time, with friction mu.
    auto deceleration = [&](double friction) {
        auto solver = makeSolver(cloud, Eigen::Vector2d(0, -g));
        separateBodies(*solver, n1);
        solver->useContact(contactWith(friction));
        d = solver->contact()->contactDistance(0, n1);
        std::vector<label> layer;
        for (std::size_t i = 0; i < n1; ++i) layer.push_back(static_cast<label>(i));
        solver->setup().boundaryConditions.addFixed(layer);
        solver->initialiseAccelerations(Eigen::Vector2d(0, -g));
        const double dt = 0.5 * solver->stableTimeStep();
        auto meanVelocity = [&] {
            Eigen::Vector2d v = Eigen::Vector2d::Zero();
            for (std::size_t i = n1; i < cloud.size(); ++i) v += solver->state().v[i] / static_cast<double>(block.size());
            return v;
        };
        for (int n = 0; n < static_cast<int>(0.3 / dt); ++n) solver->step(dt, 100.0, Eigen::Vector2d(0, -g)); // settle
        for (std::size_t i = n1; i < cloud.size(); ++i) solver->state().v[i] = Eigen::Vector2d(v0, 0);
        double st = 0, sv = 0, stt = 0, stv = 0, count = 0;
        for (int n = 1; n <= static_cast<int>(tEnd / dt); ++n) {
            solver->step(dt, 0, Eigen::Vector2d(0, -g));
            if (n % 10 != 0) continue;
            const Eigen::Vector2d v = meanVelocity();
            const double t = n * dt;
            st += t, sv += v.x(), stt += t * t, stv += t * v.x(), ++count;
            ringing = std::max(ringing, std::abs(v.y()));
        }
        return -(count * stv - st * sv) / (count * stt - st * st);
    };
    const double withoutFriction = deceleration(0.0), withFriction = deceleration(mu);
    const double a = withFriction - withoutFriction;
    const double sinMax = 0.5 * fine / d, tan2 = sinMax * sinMax / (1 - sinMax * sinMax);
    const double upper = mu * g * (1 + tan2) / (1 - mu * mu * tan2);
    std::cout << "block on a fixed layer: deceleration " << withFriction << " m/s^2 with friction, " << withoutFriction
              << " without; by friction " << a << " m/s^2, mu g = " << mu * g << ", on slopes of theta_max " << upper
              << " m/s^2; vertical ringing up to " << ringing << " m/s (" << 3 * mu * ringing / tEnd << " m/s^2 of slope)\n";
    const double ringingSlope = 3 * mu * ringing / tEnd;
    EXPECT_LT(ringingSlope, 0.1 * mu * g) << "a ringing this strong leaves no test";
    EXPECT_GT(a, mu * g - ringingSlope);
    EXPECT_LT(a, upper + ringingSlope);
}

namespace {

// Every bond of the solver's particles broken (each particle fails: no bonds left, a free body).
void breakEveryBond(ExplicitSolver<2>& solver)
{
    std::vector<std::int64_t> all(solver.model().nBonds());
    for (std::size_t b = 0; b < all.size(); ++b) all[b] = static_cast<std::int64_t>(b);
    solver.setup().failure = MaterialFailure<2>(solver.model(), nullptr, true);
    auto& s = solver.state();
    solver.setup().failure->breakBonds(all, s.x, s.bonds, solver.model());
}

struct Collision {
    double E0 = 0, worst = 0, finalEnergy = 0, omegaDt = 0;
    Eigen::Vector2d momentum = Eigen::Vector2d::Zero();
    double momentumScale = 0;
    bool opposite = false; // v_b == -v_a to the bit
};

// Two free particles a and b (of two 3 x 3 groups whose bonds are all broken) meet at +-v along x,
// b's group `offset` (in y) across the line of motion; kinetic plus contact energy through the
// collision and after it.
Collision collide(double friction, double offset, double dtFraction = 0.5)
{
    const double dx = 0.1, v = 0.5;
    auto cloud = twoBlocks(3, 3, 3, 3, dx, Eigen::Vector2d(10 * dx, offset));
    auto solver = makeSolver(cloud, Eigen::Vector2d::Zero());
    breakEveryBond(*solver);
    solver->useContact(contactWith(friction));
    const std::size_t a = 5, b = 9 + 3; // (2.5 dx, 1.5 dx) and (10.5 dx, 1.5 dx + offset)
    auto& s = solver->state();
    s.v[a] = Eigen::Vector2d(v, 0);
    s.v[b] = Eigen::Vector2d(-v, 0);
    solver->initialiseAccelerations(Eigen::Vector2d::Zero());
    const double dt = dtFraction * solver->stableTimeStep();
    const double k = solver->contact()->stiffness() * dx * dx * dx * dx / (3 * dx);
    Collision c;
    c.omegaDt = std::sqrt(2 * k / solver->mass(a)) * dt;
    c.E0 = solver->kineticEnergy() + solver->contactEnergy();
    // They meet after (8 dx - d) / (2 v) at 6.5 dx, part, and stop 2 dx back, 2 dx short of their groups.
    const int steps = static_cast<int>(((8 * dx - 0.9 * dx) / (2 * v) + 2 * dx / v) / dt);
    for (int n = 0; n < steps; ++n) {
        solver->step(dt, 0, Eigen::Vector2d::Zero());
        const double e = solver->kineticEnergy() + solver->contactEnergy();
        c.worst = std::max(c.worst, (e - c.E0) / c.E0);
    }
    EXPECT_EQ(solver->contact()->nContacts(), 0) << "still in contact at the end";
    c.finalEnergy = solver->kineticEnergy() + solver->contactEnergy();
    for (std::size_t i = 0; i < cloud.size(); ++i) c.momentum += solver->mass(i) * s.v[i];
    c.opposite = s.v[a] == -s.v[b];
    c.momentumScale = solver->mass(a) * v;
    return c;
}

} // namespace

TEST(Contact, AFrictionlessCollisionKeepsItsEnergyAndMomentum)
{
    // Head on, no friction: the pair force is conservative (energy c V^2 (d - r)^2 / (2 delta)), so
    // velocity Verlet keeps kinetic plus contact energy to its own error, about (omega dt)^2 / 4 of
    // the energy of a linear oscillator of the pair's frequency omega^2 = k (1/m_a + 1/m_b) (its
    // invariant v^2 + omega^2 x^2 (1 - (omega dt / 2)^2)), and the equal, opposite pair forces keep
    // the momentum zero: the velocities stay opposite to the bit (equal volumes), so the momentum's
    // sum is zero to its own round-off, a few ulps of m v.
    // At half the time step the bound is four times tighter (second order): met as well.
    const Collision c = collide(0.0, 0.0), fine = collide(0.0, 0.0, 0.25);
    std::cout << "frictionless collision: omega dt " << c.omegaDt << ", largest energy error " << c.worst << " of E_0, after "
              << c.finalEnergy / c.E0 - 1 << "; at dt / 2 " << fine.worst << ", after " << fine.finalEnergy / fine.E0 - 1
              << "; momentum (" << c.momentum.transpose() << ")\n";
    EXPECT_LT(std::abs(c.worst), c.omegaDt * c.omegaDt / 4);
    EXPECT_LT(std::abs(c.finalEnergy / c.E0 - 1), c.omegaDt * c.omegaDt / 4);
    EXPECT_LT(std::abs(fine.worst), fine.omegaDt * fine.omegaDt / 4);
    EXPECT_LT(std::abs(fine.finalEnergy / fine.E0 - 1), fine.omegaDt * fine.omegaDt / 4);
    EXPECT_TRUE(c.opposite);
    EXPECT_LT(c.momentum.norm(), 4 * std::numeric_limits<double>::epsilon() * c.momentumScale);
}

TEST(Contact, FrictionOnlyTakesEnergyAway)
{
    // An oblique collision (the particles' paths 0.45 dx apart, half the contact distance, so the
    // line of centres leans by 30 degrees and they slide across it): with friction the energy never
    // rises above E_0 by more than Verlet's error bound of the frictionless case, and it ends
    // clearly below the frictionless collision's.
    const double offset = 0.45 * 0.1;
    const Collision frictionless = collide(0.0, offset), rough = collide(0.5, offset);
    std::cout << "oblique collision: energy after " << frictionless.finalEnergy / frictionless.E0 << " of E_0 without friction, "
              << rough.finalEnergy / rough.E0 << " with mu 0.5 (largest excess " << rough.worst << ")\n";
    EXPECT_LT(rough.worst, rough.omegaDt * rough.omegaDt / 4);
    EXPECT_LT(rough.finalEnergy, frictionless.finalEnergy - 0.01 * frictionless.E0);
    EXPECT_TRUE(rough.opposite) << "the friction forces too are equal and opposite";
    EXPECT_LT(rough.momentum.norm(), 4 * std::numeric_limits<double>::epsilon() * rough.momentumScale);
}

TEST(Contact, AGranularGasLosesEnergyOnlyThroughFriction)
{
    // 12 x 12 free particles (every bond broken) with random velocities, no gravity: many
    // simultaneous contacts. Without friction kinetic plus contact energy stays within Verlet's
    // error of the stiffest contact the bound allows, (omega_c dt)^2 / 4 with omega_c^2 the
    // solver's bound; with friction it never rises above E_0 by more than that and falls (the
    // impulses of a particle's several contacts, capped together, take energy away: Cauchy-Schwarz,
    // ShortRangeContact.hpp).
    const double dx = 0.1;
    auto run = [&](double friction, double& worst, double& omegaDt) {
        auto cloud = test::squareLattice(12, 12, dx);
        auto solver = makeSolver(cloud, Eigen::Vector2d::Zero());
        breakEveryBond(*solver);
        solver->useContact(contactWith(friction));
        std::uint64_t seed = 7;
        for (auto& v : solver->state().v)
            for (int d = 0; d < 2; ++d) {
                seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
                v[d] = 2.0 * (static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5);
            }
        solver->initialiseAccelerations(Eigen::Vector2d::Zero());
        const double dt = 0.5 * solver->stableTimeStep();
        omegaDt = std::sqrt(solver->contact()->omegaSquaredBound()) * dt;
        const double E0 = solver->kineticEnergy() + solver->contactEnergy();
        worst = 0;
        std::int64_t contacts = 0;
        for (int n = 0; n < 3000; ++n) {
            solver->step(dt, 0, Eigen::Vector2d::Zero());
            worst = std::max(worst, (solver->kineticEnergy() + solver->contactEnergy()) / E0 - 1);
            contacts = std::max(contacts, solver->contact()->nContacts());
        }
        EXPECT_GT(contacts, 20) << "a test of many contacts needs them";
        return (solver->kineticEnergy() + solver->contactEnergy()) / E0;
    };
    double worstSmooth = 0, worstRough = 0, omegaDt = 0;
    const double smooth = run(0.0, worstSmooth, omegaDt), rough = run(0.5, worstRough, omegaDt);
    std::cout << "granular gas: energy after " << smooth << " of E_0 without friction (largest excess " << worstSmooth << "), "
              << rough << " with mu 0.5 (largest excess " << worstRough << "); (omega_c dt)^2 / 4 = " << omegaDt * omegaDt / 4 << "\n";
    EXPECT_LT(std::abs(smooth - 1), omegaDt * omegaDt / 4);
    EXPECT_LT(worstSmooth, omegaDt * omegaDt / 4);
    EXPECT_LT(worstRough, omegaDt * omegaDt / 4);
    EXPECT_LT(rough, 0.9);
}

namespace {

// 1200 particles (above the parallel threshold): a 40 x 30 block on the rigid ground whose upper half
// has lost every bond (free particles, thrown about at random) and falls onto the elastic lower half,
// with friction between particles and on the ground.
std::unique_ptr<ExplicitSolver<2>> halfGranularBlock()
{
    const double dx = 0.5;
    const auto cloud = test::squareLattice(40, 30, dx);
    auto solver = makeSolver(cloud, Eigen::Vector2d(0, -9.81));
    const auto& fam = solver->model().families();
    std::vector<std::int64_t> upper;
    for (std::size_t A = 0; A < cloud.size(); ++A)
        if (cloud.positions[A].y() > 15 * dx)
            for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1]; ++b) upper.push_back(b);
    solver->setup().failure = MaterialFailure<2>(solver->model(), nullptr, true);
    auto& s = solver->state();
    solver->setup().failure->breakBonds(upper, s.x, s.bonds, solver->model());
    solver->setup().ground = RigidGround<2>(Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1), 0.4);
    solver->useContact(contactWith(0.5));
    std::uint64_t seed = 11;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if (cloud.positions[i].y() > 15 * dx)
            for (int d = 0; d < 2; ++d) {
                seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
                s.v[i][d] = 2.0 * (static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5);
            }
    solver->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    return solver;
}

} // namespace

TEST(Contact, OneAndTwoThreadsAndARestartGiveTheSameBits)
{
    const int saved = omp_get_max_threads();
    const int steps = 200;
    auto runOn = [&](int threads) {
        omp_set_num_threads(threads);
        auto solver = halfGranularBlock();
        const double dt = 0.5 * solver->stableTimeStep();
        for (int n = 0; n < steps; ++n) solver->step(dt, 0, Eigen::Vector2d(0, -9.81));
        return solver;
    };
    const auto two = runOn(2), one = runOn(1); // the restart below on one thread too
    std::cout << "half-granular block: " << one->contact()->nContacts() << " contacts after " << steps << " steps, "
              << one->contact()->nBuilds() << " neighbour-list builds\n";
    EXPECT_GT(one->contact()->nContacts(), 100);
    EXPECT_GT(one->contact()->nBuilds(), 2);
    test::expectSameBits(one->state(), two->state());
    EXPECT_EQ(one->state().bonds.intact, two->state().bonds.intact);

    // Interrupted half-way and resumed from its restart: the neighbour list is built afresh at
    // other positions, and the forces must not notice.
    test::TemporaryDirectory dir;
    auto first = halfGranularBlock();
    const double dt = 0.5 * first->stableTimeStep();
    for (int n = 0; n < steps / 2 + 7; ++n) first->step(dt, 0, Eigen::Vector2d(0, -9.81));
    first->writeRestart(dir.path() / "restart", first->state().step * dt);
    auto resumed = halfGranularBlock();
    resumed->readRestart(dir.path() / "restart");
    while (resumed->state().step < steps) resumed->step(dt, 0, Eigen::Vector2d(0, -9.81));
    omp_set_num_threads(saved);
    test::expectSameBits(one->state(), resumed->state());
}

TEST(Contact, BondsThatBreakUnderCompressionStartTheirContactUnloaded)
{
    // A free 8 x 8 block squeezed to 0.8 of its size (neighbours 0.8 dx apart, inside the contact
    // distance 0.9 dx) loses every bond after the first forces: the broken pairs' contact starts at
    // the distance they broke at, so nothing moves (with d_ij throughout it would release
    // sum c_sr V^2 (d - r)^2 / (2 delta) over the 112 nearest pairs at once); squeezed further, they
    // push back.
    const double dx = 0.1;
    auto cloud = test::squareLattice(8, 8, dx);
    auto solver = makeSolver(cloud, Eigen::Vector2d::Zero());
    solver->useContact(contactWith(0.5));
    auto& s = solver->state();
    for (auto& x : s.x) x *= 0.8;
    solver->initialiseAccelerations(Eigen::Vector2d::Zero()); // bonded: the contact distances follow
    breakEveryBond(*solver);
    solver->initialiseAccelerations(Eigen::Vector2d::Zero());
    const double released = 112 * 0.5 * solver->contact()->stiffness() * std::pow(dx, 4) * std::pow(0.1 * dx, 2) / (3 * dx);
    const double dt = 0.5 * solver->stableTimeStep();
    for (int n = 0; n < 200; ++n) solver->step(dt, 0, Eigen::Vector2d::Zero());
    std::cout << "block broken under compression: kinetic energy " << solver->kineticEnergy() << " J (d_ij throughout would release "
              << released << " J)\n";
    // (Zero up to the round-off of the distances, which a build with fused multiply-adds may
    // compute in two ways: far below the energy that d_ij would release.)
    EXPECT_LT(solver->kineticEnergy(), 1e-12 * released);
    EXPECT_LT(solver->contactEnergy(), 1e-12 * released);
    // Two neighbours pushed together feel the contact at once.
    s.v[0] = Eigen::Vector2d(0.1, 0);
    s.v[1] = Eigen::Vector2d(-0.1, 0);
    for (int n = 0; n < 20; ++n) solver->step(dt, 0, Eigen::Vector2d::Zero());
    EXPECT_GT(solver->contactEnergy(), 0.0);
    EXPECT_LT(s.v[0].x(), 0.1);
}

TEST(Contact, TwoCubesMeetWithoutPassingThroughEachOtherIn3D)
{
    // The 3D path (micromodulus 18 K / (pi delta^4), cubic cells): two 3 x 3 x 3 elastic cubes,
    // no bond between them, meet head on at +-1 m/s without friction. They part again without
    // having come closer than dx / 2, with their momentum zero to round-off (equal and opposite
    // pair forces) and kinetic plus elastic plus contact energy within 2 % of the initial (the
    // bound of SolverTests' undamped vibration at this time step: the cubes ring after the blow).
    const double dx = 0.1;
    ParticleCloud cloud;
    cloud.nDim = 3;
    cloud.dx = dx;
    for (int body = 0; body < 2; ++body)
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j)
                for (int i = 0; i < 3; ++i) {
                    cloud.positions.emplace_back((i + 0.5 + body * 7) * dx, (j + 0.5) * dx, (k + 0.5) * dx);
                    cloud.volumes.push_back(dx * dx * dx);
                    cloud.material.push_back(0);
                    cloud.globalId.push_back(static_cast<label>(cloud.globalId.size()));
                }
    cloud.materialNames = {"soil"};
    PeridynamicProperties p;
    p.horizon = 3 * dx;
    ExplicitSolver<3> solver(cloud, p, std::make_unique<LinearElastic>(rho, E, nu), Eigen::Vector3d::Zero());
    solver.useContact(ContactSettings());
    EXPECT_EQ(solver.contact()->maxContacts(), 6);
    const double c = 18 * E / (3 * (1 - 2 * nu)) / (std::numbers::pi * std::pow(3 * dx, 4));
    EXPECT_NEAR(solver.contact()->stiffness() / (4 * c), 1.0, 1e-12);
    for (std::size_t i = 0; i < cloud.size(); ++i) solver.state().v[i] = Eigen::Vector3d(i < 27 ? 1.0 : -1.0, 0, 0);
    solver.initialiseAccelerations(Eigen::Vector3d::Zero());
    const double dt = 0.5 * solver.stableTimeStep(), E0 = solver.kineticEnergy();
    double closest = 1e9;
    std::int64_t most = 0;
    const int steps = static_cast<int>(0.5 / dt); // they meet after 0.16 s
    for (int n = 0; n < steps; ++n) {
        solver.step(dt, 0, Eigen::Vector3d::Zero());
        most = std::max(most, solver.contact()->nContacts());
        for (std::size_t i = 0; i < 27; ++i)
            for (std::size_t j = 27; j < 54; ++j) closest = std::min(closest, (solver.state().x[j] - solver.state().x[i]).norm());
    }
    Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
    double vx = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        momentum += solver.mass(i) * solver.state().v[i];
        vx += (i < 27 ? 1.0 : -1.0) * solver.state().v[i].x() / 54;
    }
    const double total = solver.kineticEnergy() + solver.elasticEnergy() + solver.contactEnergy();
    std::cout << "3D cubes: closest " << closest / dx << " dx, up to " << most << " contacts, mean velocity " << vx
              << " m/s (towards the other), energy after " << total / E0 << " of E_0\n";
    EXPECT_GT(most, 0);
    EXPECT_GT(closest, 0.5 * dx);
    EXPECT_LT(vx, 0.0) << "they part again";
    EXPECT_EQ(solver.contact()->nContacts(), 0);
    EXPECT_LT(momentum.norm(), 1e-12 * solver.mass(0) * 54);
    EXPECT_NEAR(total / E0, 1.0, 0.02);
}

TEST(Contact, BadInputNamesTheFileLineAndRange)
{
    auto errorIn = [](const std::string& body) {
        return test::errorOf([&] { ContactSettings::read(Dictionary::parse("endTime 1;\ncontact\n{\n" + body + "\n}\n", "system/controlDict")); });
    };
    const std::string friction = errorIn("    type shortRange;\n    friction -0.5;");
    EXPECT_NE(friction.find("system/controlDict:5"), std::string::npos) << friction;
    EXPECT_NE(friction.find("keyword 'friction' in 'system/controlDict/contact' must be >= 0"), std::string::npos) << friction;
    const std::string stiffness = errorIn("    type shortRange;\n    stiffnessFactor 0;");
    EXPECT_NE(stiffness.find("system/controlDict:5"), std::string::npos) << stiffness;
    EXPECT_NE(stiffness.find("must be positive (> 0)"), std::string::npos) << stiffness;
    const std::string radius = errorIn("    type shortRange;\n    radiusFactor 2;");
    EXPECT_NE(radius.find("(0, 1.5]"), std::string::npos) << radius;
    const std::string reference = errorIn("    type shortRange;\n    referenceFactor 1;");
    EXPECT_NE(reference.find("(0, 1)"), std::string::npos) << reference;
    const std::string skin = errorIn("    type shortRange;\n    skin -1;");
    EXPECT_NE(skin.find("(0, 1]"), std::string::npos) << skin;
    const std::string type = errorIn("    type hertz;");
    EXPECT_NE(type.find("system/controlDict:4"), std::string::npos) << type;
    EXPECT_NE(type.find("shortRange"), std::string::npos) << type;
    // Off: no block, or type none (whose other settings are then not an error).
    EXPECT_FALSE(ContactSettings::read(Dictionary::parse("endTime 1;\n", "system/controlDict")));
    const auto none = Dictionary::parse("contact { type none; friction 0.5; }\n", "system/controlDict");
    EXPECT_FALSE(ContactSettings::read(none));
    EXPECT_NO_THROW(none.checkAllKeysUsed("pdFoam"));
    // A typo inside the block is caught by the controlDict's check of unknown keys.
    const auto typo = Dictionary::parse("contact { type shortRange; fricton 0.5; }\n", "system/controlDict");
    ASSERT_TRUE(ContactSettings::read(typo));
    const std::string unknown = test::errorOf([&] { typo.checkAllKeysUsed("pdFoam"); });
    EXPECT_NE(unknown.find("fricton"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("did you mean 'friction'"), std::string::npos) << unknown;
}

