// Bond and particle failure (section 2.3) against closed forms: eq. 17 against the bond-based
// forms of Silling & Askari (2005) and Ha & Bobaru (2010) and the Lame form of the 2D bulk moduli;
// the bonds an affine stretch breaks against a brute-force count of the bonds whose stretch
// (eq. 16) reaches s0; particles that lose every bond fall freely (a = g to the bit); an inverted
// particle fails instead of stopping the run; restart and thread count do not change which bonds
// break (bit-identical states and intact flags).

#include "Lattice.hpp"
#include "PropertiesError.hpp"
#include "RestartSupport.hpp"

#include "TemporaryDirectory.hpp"
#include "constitutive/DruckerPrager.hpp"
#include "constitutive/LinearElastic.hpp"
#include "core/Error.hpp"
#include "peridynamics/BondAssociatedModel.hpp"
#include "peridynamics/ExplicitSolver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

using namespace periSlide;

namespace {

constexpr double rho = 2500, E = 30e6, nu = 0.25;

std::unique_ptr<ExplicitSolver<2>> makeSolver(const ParticleCloud& cloud, Eigen::Vector2d g = Eigen::Vector2d::Zero(),
                                              bool druckerPrager = false)
{
    PeridynamicProperties p;
    p.horizon = 3 * cloud.dx;
    std::unique_ptr<ConstitutiveModel> material;
    if (druckerPrager) // the soil of Table 2
        material = std::make_unique<DruckerPrager>(Dictionary::parse(
            "model druckerPrager; rho 2500; E 30e6; nu 0.25; cohesion 5e3; frictionAngle 15; dilationAngle 0; beta 1;"));
    else
        material = std::make_unique<LinearElastic>(rho, E, nu);
    return std::make_unique<ExplicitSolver<2>>(cloud, p, std::move(material), g);
}

std::unique_ptr<BondFailureCriterion> criticalStretch(double s0)
{
    const auto d = Dictionary::parse("type criticalStretch; criticalStretch " + std::to_string(s0) + ";");
    return BondFailureRegistry::create("criticalStretch", d.where(), "criterion", d, BondFailureContext{});
}

template <int Dim> std::int64_t brokenBonds(const BondState<Dim>& s)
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
        model.updateBonds(s.x, s.bonds);
        failure.apply(s.x, s.bonds, model);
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
    solver->setup().failure = MaterialFailure<2>(solver->model(), criticalStretch(0.05), true);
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
        solver->setup().failure = MaterialFailure<2>(solver->model(), nullptr, particleFailure);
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

TEST(Failure, OnlyTheParticlesWhoseBondsInvertFail)
{
    // The left half of a 48 x 48 block (2304 particles: the parallel path, in chunks of particles)
    // mirrored: a particle whose whole family lies in the mirrored half has det F_xi = -1 on every
    // bond and must fail; one farther than the horizon from it sees no mirrored neighbour (F_xi = I)
    // and must keep its bonds. Which particles a batch of bonds belongs to is thus checked across
    // particle and thread boundaries.
    const double dx = 0.5, dt = 1e-3, horizon = 3 * dx, half = 12.0;
    const auto cloud = test::squareLattice(48, 48, dx);
    auto solver = makeSolver(cloud);
    solver->setup().failure = MaterialFailure<2>(solver->model(), nullptr, true);
    auto& s = solver->state();
    solver->initialiseAccelerations(Eigen::Vector2d::Zero());
    for (auto& x : s.x)
        if (x.x() < half) x.x() = 2 * half - x.x() + 100.0; // mirrored and moved clear of the other half
    auto side = [&](std::size_t i) {
        const double X = cloud.positions[i].x();
        return X < half - horizon - 1e-9 ? -1 : X > half + horizon + 1e-9 ? 1 : 0;
    };
    // The kernel's own verdict first (failure would fail a missed particle through its neighbours).
    {
        auto bonds = s.bonds;
        solver->model().updateBonds(s.x, bonds);
        std::vector<int> flagged(cloud.size(), 0);
        for (const std::size_t i : solver->model().invertedParticles()) flagged[i] = 1;
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            if (side(i) == 0) continue;
            EXPECT_EQ(flagged[i], side(i) < 0 ? 1 : 0) << "particle " << i << " at X = " << cloud.positions[i].x();
        }
    }
    solver->step(dt, 0.0, Eigen::Vector2d::Zero());
    const auto failed = failedParticles(solver->model().families(), s.bonds);
    int inside = 0, outside = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        if (side(i) < 0) {
            EXPECT_EQ(failed[i], 1.0) << "particle " << i << " at X = " << cloud.positions[i].x();
            ++inside;
        } else if (side(i) > 0) {
            EXPECT_EQ(failed[i], 0.0) << "particle " << i << " at X = " << cloud.positions[i].x();
            ++outside;
        }
    }
    EXPECT_GT(inside, 500);
    EXPECT_GT(outside, 500);
}

