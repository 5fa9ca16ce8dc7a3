// Solver-level checks against closed forms and conservation laws: the P-wave speed sqrt(M/rho),
// the geostatic stress of a laterally confined column (sigma_yy = -rho g (H - y), K0 = nu/(1-nu)),
// energy conservation of an undamped vibration, and bit-identical results for restarts and for 1
// and 2 threads.

#include "Lattice.hpp"
#include "RestartSupport.hpp"

#include "TemporaryDirectory.hpp"
#include "constitutive/DruckerPrager.hpp"
#include "constitutive/LinearElastic.hpp"
#include "core/Error.hpp"
#include "core/Field.hpp"
#include "core/AtomicFile.hpp"
#include "core/FoamFile.hpp"
#include "particles/ParticleOrdering.hpp"
#include "peridynamics/ExplicitSolver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <iostream>
#include <sstream>

using namespace periSlide;

namespace {

constexpr double rho = 2500, E = 30e6, nu = 0.25;

PeridynamicProperties props(double dx)
{
    PeridynamicProperties p;
    p.horizon = 3 * dx;
    return p;
}

std::unique_ptr<ExplicitSolver<2>> makeSolver(const ParticleCloud& cloud, Eigen::Vector2d g = Eigen::Vector2d::Zero())
{
    return std::make_unique<ExplicitSolver<2>>(cloud, props(cloud.dx), std::make_unique<LinearElastic>(rho, E, nu), g);
}

std::vector<label> where(const ParticleCloud& c, const std::function<bool(const Vector3&)>& pred)
{
    std::vector<label> out;
    for (std::size_t i = 0; i < c.size(); ++i)
        if (pred(c.positions[i])) out.push_back(static_cast<label>(i));
    return out;
}

} // namespace

TEST(Solver, PWaveSpeedInLaterallyConfinedBar)
{
    // Uniaxial strain (every particle on a roller v_y = 0): a longitudinal pulse travels at
    // c = sqrt(M / rho), M = E (1 - nu) / ((1 + nu)(1 - 2 nu)), the plane-strain P-wave modulus.
    const double dx = 0.05;
    auto cloud = test::squareLattice(400, 6, dx);
    auto solver = makeSolver(cloud);
    solver->setup().boundaryConditions.addRoller(where(cloud, [](const Vector3&) { return true; }), Eigen::Vector2d::UnitY());
    const double M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
    const double c = std::sqrt(M / rho);
    // A velocity pulse v = a exp(-((x - x0)/w)^2) at zero strain splits into two halves that
    // travel at -c and +c; follow the peak of the right-moving one.
    const double x0 = 100 * dx, w = 8 * dx, a = 1e-3;
    auto& s = solver->state();
    for (std::size_t i = 0; i < cloud.size(); ++i) s.v[i].x() = a * std::exp(-std::pow((cloud.positions[i].x() - x0) / w, 2));
    solver->initialiseAccelerations(Eigen::Vector2d::Zero());
    const double dt = 0.5 * solver->stableTimeStep();
    auto peak = [&](double from) {
        // The peak of v_x along the middle row right of `from`, refined by a parabola.
        std::size_t best = 0;
        double bestV = -1;
        for (std::size_t i = 0; i < cloud.size(); ++i)
            if (std::abs(cloud.positions[i].y() - 2.5 * dx) < 1e-9 && cloud.positions[i].x() >= from && s.v[i].x() > bestV) {
                bestV = s.v[i].x();
                best = i;
            }
        const double vm = s.v[best - 1].x(), vp = s.v[best + 1].x();
        return cloud.positions[best].x() + 0.5 * dx * (vm - vp) / (vm - 2 * bestV + vp);
    };
    // Let the two halves separate (40 dx of travel), then time the right one over 150 dx.
    const int settle = static_cast<int>(40 * dx / (c * dt)), steps = static_cast<int>(150 * dx / (c * dt));
    for (int n = 0; n < settle; ++n) solver->step(dt, 0, Eigen::Vector2d::Zero());
    const double start = peak(x0);
    for (int n = 0; n < steps; ++n) solver->step(dt, 0, Eigen::Vector2d::Zero());
    const double speed = (peak(x0) - start) / (steps * dt);
    std::cout << "P-wave speed " << speed << " m/s, sqrt(M/rho) = " << c << " m/s\n";
    EXPECT_NEAR(speed / c, 1.0, 0.03);
}

