// The classic correspondence model (one F per particle, eq. 5-7; force state eq. 10 with the
// particle's P) and its zero-energy stabilisation:
//  - patch test: for an affine motion x = A X + b every F_A equals A (boundary particles too), the
//    interior force of the uniform stress vanishes, and the stabilisations add nothing (z = 0);
//  - the silling2017 force state is the gradient of its energy 1/2 G C sum omega V_B |Y - F xi|^2,
//    written out again here from its definition (finite differences);
//  - zero-energy modes: a random velocity perturbation of a block with fixed borders. Energy
//    conservation and the positive-definite stiffness of elasticity bound the displacement:
//    sum m |u|^2 <= 2 E0 / omega_1^2, with omega_1^2 >= (mu / rho) pi^2 (1/Lx^2 + 1/Ly^2) (the
//    Dirichlet bound of plane-strain elasticity, whose energy exceeds mu |grad u|^2). The
//    bond-associated and the stabilised classic models (silling2017, breitenfeld2014) stay below it
//    over 10^4 steps; the classic
//    model without stabilisation moves along its (near-)zero-energy modes beyond it within ~100
//    steps (the fixed borders leave no exactly zero mode, so the drift saturates instead of
//    growing without end). Printed: that measure over time and the size of the non-uniform part
//    1/2 C sum omega V |Y - F xi|^2 relative to E0 for each model.

#include "Lattice.hpp"
#include "PropertiesError.hpp"
#include "RestartSupport.hpp"

#include "TemporaryDirectory.hpp"

#include "constitutive/LinearElastic.hpp"
#include "core/Error.hpp"
#include "peridynamics/ClassicCorrespondenceModel.hpp"
#include "peridynamics/ExplicitSolver.hpp"
#include "peridynamics/InfluenceFunction.hpp"
#include "peridynamics/UniformBaseExcitation.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <random>

using namespace periSlide;

namespace {

constexpr double rho = 2500, E = 30e6, nu = 0.25;

PeridynamicProperties classicProps(double dx, const std::string& stabilisation, double G, const std::string& omega = "constant")
{
    PeridynamicProperties p;
    p.horizon = 3 * dx;
    p.formulation = "correspondence";
    p.stabilisation = stabilisation;
    p.stabilisationCoefficient = G;
    p.influenceFunction = omega;
    return p;
}

template <int Dim> Eigen::Matrix<double, Dim, Dim> affineMap()
{
    Eigen::Matrix<double, Dim, Dim> A;
    if constexpr (Dim == 2) A << 1.02, 0.013, -0.007, 0.985;
    else A << 1.02, 0.013, 0.004, -0.007, 0.985, 0.011, 0.003, -0.009, 1.008;
    return A;
}

template <int Dim> void classicPatchTest(const ParticleCloud& cloud, const std::string& omega)
{
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Mat = Eigen::Matrix<double, Dim, Dim>;
    LinearElastic material(rho, E, nu);
    ClassicCorrespondenceModel<Dim> plain(cloud, classicProps(cloud.dx, "none", 0, omega), material);
    ClassicCorrespondenceModel<Dim> stabilised(cloud, classicProps(cloud.dx, "silling2017", 1.0, omega), material);
    ClassicCorrespondenceModel<Dim> hourglass(cloud, classicProps(cloud.dx, "breitenfeld2014", 1.0, omega), material);
    const auto A = affineMap<Dim>();
    const Vec shift = Vec::Constant(0.37);
    std::vector<Vec> x(plain.nParticles());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = A * plain.referencePositions()[i] + shift;

    std::vector<Mat> F;
    plain.deformationGradients(x, F);
    double worstF = 0;
    for (const auto& Fi : F) worstF = std::max(worstF, (Fi - A).cwiseAbs().maxCoeff());
    // Round-off of sums of ~30-120 terms of size delta^2 (relative 1e-15 each).
    EXPECT_LT(worstF, 1e-12) << "F_A must reproduce an affine map exactly (eq. 5-7), boundary particles too";

    auto s1 = plain.initialState(), s2 = stabilised.initialState(), s3 = hourglass.initialState();
    std::vector<Vec> f1, f2, f3;
    plain.computeForces(x, s1, f1); // one step I -> A: a uniform stress
    stabilised.computeForces(x, s2, f2);
    hourglass.computeForces(x, s3, f3);
    // Force scale: the stress (E times the strain, 0.02) over the spacing.
    const double scale = E * 0.02 / cloud.dx;
    const double delta = 3 * cloud.dx;
    auto [lo, hi] = cloud.boundingBox();
    double worstInterior = 0, largestBoundary = 0, worstStabilisation = 0;
    int interiorCount = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const Vec X = plain.referencePositions()[i];
        bool interior = true;
        for (int d = 0; d < Dim; ++d) interior = interior && X[d] - lo[d] > 2 * delta && hi[d] - X[d] > 2 * delta;
        if (interior) {
            worstInterior = std::max(worstInterior, f1[i].norm() / scale);
            ++interiorCount;
        } else {
            largestBoundary = std::max(largestBoundary, f1[i].norm() / scale);
        }
        worstStabilisation = std::max({worstStabilisation, (f2[i] - f1[i]).norm() / scale, (f3[i] - f1[i]).norm() / scale});
    }
    if (interiorCount > 0) {
        // Two horizons inside, every K_B and the stress are those of the full lattice: the sum
        // of odd moments vanishes to round-off.
        EXPECT_LT(worstInterior, 1e-11) << "interior force of a uniform stress must vanish";
        EXPECT_GT(largestBoundary, 1e-3) << "the boundary carries the traction (else the test is empty)";
    }
    // z = Y - F xi = 0 for every bond of an affine motion: the penalty adds only round-off,
    // boundary particles included.
    EXPECT_LT(worstStabilisation, 1e-9) << "the silling2017 and breitenfeld2014 stabilisations must not act on an affine motion";
}

} // namespace