namespace {
// A 30 m x 10 m block (1200 particles: above the parallel threshold) on a fixed base, its top
// rows pulled up at 0.3 m/s with a small critical stretch: bonds tear both before and after the
// restart at step 80 (the test checks that it is so).
std::unique_ptr<ExplicitSolver<2>> tornBlock(ParticleCloud& cloud, bool druckerPrager)
{
    const double dx = 0.5;
    cloud = test::squareLattice(60, 20, dx);
    auto solver = makeSolver(cloud, Eigen::Vector2d::Zero(), druckerPrager);
    std::vector<label> base, top;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        if (cloud.positions[i].y() < dx) base.push_back(static_cast<label>(i));
        if (cloud.positions[i].y() > 10 - 2 * dx) top.push_back(static_cast<label>(i));
    }
    solver->setup().boundaryConditions.addFixed(base);
    solver->setup().boundaryConditions.addVelocity(top, Eigen::Vector2d(0, 0.3));
    solver->setup().failure = MaterialFailure<2>(solver->model(), criticalStretch(0.004), true);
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
    for (const bool druckerPrager : {false, true}) { // linear elastic, and the tutorials' soil
        SCOPED_TRACE(druckerPrager ? "Drucker-Prager" : "linear elastic");
        test::TemporaryDirectory dir;
        dir.write("system/controlDict", "writeFormat ascii;\nwritePrecision 6;\ntimePrecision 10;\n");
        const Case c(dir.path());
        ParticleCloud cloud;
        const double dt = 2e-3;
        std::ostringstream log;
        const int saved = omp_get_max_threads();
        omp_set_num_threads(1);
        auto straight = tornBlock(cloud, druckerPrager);
        straight->initialiseAccelerations(Eigen::Vector2d::Zero());
        straight->run(dynamicTo(160 * dt), dt, nullptr, log);
        omp_set_num_threads(2);
        auto first = tornBlock(cloud, druckerPrager);
        first->initialiseAccelerations(Eigen::Vector2d::Zero());
        first->run(dynamicTo(80 * dt), dt, &c, log);
        const auto brokenAtRestart = brokenBonds(first->state().bonds);
        auto resumed = tornBlock(cloud, druckerPrager);
        resumed->readRestart(c.timePath(timeName(80 * dt, 10)) / "restart");
        resumed->run(dynamicTo(160 * dt), dt, nullptr, log);
        omp_set_num_threads(saved);
        std::cout << "broken bonds: " << brokenAtRestart << " at the restart, " << brokenBonds(straight->state().bonds)
                  << " at the end\n";
        // Bonds break before and after the restart, so both the rebuilt reference and the later
        // breaking are exercised.
        ASSERT_GT(brokenAtRestart, 0);
        ASSERT_GT(brokenBonds(straight->state().bonds), brokenAtRestart);
        test::expectSameBits(straight->state(), resumed->state()); // internal variables too (no NaN: broken bonds are not updated)
        EXPECT_EQ(straight->state().bonds.intact, resumed->state().bonds.intact);
        EXPECT_TRUE(std::filesystem::exists(c.timePath(timeName(80 * dt, 10)) / "failed"));
    }
}

