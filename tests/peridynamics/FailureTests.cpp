// Bond and particle failure (section 2.3) against closed forms: eq. 17 against the bond-based
// forms of Silling & Askari (2005) and Ha & Bobaru (2010) and the Lame form of the 2D bulk moduli;
// the bonds an affine stretch breaks against a brute-force count of the bonds whose stretch
// (eq. 16) reaches s0; particles that lose every bond fall freely (a = g to the bit); an inverted
// particle fails instead of stopping the run; restart and thread count do not change which bonds
// break (bit-identical states and intact flags).

#include "Lattice.hpp"
#include "RestartSupport.hpp"

#include "TemporaryDirectory.hpp"
#include "constitutive/LinearElastic.hpp"
#include "core/Error.hpp"
#include "peridynamics/ExplicitSolver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

using namespace periSlide;

namespace {

constexpr double rho = 2500, E = 30e6, nu = 0.25;

std::unique_ptr<ExplicitSolver<2>> makeSolver(const ParticleCloud& cloud, Eigen::Vector2d g = Eigen::Vector2d::Zero())
{
    PeridynamicProperties p;
    p.horizon = 3 * cloud.dx;
    return std::make_unique<ExplicitSolver<2>>(cloud, p, std::make_unique<LinearElastic>(rho, E, nu), g);
}

std::unique_ptr<BondFailureCriterion> criticalStretch(double s0)
{
    const auto d = Dictionary::parse("type criticalStretch; criticalStretch " + std::to_string(s0) + ";");
    return BondFailureRegistry::create("criticalStretch", d.where(), "criterion", d, BondFailureContext{});
}

std::int64_t brokenBonds(const BondState<2>& s)
{
    std::int64_t n = 0;
    for (auto f : s.intact) n += !f;
    return n;
}

} // namespace

TEST(CriticalStretch, Equation17AgainstBondBasedAndLameForms)
{
    const double Gc = 40, delta = 1.5;
    // 3D with nu = 1/4 (bond-based peridynamics): s0 = sqrt(5 Gc / (6 E delta)) (Silling & Askari 2005, k = 2E/3).
    EXPECT_NEAR(criticalStretchFromEnergyReleaseRate(Gc, E, 0.25, delta, 3, false), std::sqrt(5 * Gc / (6 * E * delta)), 1e-15);
    // 2D plane stress with nu = 1/3 (bond-based): s0 = sqrt(4 pi Gc / (9 E delta)) (Ha & Bobaru 2010).
    EXPECT_NEAR(criticalStretchFromEnergyReleaseRate(Gc, E, 1.0 / 3.0, delta, 2, true),
                std::sqrt(4 * std::numbers::pi * Gc / (9 * E * delta)), 1e-15);
    // 2D bulk moduli from the Lame constants: plane strain kappa' = lambda + mu, plane stress
    // kappa' = lambda* + mu with lambda* = 2 lambda mu / (lambda + 2 mu).
    for (double v : {0.2, 0.3, 0.45}) {
        const double lambda = E * v / ((1 + v) * (1 - 2 * v)), mu = E / (2 * (1 + v));
        const double strain = lambda + mu, stress = 2 * lambda * mu / (lambda + 2 * mu) + mu;
        EXPECT_NEAR(criticalStretchFromEnergyReleaseRate(Gc, E, v, delta, 2, false),
                    std::sqrt(std::numbers::pi * Gc / (3 * strain * delta)), 1e-15);
        EXPECT_NEAR(criticalStretchFromEnergyReleaseRate(Gc, E, v, delta, 2, true),
                    std::sqrt(std::numbers::pi * Gc / (3 * stress * delta)), 1e-15);
    }
    // 1D: the energy of a bar broken across the horizon, s0 = sqrt(3 Gc / (E delta)).
    EXPECT_NEAR(criticalStretchFromEnergyReleaseRate(Gc, E, 0.25, delta, 1, false), std::sqrt(3 * Gc / (E * delta)), 1e-15);
}

TEST(CriticalStretch, DictionaryErrorsNameTheKey)
{
    const auto both = Dictionary::parse("type criticalStretch; criticalStretch 0.1; energyReleaseRate 10;", "bf");
    EXPECT_THROW(BondFailureRegistry::create("criticalStretch", both.where(), "criterion", both, BondFailureContext{}), InputError);
    const auto negative = Dictionary::parse("type criticalStretch; criticalStretch -0.1;", "bf");
    try {
        BondFailureRegistry::create("criticalStretch", negative.where(), "criterion", negative, BondFailureContext{});
        FAIL() << "a negative critical stretch was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bf:1"), std::string::npos) << e.what();
    }
}