TEST(ClassicCorrespondence, PatchTest2D)
{
    for (const std::string omega : {"constant", "gaussian", "inverseDistance"}) {
        SCOPED_TRACE(omega);
        classicPatchTest<2>(test::squareLattice(16, 15, 0.1), omega);
    }
}

TEST(ClassicCorrespondence, PatchTest3D)
{
    classicPatchTest<3>(test::squareLattice(14, 14, 0.1, 14), "constant");
}

namespace {

/// The silling2017 penalty energy sum_A V_A 1/2 G C sum_B omega V_B |Y - F_A xi|^2 written out
/// from its definition (F_A = N_A K_A^-1; C = c / delta with the plane-strain bond-based
/// micromodulus c = 12 kappa / (pi delta^3), kappa = K + mu/3), independent of the model's code.
double penaltyEnergy(const ParticleCloud& cloud, const Families& fam, const std::vector<Eigen::Vector2d>& X,
                     const std::vector<Eigen::Vector2d>& x, const InfluenceFunction& omega, const ConstitutiveModel& m,
                     double delta, double G)
{
    using Vec = Eigen::Vector2d;
    using Mat = Eigen::Matrix2d;
    double e = 0;
    for (std::size_t A = 0; A < X.size(); ++A) {
        Mat K = Mat::Zero(), N = Mat::Zero();
        for (auto b = fam.offsets[A]; b < fam.offsets[A + 1]; ++b) {
            const auto B = fam.neighbours[b];
            const Vec xi = X[B] - X[A], Y = x[B] - x[A];
            const double w = omega(xi.norm()) * cloud.volumes[B];
            K += w * xi * xi.transpose();
            N += w * Y * xi.transpose();
        }
        const Mat F = N * K.inverse();
        const double C = 12 * (m.bulkModulus() + m.shearModulus() / 3) / (std::numbers::pi * std::pow(delta, 4));
        double sum = 0;
        for (auto b = fam.offsets[A]; b < fam.offsets[A + 1]; ++b) {
            const auto B = fam.neighbours[b];
            const Vec xi = X[B] - X[A];
            sum += omega(xi.norm()) * cloud.volumes[B] * (x[B] - x[A] - F * xi).squaredNorm();
        }
        e += cloud.volumes[A] * 0.5 * G * C * sum;
    }
    return e;
}

} // namespace