namespace {
// A 10 x 10 lattice at a random non-affine configuration, its stresses updated once from rest.
struct Perturbed {
    ParticleCloud cloud = test::squareLattice(10, 10, 0.5);
    std::unique_ptr<ExplicitSolver<2>> solver = makeSolver(cloud);
    Perturbed()
    {
        auto& s = solver->state();
        std::uint64_t seed = 7;
        for (auto& x : s.x)
            for (int d = 0; d < 2; ++d) {
                seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
                x[d] += 5e-4 * (static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5);
            }
        solver->model().updateBonds(s.x, s.bonds);
    }
};

std::vector<std::int64_t> bondsOf(const Families& fam, std::size_t A, const std::function<bool(const Eigen::Vector2d&)>& pick,
                                  const std::vector<Eigen::Vector2d>& X)
{
    std::vector<std::int64_t> out;
    for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1]; ++b)
        if (pick(X[fam.neighbours[b]] - X[A])) out.push_back(b);
    return out;
}
} // namespace

TEST(Failure, BreakingABondWithoutMotionChangesNoStress)
{
    // Rebuilding a particle's reference changes its F_xi under a non-affine deformation; that change
    // is not a strain increment (nothing moved), so no stress may change because of it.
    Perturbed p;
    auto& model = p.solver->model();
    auto& s = p.solver->state();
    const auto before = s.bonds.stress;
    MaterialFailure<2> failure(model, nullptr, true);
    const std::size_t A = 55; // an interior particle
    failure.breakBonds({model.families().offsets[A]}, s.x, s.bonds, model);
    for (int repeat = 0; repeat < 2; ++repeat) { // a further step without motion changes nothing either
        model.updateBonds(s.x, s.bonds);
        for (std::size_t k = 0; k < s.bonds.nBonds; ++k) {
            if (!s.bonds.intact[k]) continue;
            for (int c = 0; c < 6; ++c)
                ASSERT_EQ(s.bonds.stress[c * s.bonds.stride + k], before[c * s.bonds.stride + k]) << "bond " << k;
        }
    }
}

TEST(Failure, ParticleWithCollinearBondsLeftFailsAndItsNeighboursAreRebuilt)
{
    // Section 2.3: K_xi of the bonds left singular (all along x) -> the particle fails. Its
    // neighbours then hold exactly the reference of a fresh model in which every particle, not
    // only those the cascade chose, is rebuilt with the final flags (the constructor builds K_xi and
    // the pair blocks with the same functions, so this checks which particles the cascade rebuilds
    // and in what order, not the rebuild itself: the patch tests check that).
    Perturbed p;
    auto& model = p.solver->model();
    auto& s = p.solver->state();
    const auto& X = model.referencePositions();
    const std::size_t A = 55;
    const auto offAxis = bondsOf(model.families(), A, [](const Eigen::Vector2d& xi) { return std::abs(xi.y()) > 1e-9; }, X);
    {
        auto copy = s.bonds;
        MaterialFailure<2> strict(model, nullptr, false);
        EXPECT_THROW(strict.breakBonds(offAxis, s.x, copy, model), Error);
    }
    Perturbed q; // the same configuration, a fresh model
    auto& qs = q.solver->state();
    MaterialFailure<2> failure(q.solver->model(), nullptr, true);
    const auto events = failure.breakBonds(offAxis, qs.x, qs.bonds, q.solver->model());
    EXPECT_EQ(events.failedParticles, 1);
    EXPECT_EQ(events.firstFailed, 55);
    const auto failed = failedParticles(q.solver->model().families(), qs.bonds);
    for (std::size_t i = 0; i < failed.size(); ++i) EXPECT_EQ(failed[i], i == A ? 1.0 : 0.0) << i;
    // Reference: a fresh model whose every particle gets the final flags.
    Perturbed r;
    auto& rs = r.solver->state();
    rs.bonds.intact = qs.bonds.intact;
    std::vector<std::size_t> all(r.cloud.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i] = i;
        ASSERT_TRUE(i == A || r.solver->model().rebuildReference(i, rs.bonds.intact));
    }
    r.solver->model().recomputeForceStates(rs.x, rs.bonds, all);
    for (std::size_t i = 0; i < all.size(); ++i)
        EXPECT_LT((q.solver->model().forceDensity(i) - r.solver->model().forceDensity(i)).norm(),
                  1e-12 * (1 + r.solver->model().forceDensity(i).norm()))
            << "particle " << i;
}