TEST(Solver, GeostaticStressOfConfinedColumn)
{
    // Fixed base (two rows), rollers on both sides, gravity, damped to rest: away from the
    // boundaries sigma_yy = -rho g (H - y) (H the top surface, half a spacing above the top row)
    // and sigma_xx = K0 sigma_yy with K0 = nu / (1 - nu) (uniaxial strain).
    const double dx = 0.5;
    const int nx = 24, ny = 36;
    auto cloud = test::squareLattice(nx, ny, dx);
    const double g = 9.81, H = ny * dx, W = nx * dx;
    auto solver = makeSolver(cloud, Eigen::Vector2d(0, -g));
    solver->setup().boundaryConditions.addFixed(where(cloud, [&](const Vector3& X) { return X.y() < 2 * dx; }));
    solver->setup().boundaryConditions.addRoller(where(cloud, [&](const Vector3& X) { return X.x() < dx || X.x() > W - dx; }),
                                         Eigen::Vector2d::UnitX());
    SolverSettings settings;
    StageSettings geo;
    geo.name = "geostatic";
    geo.geostatic = true;
    geo.duration = 20;
    geo.kineticEnergyTolerance = 1e-8;
    settings.stages = {geo};
    settings.endTime = 20;
    settings.logInterval = 100000;
    const double dt = 0.5 * solver->stableTimeStep();
    solver->initialiseAccelerations(Eigen::Vector2d(0, -g));
    std::ostringstream log;
    solver->run(settings, dt, nullptr, log);
    ASSERT_NE(log.str().find("converged"), std::string::npos) << log.str();
    const auto sigma = solver->model().averageStress(solver->state().bonds);
    double worstYY = 0, worstK0 = 0;
    int checked = 0;
    // "Away from the boundaries": two horizons, as the force on a particle involves the families
    // of its neighbours (the surface layer of peridynamics is that thick).
    const double delta = 3 * dx;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const auto& X = cloud.positions[i];
        if (X.x() < 2 * delta || X.x() > W - 2 * delta || X.y() < 2 * dx + 2 * delta || X.y() > H - 2 * delta) continue;
        const double expected = -rho * g * (H - X.y());
        const double syy = sigma[i].component[3], sxx = sigma[i].component[0];
        worstYY = std::max(worstYY, std::abs(syy / expected - 1));
        worstK0 = std::max(worstK0, std::abs((sxx / syy) / (nu / (1 - nu)) - 1));
        ++checked;
    }
    std::cout << checked << " particles: largest relative error sigma_yy " << worstYY << ", K0 " << worstK0 << "\n";
    EXPECT_GT(checked, 50);
    EXPECT_LT(worstYY, 0.05);
    EXPECT_LT(worstK0, 0.05);
}