TEST(ClassicCorrespondence, Silling2017ForceIsTheGradientOfItsEnergy)
{
    // The penalty energy written out from its definition, with F_A and C_A = M Dim / tr K_A
    // computed here; the model's force (zero stress, so the stabilisation only) must be
    // -dE/dx_A / V_A. Central differences with h = 1e-6 dx: truncation ~ h^2, round-off ~
    // 1e-16 E / h; both far below the 1e-6 relative tolerance.
    using Vec = Eigen::Vector2d;
    const double dx = 0.1, G = 0.3, delta = 3 * dx;
    const auto cloud = test::squareLattice(9, 8, dx);
    LinearElastic material(rho, E, nu);
    ClassicCorrespondenceModel<2> model(cloud, classicProps(dx, "silling2017", G, "gaussian"), material);
    const auto& fam = model.families();
    const auto& X = model.referencePositions();
    const auto omega = InfluenceFunction::byName("gaussian", delta);
    auto energy = [&](const std::vector<Vec>& x) { return penaltyEnergy(cloud, fam, X, x, omega, material, delta, G); };
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Vec> x(X.size());
    for (std::size_t i = 0; i < X.size(); ++i) x[i] = X[i] + 0.01 * dx * Vec(u(rng), u(rng));
    EXPECT_NEAR(model.stabilisationEnergy(x), energy(x), 1e-10 * energy(x)) << "energyDensity of the registry model";
    auto state = model.initialState();
    std::vector<Vec> f;
    model.forcesFromStress(x, state, f); // zero stress: only the stabilisation acts
    const double h = 1e-6 * dx;
    double worst = 0, largest = 0;
    for (std::size_t A = 0; A < X.size(); A += 5)
        for (int d = 0; d < 2; ++d) {
            auto xp = x, xm = x;
            xp[A][d] += h;
            xm[A][d] -= h;
            const double grad = (energy(xp) - energy(xm)) / (2 * h);
            worst = std::max(worst, std::abs(f[A][d] * cloud.volumes[A] + grad));
            largest = std::max(largest, std::abs(grad));
        }
    ASSERT_GT(largest, 0);
    EXPECT_LT(worst, 1e-6 * largest) << "T_s = G C omega z must be minus the gradient of the penalty energy";
}

namespace {

struct ZeroEnergyRun {
    double bound = 0, peak = 0, final = 0, keRatio = 0;
    std::vector<double> history; // sum m |u|^2 / bound at checkpoints
    std::vector<double> penalty; // non-uniform part: the G = 1 penalty energy / E0 at checkpoints
};

} // namespace