TEST(Failure, RebuildingAParticleLeavesTheParticlesThatShareItsBlockAlone)
{
    // Particles with the same neighbourhood share one pair block; the first of them owns it. A
    // rebuilt owner must get its own block: every other particle keeps its forces to the bit.
    Perturbed p, untouched;
    auto& model = p.solver->model();
    auto& s = p.solver->state();
    const auto& fam = model.families();
    std::size_t owner = 0;
    while (fam.familySize(owner) < fam.maxFamilySize()) ++owner; // the first interior particle
    MaterialFailure<2> failure(model, nullptr, true);
    const std::int64_t b = fam.offsets[owner];
    const std::size_t other = static_cast<std::size_t>(fam.neighbours[b]);
    failure.breakBonds({b}, s.x, s.bonds, model);
    model.updateBonds(s.x, s.bonds);
    untouched.solver->model().updateBonds(untouched.solver->state().x, untouched.solver->state().bonds);
    // Only particles whose forces involve the broken bond's two ends may change: those within a
    // horizon of either.
    const auto& X = model.referencePositions();
    const double delta = 1.5 + 1e-9;
    int compared = 0;
    for (std::size_t i = 0; i < X.size(); ++i) {
        if ((X[i] - X[owner]).norm() <= delta || (X[i] - X[other]).norm() <= delta) continue;
        ASSERT_EQ(model.forceDensity(i), untouched.solver->model().forceDensity(i)) << "particle " << i;
        ++compared;
    }
    EXPECT_GT(compared, 50);
}