TEST(Failure, AffineStretchBreaksExactlyTheBondsBeyondTheCriticalStretch)
{
    const double dx = 0.5, s0 = 0.05;
    const auto cloud = test::squareLattice(16, 16, dx);
    for (const double e : {0.049, 0.06}) {
        auto solver = makeSolver(cloud);
        auto& model = solver->model();
        MaterialFailure<2> failure(model, criticalStretch(s0), true);
        auto& s = solver->state();
        for (auto& x : s.x) x.x() *= 1 + e; // x = diag(1 + e, 1) X
        failure.breakBonds(s.x, s.bonds, model);
        // Brute force: the stretch of a bond at angle theta is sqrt((1+e)^2 cos^2 + sin^2) - 1.
        const auto& fam = model.families();
        const auto& X = model.referencePositions();
        std::int64_t expected = 0;
        for (std::size_t A = 0; A < fam.nParticles(); ++A)
            for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1]; ++b) {
                const Eigen::Vector2d xi = X[fam.neighbours[b]] - X[A];
                const double stretch = std::hypot((1 + e) * xi.x(), xi.y()) / xi.norm() - 1;
                const bool breaks = stretch >= s0;
                expected += breaks;
                ASSERT_EQ(s.bonds.intact[b], breaks ? 0 : 1) << "bond " << A << "-" << fam.neighbours[b] << " stretch " << stretch;
            }
        if (e < s0) EXPECT_EQ(expected, 0);
        else EXPECT_GT(expected, 0);
        // The bonds left span the plane everywhere: no particle failed.
        for (double f : failedParticles(fam, s.bonds)) EXPECT_EQ(f, 0.0);
    }
}

TEST(Failure, ParticlesThatLoseEveryBondFallFreely)
{
    const double dx = 0.5, dt = 1e-3;
    const Eigen::Vector2d g(0, -9.81);
    const auto cloud = test::squareLattice(10, 10, dx);
    auto solver = makeSolver(cloud, g);
    solver->failure = MaterialFailure<2>(solver->model(), criticalStretch(0.05), true);
    auto& s = solver->state();
    for (auto& x : s.x) x *= 1.2; // every bond stretched by 20 %
    solver->initialiseAccelerations(g);
    solver->step(dt, 0.0, g);
    EXPECT_EQ(brokenBonds(s.bonds), static_cast<std::int64_t>(s.bonds.nBonds));
    for (double f : failedParticles(solver->model().families(), s.bonds)) EXPECT_EQ(f, 1.0);
    // No force state left: the acceleration is gravity to the bit, and stays so.
    for (int k = 0; k < 10; ++k) solver->step(dt, 0.0, g);
    for (const auto& a : s.a) ASSERT_EQ(a, g);
}

TEST(Failure, InvertedParticlesFailInsteadOfStoppingTheRun)
{
    const double dx = 0.5, dt = 1e-3;
    const auto cloud = test::squareLattice(8, 8, dx);
    for (const bool particleFailure : {true, false}) {
        auto solver = makeSolver(cloud);
        solver->failure = MaterialFailure<2>(solver->model(), nullptr, particleFailure);
        auto& s = solver->state();
        solver->initialiseAccelerations(Eigen::Vector2d::Zero());
        for (auto& x : s.x) x.x() = -x.x(); // a mirror image: det F_xi = -1 for every bond, no bond stretched
        if (!particleFailure) {
            EXPECT_THROW(solver->step(dt, 0.0, Eigen::Vector2d::Zero()), Error);
            continue;
        }
        solver->step(dt, 0.0, Eigen::Vector2d::Zero());
        for (double f : failedParticles(solver->model().families(), s.bonds)) EXPECT_EQ(f, 1.0);
        for (const auto& a : s.a) EXPECT_EQ(a, Eigen::Vector2d::Zero());
    }
}