TEST(ClassicCorrespondence, ZeroEnergyModes)
{
    using Vec = Eigen::Vector2d;
    const double dx = 0.1;
    const int n = 24, layers = 3, steps = 10000;
    const auto cloud = test::squareLattice(n, n, dx);
    std::vector<label> border, inner;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const int ix = static_cast<int>(cloud.positions[i].x() / dx), iy = static_cast<int>(cloud.positions[i].y() / dx);
        const bool edge = ix < layers || iy < layers || ix >= n - layers || iy >= n - layers;
        (edge ? border : inner).push_back(static_cast<label>(i));
    }
    PeridynamicProperties bondAssociated;
    bondAssociated.horizon = 3 * dx;
    const std::vector<std::pair<std::string, PeridynamicProperties>> models = {
        {"bond-associated", bondAssociated},
        {"classic, no stabilisation", classicProps(dx, "none", 0)},
        {"classic, silling2017 G = 0.1", classicProps(dx, "silling2017", 0.1)},
        {"classic, breitenfeld2014 G = 0.1", classicProps(dx, "breitenfeld2014", 0.1)}};
    std::vector<std::unique_ptr<ExplicitSolver<2>>> solvers;
    double dt = 1e300;
    for (const auto& [name, p] : models) {
        solvers.push_back(std::make_unique<ExplicitSolver<2>>(cloud, p, std::make_unique<LinearElastic>(rho, E, nu), Vec::Zero()));
        solvers.back()->setup().boundaryConditions.addFixed(border);
        dt = std::min(dt, 0.5 * solvers.back()->stableTimeStep());
    }
    // Lowest frequency bound: u = 0 on the innermost fixed rows, so the free region spans
    // L = (n - 2 layers + 1) dx between them.
    const double mu = E / (2 * (1 + nu)), L = (n - 2 * layers + 1) * dx;
    const double omega1Squared = mu / rho * std::numbers::pi * std::numbers::pi * 2 / (L * L);
    std::mt19937_64 rng(2017);
    std::uniform_real_distribution<double> uniform(-1, 1);
    std::vector<Vec> v0(cloud.size(), Vec::Zero());
    for (auto i : inner) v0[i] = 1e-4 * Vec(uniform(rng), uniform(rng)); // m/s: a small perturbation
    std::cout << "Zero-energy test: " << cloud.size() << " particles (" << inner.size() << " free), " << steps
              << " steps of " << dt << " s; bound sum m|u|^2 <= 2 E0 / omega_1^2, omega_1 >= "
              << std::sqrt(omega1Squared) << " rad/s\n";
    std::vector<ZeroEnergyRun> runs;
    const auto families = buildFamilies(cloud.positions, 2, 3 * dx);
    const auto constant = InfluenceFunction::byName("constant", 3 * dx);
    const LinearElastic meterMaterial(rho, E, nu);
    for (std::size_t m = 0; m < solvers.size(); ++m) {
        auto& s = *solvers[m];
        s.state().v = v0;
        s.initialiseAccelerations(Vec::Zero());
        ZeroEnergyRun r;
        const double E0 = s.kineticEnergy();
        r.bound = 2 * E0 / omega1Squared;
        auto displacementNorm = [&] {
            double d = 0;
            for (std::size_t i = 0; i < cloud.size(); ++i)
                d += s.mass(i) * (s.state().x[i] - s.model().referencePositions()[i]).squaredNorm();
            return d;
        };
        for (int k = 1; k <= steps; ++k) {
            s.step(dt, 0, Vec::Zero());
            const double d = displacementNorm();
            r.peak = std::max(r.peak, d);
            if (k % 2000 == 0 || k == 100 || k == 1000) {
                r.history.push_back(d / r.bound);
                r.penalty.push_back(penaltyEnergy(cloud, families, s.model().referencePositions(), s.state().x, constant, meterMaterial, 3 * dx, 1.0) / E0);
            }
        }
        r.final = displacementNorm();
        r.keRatio = s.kineticEnergy() / E0;
        std::cout << "  " << std::left << std::setw(34) << models[m].first << std::right << std::setprecision(3)
                  << "\n      sum m|u|^2 / bound at steps 100 1000 2000 4000 ... 10000:";
        for (double h : r.history) std::cout << " " << h;
        std::cout << "  (peak " << r.peak / r.bound << ")\n      non-uniform part 1/2 C sum omega V |Y - F xi|^2 / E0:     ";
        for (double h : r.penalty) std::cout << " " << h;
        std::cout << "\n      final kinetic / initial kinetic energy " << r.keRatio << "\n";
        runs.push_back(r);
    }
    // The bounded models: below the energy bound at every step (it is reached only with all the
    // energy in the lowest mode at rest; the discrete omega_1 is above the mu-only continuum
    // bound, so no slack is needed).
    EXPECT_LT(runs[0].peak, runs[0].bound) << "the bond-associated model must stay bounded";
    EXPECT_LT(runs[2].peak, runs[2].bound) << "the silling2017-stabilised classic model must stay bounded";
    EXPECT_LT(runs[3].peak, runs[3].bound) << "the breitenfeld2014-stabilised classic model must stay bounded";
    // The stabilised model's own penalty energy (G = 0.1 times the measure) is part of its
    // conserved energy E0 (the 5 % allow for the hypoelastic update's drift; see the energy test).
    for (double p : runs[2].penalty) EXPECT_LT(0.1 * p, 1.05) << "penalty energy of the stabilised model above E0";
    // Without stabilisation the classic model moves along its (near-)zero-energy modes beyond
    // what any positive-definite elastic stiffness allows: the test does see them.
    EXPECT_GT(runs[1].peak, runs[1].bound) << "the classic model without stabilisation shows its zero-energy modes";
}