TEST(Solver, EnergyOfUndampedVibrationIsConserved)
{
    // A free block with a smooth initial velocity field (no gravity, no damping): kinetic plus
    // elastic energy (1/2 sigma : D^-1 : sigma per bond, averaged over the particle) stays constant.
    const double dx = 0.5;
    auto cloud = test::squareLattice(16, 16, dx);
    auto solver = makeSolver(cloud);
    auto& s = solver->state();
    const double L = 16 * dx;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const auto& X = cloud.positions[i];
        s.v[i] = 0.01 * Eigen::Vector2d(std::sin(M_PI * X.x() / L) * std::cos(M_PI * X.y() / L), 0.5 * std::cos(M_PI * X.x() / L));
    }
    solver->initialiseAccelerations(Eigen::Vector2d::Zero());
    const double dt = 0.5 * solver->stableTimeStep();
    const double E0 = solver->kineticEnergy() + solver->elasticEnergy();
    // Velocity Verlet conserves a nearby energy: the measured one oscillates by O((omega dt)^2)
    // about it. The drift is the change of its mean from the first to the last thousand steps.
    double worst = 0, early = 0, late = 0;
    for (int n = 1; n <= 10000; ++n) {
        solver->step(dt, 0, Eigen::Vector2d::Zero());
        const double e = solver->kineticEnergy() + solver->elasticEnergy();
        worst = std::max(worst, std::abs(e - E0) / E0);
        if (n <= 1000) early += e / 1000;
        if (n > 9000) late += e / 1000;
    }
    std::cout << "energy over 1e4 steps: largest deviation " << worst << " of E_0, drift of the mean "
              << (late - early) / E0 << "\n";
    EXPECT_LT(std::abs(late - early) / E0, 0.01);
    EXPECT_LT(worst, 0.02); // the oscillation itself stays small: no growing mode
}

namespace {
using test::shakenSlope; // 1200 particles: above the parallel threshold

// The restart of shakenSlope(cloud) at its start, written into dir/restart.
std::filesystem::path writeStartingRestart(const test::TemporaryDirectory& dir, ParticleCloud& cloud)
{
    auto writer = shakenSlope(cloud);
    writer->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    const auto restart = dir.path() / "restart";
    writer->writeRestart(restart, 0.0);
    return restart;
}
} // namespace

TEST(Solver, RestartIsBitIdentical)
{
    test::TemporaryDirectory dir;
    dir.write("system/controlDict", "writeFormat ascii;\nwritePrecision 6;\ntimePrecision 10;\n");
    const Case c(dir.path());
    ParticleCloud cloud;
    const double dt = 2e-3;
    std::ostringstream log;
    auto straight = shakenSlope(cloud);
    straight->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    straight->run(test::geostaticThenShaking(160 * dt), dt, nullptr, log);

    auto first = shakenSlope(cloud);
    first->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    auto firstSettings = test::geostaticThenShaking(80 * dt);
    firstSettings.purgeRestart = 0; // every restart kept, for the resume at step 40 too
    first->run(firstSettings, dt, &c, log); // stops inside the shaking stage, writes restart/
    // Resume inside the shaking stage (step 80) and inside the geostatic stage (step 40).
    for (int from : {80, 40}) {
        auto resumed = shakenSlope(cloud);
        resumed->readRestart(c.timePath(timeName(from * dt, 10)) / "restart");
        resumed->run(test::geostaticThenShaking(160 * dt), dt, nullptr, log);
        test::expectSameBits(straight->state(), resumed->state());
    }
    // The field files are there for pdToVTK.
    for (const char* f : {"D", "U", "sigma", "damage"})
        EXPECT_TRUE(std::filesystem::exists(c.timePath(timeName(80 * dt, 10)) / f)) << f;
}

TEST(Solver, OneAndTwoThreadsGiveTheSameBits)
{
    ParticleCloud cloud;
    const double dt = 2e-3;
    std::ostringstream log;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    auto one = shakenSlope(cloud);
    one->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    one->run(test::geostaticThenShaking(120 * dt), dt, nullptr, log);
    omp_set_num_threads(2);
    auto two = shakenSlope(cloud);
    two->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    two->run(test::geostaticThenShaking(120 * dt), dt, nullptr, log);
    omp_set_num_threads(saved);
    test::expectSameBits(one->state(), two->state());
}