namespace {
// A 30 m x 10 m block (1200 particles: above the parallel threshold) on a fixed base, its top
// rows pulled up at 0.3 m/s with a small critical stretch: bonds tear both before and after the
// restart at step 80 (the test checks that it is so).
std::unique_ptr<ExplicitSolver<2>> tornBlock(ParticleCloud& cloud)
{
    const double dx = 0.5;
    cloud = test::squareLattice(60, 20, dx);
    auto solver = makeSolver(cloud);
    std::vector<label> base, top;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        if (cloud.positions[i].y() < dx) base.push_back(static_cast<label>(i));
        if (cloud.positions[i].y() > 10 - 2 * dx) top.push_back(static_cast<label>(i));
    }
    solver->boundaryConditions.addFixed(base);
    solver->boundaryConditions.addVelocity(top, Eigen::Vector2d(0, 0.3));
    solver->failure = MaterialFailure<2>(solver->model(), criticalStretch(0.004), true);
    return solver;
}

SolverSettings dynamicTo(double endTime)
{
    SolverSettings st;
    StageSettings dyn;
    dyn.name = "pull";
    st.stages = {dyn};
    st.endTime = endTime;
    st.writeInterval = 40;
    st.logInterval = 1000000;
    return st;
}
} // namespace

TEST(Failure, RestartAndThreadCountDoNotChangeWhichBondsBreak)
{
    test::TemporaryDirectory dir;
    dir.write("system/controlDict", "writeFormat ascii;\nwritePrecision 6;\ntimePrecision 10;\n");
    const Case c(dir.path());
    ParticleCloud cloud;
    const double dt = 2e-3;
    std::ostringstream log;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    auto straight = tornBlock(cloud);
    straight->initialiseAccelerations(Eigen::Vector2d::Zero());
    straight->run(dynamicTo(160 * dt), dt, nullptr, log);
    omp_set_num_threads(2);
    auto first = tornBlock(cloud);
    first->initialiseAccelerations(Eigen::Vector2d::Zero());
    first->run(dynamicTo(80 * dt), dt, &c, log);
    const auto brokenAtRestart = brokenBonds(first->state().bonds);
    auto resumed = tornBlock(cloud);
    resumed->readRestart(c.timePath(timeName(80 * dt, 10)) / "restart");
    resumed->run(dynamicTo(160 * dt), dt, nullptr, log);
    omp_set_num_threads(saved);
    std::cout << "broken bonds: " << brokenAtRestart << " at the restart, " << brokenBonds(straight->state().bonds)
              << " at the end\n";
    // Bonds break before and after the restart, so both the rebuilt reference and the later
    // breaking are exercised.
    ASSERT_GT(brokenAtRestart, 0);
    ASSERT_GT(brokenBonds(straight->state().bonds), brokenAtRestart);
    test::expectSameBits(straight->state(), resumed->state());
    EXPECT_EQ(straight->state().bonds.intact, resumed->state().bonds.intact);
    EXPECT_TRUE(std::filesystem::exists(c.timePath(timeName(80 * dt, 10)) / "failed"));
}

TEST(Failure, BreakingABondWithoutMotionChangesNoStress)
{
    // Rebuilding a particle's reference changes its F_xi under a non-affine deformation; that change
    // is not a strain increment (nothing moved), so no stress may change because of it.
    const double dx = 0.5;
    const auto cloud = test::squareLattice(10, 10, dx);
    auto solver = makeSolver(cloud);
    auto& model = solver->model();
    auto& s = solver->state();
    std::uint64_t seed = 7;
    for (auto& x : s.x)
        for (int d = 0; d < 2; ++d) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            x[d] += 1e-3 * dx * (static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5);
        }
    model.updateBonds(s.x, s.bonds);
    const auto before = s.bonds.stress;
    const std::size_t A = 55; // an interior particle
    const auto& fam = model.families();
    const std::int64_t b = fam.offsets[A];
    s.bonds.intact[b] = 0;
    s.bonds.intact[fam.reverse[b]] = 0;
    ASSERT_TRUE(model.rebuildReference(A, s.bonds.intact));
    ASSERT_TRUE(model.rebuildReference(static_cast<std::size_t>(fam.neighbours[b]), s.bonds.intact));
    model.updateBonds(s.x, s.bonds);
    for (std::size_t k = 0; k < s.bonds.nBonds; ++k) {
        if (!s.bonds.intact[k]) continue;
        for (int c = 0; c < 6; ++c) ASSERT_EQ(s.bonds.stress[c * s.bonds.stride + k], before[c * s.bonds.stride + k]) << "bond " << k;
    }
    // The new F_xi are stored: a further step without motion changes nothing either.
    model.updateBonds(s.x, s.bonds);
    for (std::size_t k = 0; k < s.bonds.nBonds; ++k)
        if (s.bonds.intact[k]) ASSERT_EQ(s.bonds.stress[k], before[k]) << "bond " << k;
}