TEST(Failure, BondsBrokenInAStepKeepTheStepsStrainIncrement)
{
    // Uniform extension along x at a constant rate, applied as velocities: every F_xi equals the
    // same affine gradient whichever bonds are intact (the patch test), so the stresses of a
    // block whose x-aligned bonds break in the course of the run must equal those of a block
    // built with those bonds already broken. A step whose increment a rebuilt particle skipped
    // would leave its stress one increment behind.
    const auto cloud = test::squareLattice(12, 12, 0.5);
    const double rate = 0.5, dt = 1e-3; // 1/s
    auto prescribe = [&](ExplicitSolver<2>& solver) {
        const auto& X = solver.model().referencePositions();
        for (std::size_t i = 0; i < X.size(); ++i)
            solver.setup().boundaryConditions.addVelocity({static_cast<label>(i)}, Eigen::Vector2d(rate * X[i].x(), 0));
        solver.state().v = std::vector<Eigen::Vector2d>(X.size());
        for (std::size_t i = 0; i < X.size(); ++i) solver.state().v[i] = Eigen::Vector2d(rate * X[i].x(), 0);
    };
    auto breaking = makeSolver(cloud);
    prescribe(*breaking);
    breaking->setup().failure = MaterialFailure<2>(breaking->model(), criticalStretch(0.0105), true);
    breaking->initialiseAccelerations(Eigen::Vector2d::Zero());
    for (int k = 0; k < 30; ++k) breaking->step(dt, 0.0, Eigen::Vector2d::Zero()); // stretch 0.015 along x at the end
    const auto& intact = breaking->state().bonds.intact;
    std::vector<std::int64_t> broken;
    for (std::size_t b = 0; b < intact.size(); ++b)
        if (!intact[b]) broken.push_back(static_cast<std::int64_t>(b));
    ASSERT_GT(broken.size(), 0u);

    auto prebroken = makeSolver(cloud);
    prescribe(*prebroken);
    MaterialFailure<2> failure(prebroken->model(), nullptr, true);
    failure.breakBonds(broken, prebroken->state().x, prebroken->state().bonds, prebroken->model());
    prebroken->initialiseAccelerations(Eigen::Vector2d::Zero());
    for (int k = 0; k < 30; ++k) prebroken->step(dt, 0.0, Eigen::Vector2d::Zero());
    ASSERT_EQ(prebroken->state().bonds.intact, intact);
    double worst = 0, scale = 0;
    for (std::size_t b = 0; b < intact.size(); ++b) {
        if (!intact[b]) continue;
        const double a = breaking->state().bonds.stressTensor(b)(0, 0), c = prebroken->state().bonds.stressTensor(b)(0, 0);
        worst = std::max(worst, std::abs(a - c));
        scale = std::max(scale, std::abs(c));
    }
    std::cout << broken.size() / 2 << " bonds broken; largest difference in sigma_xx " << worst << " Pa of " << scale << " Pa\n";
    EXPECT_LT(worst, 1e-9 * scale); // the patch test holds to ~1e-12 relative; one step's increment is 1/30 of the stress

    // And both against the closed form: F_n = diag(1 + rate n dt, 1), no spin, so each step's
    // Hughes-Winget strain increment (eq. 39-41) is 2 (F_n+1 - F_n) / (F_n+1 + F_n) along x, and the
    // plane-strain elastic stress is sigma_xx = (lambda + 2 mu) sum, sigma_yy = lambda sum.
    const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
    double strain = 0;
    for (int k = 0; k < 30; ++k) {
        const double Fn = 1 + rate * k * dt, Fn1 = 1 + rate * (k + 1) * dt;
        strain += 2 * (Fn1 - Fn) / (Fn1 + Fn);
    }
    double worstClosedForm = 0;
    for (const auto* solver : {breaking.get(), prebroken.get()})
        for (std::size_t b = 0; b < intact.size(); ++b) {
            if (!intact[b]) continue;
            const Eigen::Matrix3d sigma = solver->state().bonds.stressTensor(b);
            worstClosedForm = std::max({worstClosedForm, std::abs(sigma(0, 0) - (lambda + 2 * mu) * strain),
                                        std::abs(sigma(1, 1) - lambda * strain)});
        }
    std::cout << "largest difference from the closed form " << worstClosedForm << " Pa of " << (lambda + 2 * mu) * strain << " Pa\n";
    EXPECT_LT(worstClosedForm, 1e-9 * (lambda + 2 * mu) * strain);
}