TEST(Solver, TheThreadsParticleRangesJoinUpToAllParticles)
{
    // The solver's own loops take threadParticles(t, T) for t < T: whatever split the kernel's
    // scheduler replays (1200 particles: 38 chunks of 32, the last half full), the ranges must join
    // up to [0, n), split at chunk boundaries (the equal split of the particles would cut at 600,
    // not a multiple of 32): with the kernel's two threads as it replays them, with another count
    // the equal split of the chunks (thread 1 of 3: chunks 38/3 = 12 to 2 x 38/3 = 25).
    ParticleCloud cloud;
    auto solver = shakenSlope(cloud);
    const int saved = omp_get_max_threads();
    omp_set_num_threads(2);
    solver->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    const double dt = 0.5 * solver->stableTimeStep();
    std::ostringstream log;
    solver->run(test::geostaticThenShaking(20 * dt), dt, nullptr, log);
    omp_set_num_threads(saved);
    const std::size_t n = cloud.size();
    for (const int threads : {1, 2, 3}) {
        std::size_t next = 0;
        for (int t = 0; t < threads; ++t) {
            const auto [first, last] = solver->model().threadParticles(t, threads);
            EXPECT_EQ(first, next) << "thread " << t << " of " << threads;
            EXPECT_LE(first, last);
            next = last;
        }
        EXPECT_EQ(next, n) << threads << " threads";
    }
    // (At a chunk boundary, or at n where one thread took every chunk: under load the other may
    // get none, and 1200 is not a multiple of 32.)
    const std::size_t split = solver->model().threadParticles(0, 2).second;
    EXPECT_TRUE(split % 32 == 0 || split == n) << split;
    EXPECT_EQ(solver->model().threadParticles(1, 3), (std::pair<std::size_t, std::size_t>(12 * 32, 25 * 32)));
}