namespace {

std::unique_ptr<ExplicitSolver<2>> shakenClassicBlock(const ParticleCloud& cloud)
{
    auto solver = std::make_unique<ExplicitSolver<2>>(cloud, classicProps(cloud.dx, "silling2017", 0.1),
                                                      std::make_unique<LinearElastic>(rho, E, nu), Eigen::Vector2d(0, -9.81));
    std::vector<label> base;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if (cloud.positions[i].y() < cloud.dx) base.push_back(static_cast<label>(i));
    solver->setup().boundaryConditions.addFixed(base);
    solver->setup().baseExcitation =
        std::make_unique<UniformBaseExcitation<2>>(TimeSeriesTable({0, 0.05, 0.1, 0.2}, {0, 3, -2, 0}));
    return solver;
}


} // namespace

TEST(ClassicCorrespondence, RestartAndThreadCountGiveTheSameBits)
{
    // The classic model through the same solver: 0 -> T at once, and 0 -> T/2 then resumed from
    // restart/, give the same bits; so do 1 and 2 threads (1200 particles: above the threshold).
    test::TemporaryDirectory dir;
    dir.write("system/controlDict", "writeFormat ascii;\nwritePrecision 6;\ntimePrecision 10;\n");
    const Case c(dir.path());
    const auto cloud = test::squareLattice(60, 20, 0.5);
    const double dt = 2e-3;
    std::ostringstream log;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(2);
    auto straight = shakenClassicBlock(cloud);
    straight->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    straight->run(test::geostaticThenShaking(120 * dt), dt, nullptr, log);
    auto first = shakenClassicBlock(cloud);
    first->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    first->run(test::geostaticThenShaking(80 * dt), dt, &c, log);
    auto resumed = shakenClassicBlock(cloud);
    resumed->readRestart(c.timePath(timeName(80 * dt, 10)) / "restart");
    resumed->run(test::geostaticThenShaking(120 * dt), dt, nullptr, log);
    test::expectSameBits(straight->state(), resumed->state());
    omp_set_num_threads(1);
    auto one = shakenClassicBlock(cloud);
    one->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    one->run(test::geostaticThenShaking(120 * dt), dt, nullptr, log);
    omp_set_num_threads(saved);
    test::expectSameBits(straight->state(), one->state());
    // The motion is not trivial: gravity and shaking moved the block.
    double largest = 0;
    for (const auto& v : straight->state().v) largest = std::max(largest, v.norm());
    EXPECT_GT(largest, 1e-4);
}

TEST(ClassicCorrespondence, PeridynamicPropertiesSelectTheModelAndItsStabilisation)
{
    const auto p = PeridynamicProperties::read(
        Dictionary::parse("formulation correspondence;\nstabilisation { type silling2017; coefficient 0.25; }\n", "pd"), 0.1);
    EXPECT_EQ(p.formulation, "correspondence");
    EXPECT_EQ(p.stabilisation, "silling2017");
    EXPECT_EQ(p.stabilisationCoefficient, 0.25);
    const auto none = PeridynamicProperties::read(Dictionary::parse("formulation correspondence;\nstabilisation { type none; }\n"), 0.1);
    EXPECT_EQ(none.stabilisation, "none");
    // The default stays the bond-associated model.
    EXPECT_EQ(PeridynamicProperties::read(Dictionary::parse(""), 0.1).formulation, "bondAssociated");
    const auto message = [](const std::string& text) { return test::peridynamicPropertiesError(text); };
    EXPECT_NE(message("formulation correspondence;\n").find("needs a zero-energy-mode stabilisation"), std::string::npos);
    EXPECT_NE(message("formulation correspondence;\nstabilisation { type hourglass; }\n").find("silling2017"), std::string::npos);
    EXPECT_NE(message("stabilisation { type none; }\n").find("correspondence only"), std::string::npos);
    EXPECT_NE(message("formulation correspondence;\nstabilisation { type silling2017; }\n").find("coefficient"), std::string::npos);
    // The solver takes the model from the properties.
    const auto cloud = test::squareLattice(8, 8, 0.1);
    ExplicitSolver<2> solver(cloud, p, std::make_unique<LinearElastic>(rho, E, nu), Eigen::Vector2d::Zero());
    EXPECT_NE(dynamic_cast<ClassicCorrespondenceModel<2>*>(&solver.model()), nullptr);
}