TEST(Failure, ThreeDimensionalBlockStretchedApartFallsFreely)
{
    // The 3D code path, configured as pdFoam does (MaterialFailure::read: E and nu from the
    // material, the horizon from the properties): an isotropic stretch just above the critical
    // stretch of eq. 17 breaks every bond and one just below none; every particle then fails
    // (K_xi singular) and accelerates at g to the bit.
    const double dx = 0.5;
    const auto cloud = test::squareLattice(5, 5, dx, 5);
    PeridynamicProperties p;
    p.horizon = 3 * dx;
    const Eigen::Vector3d g(0, 0, -9.81);
    ExplicitSolver<3> solver(cloud, p, std::make_unique<LinearElastic>(rho, E, nu), g);
    const double Gc = 50;
    const double s0 = std::sqrt(5 * Gc / (6 * E * p.horizon)); // nu = 1/4: Silling & Askari (2005)
    solver.setup().failure =
        MaterialFailure<3>::read(Dictionary::parse("bondFailure { type criticalStretch; energyReleaseRate 50; }"), p, solver.model());
    ASSERT_TRUE(solver.setup().failure);
    {
        // Just below s0 no bond breaks, so the dictionary's s0 is eq. 17's to within 1e-6.
        ExplicitSolver<3> below(cloud, p, std::make_unique<LinearElastic>(rho, E, nu), g);
        below.setup().failure = MaterialFailure<3>::read(Dictionary::parse("bondFailure { type criticalStretch; energyReleaseRate 50; }"), p,
                                                 below.model());
        for (auto& x : below.state().x) x *= 1 + s0 * (1 - 1e-6);
        below.initialiseAccelerations(g);
        below.step(1e-12, 0.0, g);
        EXPECT_EQ(brokenBonds(below.state().bonds), 0);
    }
    auto& s = solver.state();
    for (auto& x : s.x) x *= 1 + s0 * (1 + 1e-6); // just above s0: every bond breaks
    solver.initialiseAccelerations(g);
    solver.step(1e-3, 0.0, g);
    EXPECT_EQ(brokenBonds(s.bonds), static_cast<std::int64_t>(s.bonds.nBonds));
    for (double f : failedParticles(solver.model().families(), s.bonds)) EXPECT_EQ(f, 1.0);
    solver.step(1e-3, 0.0, g);
    for (const auto& a : s.a) ASSERT_EQ(a, g);
}

namespace {
// Bytes of the pair block of a particle with n bonds: W in both orders, K^-1, xi and alpha, rows of
// n padded to the 8 doubles of a vector (BondAssociatedModel's layout).
template <int Dim> std::size_t pairBlockBytes(int n)
{
    return static_cast<std::size_t>(2 * n + Dim * Dim + Dim + 1) * static_cast<std::size_t>((n + 7) / 8 * 8) * sizeof(double);
}

// Breaks the first bond of each of `particles` (and so its reverse: ten particles rebuilt for five
// bonds) in a solver with the pair blocks stored and in one whose pairStorageLimit leaves room for
// one more block, runs both, and checks the blocks beyond the limit were built on the fly with the
// same bits.
template <int Dim> void expectRebuiltBlocksBeyondTheLimitOnTheFly(const ParticleCloud& cloud, const std::vector<std::size_t>& particles)
{
    using Vec = Eigen::Matrix<double, Dim, 1>;
    Vec g = Vec::Zero();
    g[1] = -9.81;
    auto solverWith = [&](double limitMiB) {
        PeridynamicProperties p;
        p.horizon = 3 * cloud.dx;
        p.pairStorageLimit = limitMiB;
        return std::make_unique<ExplicitSolver<Dim>>(cloud, p, std::make_unique<LinearElastic>(rho, E, nu), g);
    };
    auto stored = solverWith(2048);
    const auto& families = stored->model().families();
    const std::size_t initialBytes = stored->model().pairBytes();
    std::vector<std::size_t> rebuilt;
    std::size_t rebuiltBytes = 0, largest = 0;
    for (const std::size_t A : particles)
        for (const std::size_t B : {A, static_cast<std::size_t>(families.neighbours[families.offsets[A]])}) {
            rebuilt.push_back(B);
            rebuiltBytes += pairBlockBytes<Dim>(families.familySize(B));
            largest = std::max(largest, pairBlockBytes<Dim>(families.familySize(B)));
        }
    const double limitMiB = static_cast<double>(initialBytes + largest + largest / 4) / double(1 << 20); // room for one more block, not two
    auto limited = solverWith(limitMiB);
    ASSERT_TRUE(limited->model().pairsPrecomputed());
    ASSERT_EQ(limited->model().pairBytes(), initialBytes);

    const double dt = 1e-3;
    for (auto* solver : {stored.get(), limited.get()}) {
        auto& model = solver->model();
        auto& s = solver->state();
        solver->initialiseAccelerations(g);
        MaterialFailure<Dim> failure(model, nullptr, true);
        std::vector<std::int64_t> bonds;
        for (const std::size_t A : particles) bonds.push_back(model.families().offsets[A]);
        failure.breakBonds(bonds, s.x, s.bonds, model);
        for (int n = 0; n < 30; ++n) solver->step(dt, 0.0, g);
    }
    const auto& withLimit = dynamic_cast<const BondAssociatedModel<Dim>&>(limited->model());
    EXPECT_EQ(dynamic_cast<const BondAssociatedModel<Dim>&>(stored->model()).nBlocksOnTheFly(), 0u);
    EXPECT_GE(stored->model().pairBytes(), initialBytes + rebuiltBytes); // all stored (the bytes held: at least their sum)
    EXPECT_EQ(withLimit.nBlocksOnTheFly(), rebuilt.size() - 1);          // one stored, the others on the fly
    EXPECT_LE(withLimit.pairBytes(), static_cast<std::size_t>(limitMiB * double(1 << 20)));
    for (std::size_t i = 0; i < stored->state().x.size(); ++i) {
        ASSERT_EQ(stored->state().x[i], limited->state().x[i]) << "particle " << i;
        ASSERT_EQ(stored->state().a[i], limited->state().a[i]) << "particle " << i;
    }
    EXPECT_EQ(stored->state().bonds.stress, limited->state().bonds.stress);
    // The breaks did change the motion (the check above compares something).
    auto intact = solverWith(2048);
    intact->initialiseAccelerations(g);
    for (int n = 0; n < 30; ++n) intact->step(dt, 0.0, g);
    EXPECT_NE(intact->state().a, stored->state().a);
}
} // namespace