TEST(Solver, ARestartWithAnOutOfPlaneShearOrAnotherBondCountIsRefused)
{
    // Plane strain carries no sigma_xz, sigma_yz (the 2D stress update neither reads nor writes
    // them), so a restart that has one is refused rather than silently dropped; a bondStress of
    // another length is refused before anything of it is copied.
    test::TemporaryDirectory dir;
    ParticleCloud cloud;
    const auto restart = writeStartingRestart(dir, cloud);
    const auto bondStressFile = restart / "bondStress";
    const auto original = readField<SymmTensor>(bondStressFile);
    const FieldWriteOptions binary{WriteFormat::binary, 17, "restart"};
    auto refusal = [&](const std::vector<SymmTensor>& stress) {
        writeField(bondStressFile, stress, binary);
        auto reader = shakenSlope(cloud);
        try {
            reader->readRestart(restart);
        } catch (const IOError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    ASSERT_EQ(refusal(original), "accepted"); // the file as written reads back
    for (const int k : {2, 4}) { // xz, yz of xx xy xz yy yz zz
        auto stress = original;
        stress[7].component[k] = 1.0;
        const std::string message = refusal(stress);
        EXPECT_NE(message.find("bond 7 has an out-of-plane shear stress"), std::string::npos) << message;
        EXPECT_NE(message.find("bondStress"), std::string::npos) << message;
    }
    for (const std::size_t n : {original.size() - 1, original.size() + 1}) {
        auto stress = original;
        stress.resize(n);
        const std::string message = refusal(stress);
        EXPECT_NE(message.find("restart state has " + std::to_string(n) + " bonds"), std::string::npos) << message;
    }
}

TEST(Solver, ARestartForOtherReferenceParticlesIsRefused)
{
    // The same particles in another order (what blockParticles writes since it orders them column
    // by column, or renumberParticles does) have the same particle and bond counts; their restart
    // state would give each particle another's positions and bonds. Refused, as is a restart without
    // the fingerprint (written before it existed).
    test::TemporaryDirectory dir;
    ParticleCloud cloud;
    const auto restart = writeStartingRestart(dir, cloud);
    const ParticleCloud reordered = reorderedCloud(cloud, bandwidthReducingOrder(cloud));
    ASSERT_NE(reordered.positions, cloud.positions);
    auto reader = makeSolver(reordered, Eigen::Vector2d(0, -9.81));
    try {
        reader->readRestart(restart);
        ADD_FAILURE() << "a restart of the particles in another order was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("written for other reference particles"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("restartProperties"), std::string::npos) << e.what();
    }
    // The same cloud reads it back; without the key it is refused.
    EXPECT_NO_THROW(shakenSlope(cloud)->readRestart(restart));
    std::string properties = readFileToString(restart / "restartProperties");
    const auto at = properties.find("referenceFingerprint");
    ASSERT_NE(at, std::string::npos);
    properties.erase(at, properties.find('\n', at) - at);
    writeFileAtomically(restart / "restartProperties", [&](std::ostream& os) { os << properties; });
    try {
        shakenSlope(cloud)->readRestart(restart);
        ADD_FAILURE() << "a restart without referenceFingerprint was accepted";
    } catch (const IOError& e) {
        EXPECT_NE(std::string(e.what()).find("no referenceFingerprint"), std::string::npos) << e.what();
    }
}

TEST(Solver, TheRestartKeepsTheInternalVariablesBondByBond)
{
    // The solver keeps the internal variables variable by variable; bondInternal keeps them bond by
    // bond (nInternal per bond, as restarts written before that change), whatever the padding:
    // value k of bond b at b * nInternal + k, and read back into the same places.
    test::TemporaryDirectory dir;
    const ParticleCloud cloud = test::squareLattice(30, 10, 0.5);
    auto soil = [&] {
        return std::make_unique<ExplicitSolver<2>>(cloud, props(cloud.dx), std::make_unique<DruckerPrager>(Dictionary::parse(
            "model druckerPrager; rho 2000; E 2e7; nu 0.3; cohesion 5e3; frictionAngle 30; dilationAngle 0; beta 1;")),
            Eigen::Vector2d::Zero());
    };
    auto writer = soil();
    auto& bonds = writer->state().bonds;
    const int nq = bonds.nInternal;
    ASSERT_EQ(nq, DruckerPrager::nVariables);
    for (std::size_t b = 0; b < bonds.nBonds; ++b)
        for (int k = 0; k < nq; ++k) bonds.internalVariables(b)[k] = 1000.0 * static_cast<double>(b) + k;
    const auto restart = dir.path() / "restart";
    writer->writeRestart(restart, 0.0);
    const auto file = readField<double>(restart / "bondInternal");
    ASSERT_EQ(file.size(), bonds.nBonds * nq);
    for (std::size_t b = 0; b < bonds.nBonds; ++b)
        for (int k = 0; k < nq; ++k) ASSERT_EQ(file[b * nq + k], 1000.0 * static_cast<double>(b) + k) << "bond " << b << ", variable " << k;
    auto reader = soil();
    reader->readRestart(restart);
    for (std::size_t b = 0; b < bonds.nBonds; ++b)
        for (int k = 0; k < nq; ++k)
            ASSERT_EQ(reader->state().bonds.internalVariable(b, k), 1000.0 * static_cast<double>(b) + k) << "bond " << b << ", variable " << k;
}

TEST(Solver, ARestartThatFailsToBeWrittenIsNotMarkedComplete)
{
    // The restart's files are written by several threads at once, restartProperties (what makes a
    // restart/ one to resume from) after all of them. A rewrite in place whose bondStress cannot be
    // written (a folder of that name is in the way of the rename) must leave no marker: neither a new
    // one nor the old one beside the arrays of two different writes.
    test::TemporaryDirectory dir;
    ParticleCloud cloud;
    const auto restart = writeStartingRestart(dir, cloud);
    ASSERT_TRUE(std::filesystem::exists(restart / "restartProperties"));
    std::filesystem::remove(restart / "bondStress");
    dir.write("restart/bondStress/in the way", "");
    auto writer = shakenSlope(cloud);
    writer->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    try {
        writer->writeRestart(restart, 0.0);
        ADD_FAILURE() << "the write of bondStress did not fail";
    } catch (const IOError& e) {
        EXPECT_NE(std::string(e.what()).find("bondStress"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(restart / "restartProperties")) << "an incomplete restart is marked complete";
    EXPECT_TRUE(std::filesystem::exists(restart / "bondInternal")) << "the other arrays are written all the same";
}

TEST(Solver, RandomPerturbationStaysBoundedWithoutZeroEnergyModes)
{
    // A free elastic block kicked with random particle velocities (every wavelength down to the
    // lattice spacing): with the bond-associated F_xi no mode escapes the strain energy, so the
    // total energy stays at its initial value and no particle can move faster than energy allows,
    // |v| <= sqrt(2 E_0 / m). (The classic correspondence model without stabilisation is run the
    // same way beside it in ClassicCorrespondenceTest.cpp, where its spurious mode shows.)
    const double dx = 0.5;
    auto cloud = test::squareLattice(16, 16, dx);
    auto solver = makeSolver(cloud);
    std::uint64_t seed = 2024;
    for (auto& v : solver->state().v)
        for (int d = 0; d < 2; ++d) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            v[d] = 1e-3 * (static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5);
        }
    solver->initialiseAccelerations(Eigen::Vector2d::Zero());
    const double dt = 0.5 * solver->stableTimeStep();
    const double E0 = solver->kineticEnergy();
    const double vMax = std::sqrt(2 * E0 / solver->mass(0));
    // Verlet's energy error oscillates by O((omega dt)^2) for lattice-scale modes, so compare the
    // mean energy of the first and the last thousand steps: a growing mode would show as a drift.
    double fastest = 0, early = 0, late = 0;
    for (int n = 1; n <= 10000; ++n) {
        solver->step(dt, 0, Eigen::Vector2d::Zero());
        fastest = std::max(fastest, solver->maxSpeed());
        if (n % 10 == 0 && (n <= 1000 || n > 9000)) (n <= 1000 ? early : late) += solver->kineticEnergy() + solver->elasticEnergy();
    }
    early /= 100;
    late /= 100;
    std::cout << "random kick: mean energy of the first / last 1000 steps " << early / E0 << " / " << late / E0
              << " of E_0, fastest particle " << fastest << " m/s (bound " << vMax << ")\n";
    EXPECT_LT(std::abs(late - early) / E0, 0.01);
    EXPECT_LT(fastest, vMax);
}

TEST(Solver, BlockSlidingOnRigidGroundDeceleratesAtMuG)
{
    // Section 2.5 contact with Coulomb friction: an elastic block sliding on the rigid ground under
    // gravity loses speed at mu g (Newton's second law with the friction force mu M g), so its
    // centre of mass moves at v0 - mu g t until it stops; no particle ends below the ground.
    const double dx = 0.25, g = 9.81, mu = 0.3, v0 = 1.0;
    auto cloud = test::squareLattice(16, 6, dx);
    auto solver = makeSolver(cloud, Eigen::Vector2d(0, -g));
    solver->setup().ground = RigidGround<2>(Eigen::Vector2d(0, 0.5 * dx), Eigen::Vector2d(0, 1), mu);
    for (auto& v : solver->state().v) v = Eigen::Vector2d(v0, 0);
    solver->initialiseAccelerations(Eigen::Vector2d(0, -g));
    const double dt = 0.5 * solver->stableTimeStep();
    const int steps = static_cast<int>(0.2 / dt);
    double lowest = 1e9;
    for (int n = 0; n < steps; ++n) {
        solver->step(dt, 0, Eigen::Vector2d(0, -g));
        for (const auto& x : solver->state().x) lowest = std::min(lowest, x.y());
    }
    double vx = 0;
    for (const auto& v : solver->state().v) vx += v.x() / cloud.size();
    const double expected = v0 - mu * g * steps * dt;
    std::cout << "sliding block: mean velocity " << vx << " m/s, v0 - mu g t = " << expected << " m/s\n";
    // 5 % of v0: the block rings after gravity is switched on, so the normal force on the base
    // fluctuates about M g.
    EXPECT_NEAR(vx, expected, 0.05 * v0);
    EXPECT_GE(lowest, 0.5 * dx - 1e-12) << "a particle crossed the ground";
}