TEST(Failure, RebuiltBlocksBeyondThePairStorageLimitAreBuiltOnTheFlyWithTheSameBits)
{
    // A particle that loses bonds gets a pair block of its own. With pairStorage auto, once the
    // blocks would pass pairStorageLimit, the next ones are built at every step instead of stored:
    // memory bounded, and the same arithmetic (the same bits) as with the blocks stored. 2D (the
    // chunks' flat stress update) and 3D (the per-particle update, the block after its buffers).
    expectRebuiltBlocksBeyondTheLimitOnTheFly<2>(test::squareLattice(30, 10, 0.5), {155, 160, 165, 170, 175});
    expectRebuiltBlocksBeyondTheLimitOnTheFly<3>(test::squareLattice(8, 8, 0.5, 8), {4 * 64 + 4 * 8 + 4, 4 * 64 + 3 * 8 + 4});
}

TEST(Failure, PairStorageLimitIsReadInMiBAndChecked)
{
    EXPECT_EQ(PeridynamicProperties::read(Dictionary::parse(""), 0.1).pairStorageLimit, 2048.0);
    EXPECT_EQ(PeridynamicProperties::read(Dictionary::parse("pairStorageLimit 64;"), 0.1).pairStorageLimit, 64.0);
    const std::string zero = test::peridynamicPropertiesError("m1 3;\npairStorageLimit 0;\n");
    EXPECT_NE(zero.find("constant/peridynamicProperties"), std::string::npos) << zero;
    EXPECT_NE(zero.find(":2"), std::string::npos) << zero; // the line of the key
    EXPECT_NE(zero.find("keyword 'pairStorageLimit'"), std::string::npos) << zero;
    EXPECT_NE(zero.find("must be in (0, 1099511627776) (MiB), not 0"), std::string::npos) << zero;
    EXPECT_NE(test::peridynamicPropertiesError("pairStorage precomputed;\npairStorageLimit 64;\n").find("pairStorage auto only"),
              std::string::npos);
}
