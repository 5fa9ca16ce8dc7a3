// The fast bond-associated kernel (BondAssociatedModel: pair products in vector lanes, the 2D
// stress update in batches of lanes, the Drucker-Prager batch return) against the plain per-bond
// reference (ReferenceBondAssociatedModel, eq. 12-15, 10 and 2 written out in peridynamics/reference/),
// an independent implementation of the same equations: the same bond stresses, internal variables,
// deformation gradients and force densities to round-off, on a random non-affine motion with
// yielding soil and broken bonds, in 2D and 3D, for both force states; and a whole solver run with
// `implementation reference` gives the displacements of the default one to round-off.
//
// Tolerances. The two compute the same sums in other orders (the fast one over lanes of 8 bonds,
// the reference bond by bond with Eigen) and with equivalent but different formulas (sigma cof F
// against J sigma F^-T, the closed-form cone return of the batch against the scalar Newton return
// that stops at 8 eps): each result differs by some ulps, about 1e-15 of its size, per step. Over
// the steps here that grows (the stress of a step starts from the last), so 1e-10 of the largest
// value is asked: five orders of magnitude above round-off, and as many below what any real slip
// of an equation would give (a missing weight, a transposed K_xi^-1, a wrong volume: 1e-3 or more,
// checked by the last test, which perturbs m1 by 1e-6).

#include "Lattice.hpp"
#include "PropertiesError.hpp"
#include "StateComparison.hpp"

#include "constitutive/DruckerPrager.hpp"
#include "constitutive/VonMises.hpp"
#include "peridynamics/BondAssociatedModel.hpp"
#include "peridynamics/ExplicitSolver.hpp"
#include "peridynamics/reference/ReferenceBondAssociatedModel.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace periSlide;

namespace {

// Drucker-Prager soil with a low cohesion, so that the motion below makes bonds yield.
std::unique_ptr<ConstitutiveModel> weakSoil()
{
    return std::make_unique<DruckerPrager>(Dictionary::parse(
        "model druckerPrager; rho 2000; E 20e6; nu 0.3; cohesion 500; frictionAngle 20; dilationAngle 5; beta -1;"));
}

template <int Dim> ParticleCloud lattice()
{
    return Dim == 2 ? test::squareLattice(12, 10, 0.5) : test::squareLattice(5, 5, 0.5, 5);
}

// x = R (X + shear) + a random perturbation of each particle: large rotation, non-affine.
template <int Dim>
std::vector<Eigen::Matrix<double, Dim, 1>> motion(const std::vector<Eigen::Matrix<double, Dim, 1>>& X, int step, std::uint64_t& seed)
{
    using Vec = Eigen::Matrix<double, Dim, 1>;
    Eigen::Matrix<double, Dim, Dim> R;
    if constexpr (Dim == 2) R = Eigen::Rotation2Dd(0.03 * step).toRotationMatrix();
    else R = Eigen::AngleAxisd(0.03 * step, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    std::vector<Vec> x(X.size());
    for (std::size_t i = 0; i < X.size(); ++i) {
        Vec r;
        for (int d = 0; d < Dim; ++d) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            r[d] = static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5;
        }
        Vec shear = Vec::Zero();
        shear[0] = 0.004 * step * X[i][1];
        x[i] = R * (X[i] + shear) + 2e-3 * r;
    }
    return x;
}

double largest(const std::vector<double>& v)
{
    double m = 0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
}

struct Differences {
    double stress = 0, F = 0, force = 0, internal = 0; // the largest differences
    double stressScale = 0, forceScale = 0, plastic = 0;
};

// The fast model against the reference over ten steps of the motion; the reference's m1 offset by
// m1Offset (zero: the same model).
// Which bonds are broken before the motion: every 7th and its reverse, or every second bond of the
// first particle with a whole family and their reverses (the interior's shared reference data belong
// to it: the others that share them must keep them).
enum class Broken { every7th, oneSharedOwner };

template <int Dim>
Differences compareWithReference(PeridynamicProperties::ForceState forceState, double m1Offset = 0,
                                 std::unique_ptr<ConstitutiveModel> soil = weakSoil(), Broken broken = Broken::every7th)
{
    using Vec = Eigen::Matrix<double, Dim, 1>;
    // (In 3D the small lattice has no whole family, so none to share: 8 a side has 2 x 2 x 2.)
    const auto cloud = Dim == 3 && broken == Broken::oneSharedOwner ? test::squareLattice(8, 8, 0.5, 8) : lattice<Dim>();
    PeridynamicProperties p;
    p.horizon = 3 * cloud.dx;
    p.forceState = forceState;
    BondAssociatedModel<Dim> fast(cloud, p, *soil);
    PeridynamicProperties pr = p;
    pr.m1 += m1Offset;
    ReferenceBondAssociatedModel<Dim> reference(cloud, pr, *soil);
    auto sf = fast.initialState(), sr = reference.initialState();
    // Every 7th bond and its reverse broken, so that the fast kernel's batches mix broken and
    // intact lanes (or one particle's, above); the particles that lost bonds rebuilt without them.
    const auto& fam = fast.families();
    if (broken == Broken::every7th) {
        for (std::size_t b = 0; b < sf.nBonds; b += 7) sf.intact[b] = sf.intact[fam.reverse[b]] = 0;
    } else {
        std::size_t A = 0, whole = 0;
        while (fam.familySize(A) < fam.maxFamilySize()) ++A;
        for (std::size_t B = 0; B < cloud.size(); ++B) whole += fam.familySize(B) == fam.maxFamilySize();
        EXPECT_GT(whole, 1u); // A has sharers
        for (std::int64_t b = fam.offsets[A]; b < fam.offsets[A + 1]; b += 2) sf.intact[b] = sf.intact[fam.reverse[b]] = 0;
    }
    sr.intact = sf.intact;
    std::size_t rebuilt = 0;
    for (std::size_t A = 0; A < cloud.size(); ++A) {
        if (std::all_of(sf.intact.begin() + fam.offsets[A], sf.intact.begin() + fam.offsets[A + 1], [](auto f) { return f != 0; }))
            continue;
        ++rebuilt;
        EXPECT_TRUE(fast.rebuildReference(A, sf.intact));
        EXPECT_TRUE(reference.rebuildReference(A, sr.intact));
    }
    if (broken == Broken::oneSharedOwner) {
        EXPECT_LT(rebuilt, cloud.size() / 2); // most keep the shared data
    }
    std::uint64_t seed = 7;
    double worstStress = 0, worstF = 0, worstForce = 0, worstQ = 0, stressScale = 0, forceScale = 0;
    for (int step = 1; step <= 10; ++step) {
        const auto x = motion<Dim>(fast.referencePositions(), step, seed);
        fast.updateBonds(x, sf);
        reference.updateBonds(x, sr);
        EXPECT_TRUE(fast.invertedParticles().empty());
        EXPECT_TRUE(reference.invertedParticles().empty());
        stressScale = largest(sr.stress);
        for (std::size_t A = 0; A < cloud.size(); ++A) {
            const Vec ff = fast.forceDensity(A), fr = reference.forceDensity(A);
            forceScale = std::max(forceScale, fr.cwiseAbs().maxCoeff());
            worstForce = std::max(worstForce, (ff - fr).cwiseAbs().maxCoeff());
        }
        for (std::size_t b = 0; b < sf.nBonds; ++b) {
            if (!sf.intact[b]) continue;
            for (int c = 0; c < 6; ++c)
                worstStress = std::max(worstStress, std::abs(sf.stress[c * sf.stride + b] - sr.stress[c * sr.stride + b]));
            worstF = std::max(worstF, (sf.deformationGradient(b) - sr.deformationGradient(b)).cwiseAbs().maxCoeff());
        }
    }
    worstQ = test::largestRelativeInternalDifference(sf, sr);
    double plastic = 0;
    const auto names = soil->internalVariableNames();
    const int epsBar = static_cast<int>(std::find(names.begin(), names.end(), "equivalentPlasticStrain") - names.begin());
    for (std::size_t b = 0; b < sr.nBonds; ++b) plastic = std::max(plastic, sr.internalVariable(b, epsBar));
    std::cout << Dim << "D: stress " << worstStress << " of " << stressScale << " Pa, F " << worstF << ", force density "
              << worstForce << " of " << forceScale << " N/m^3, internal variables " << worstQ << ", plastic strain up to "
              << plastic << "\n";
    // A broken bond carries nothing: its stress is still the initial zero in both.
    for (std::size_t b = 0; b < sf.nBonds; ++b) {
        if (sf.intact[b]) continue;
        for (int c = 0; c < 6; ++c) EXPECT_EQ(sr.stress[c * sr.stride + b], 0.0);
    }
    return {worstStress, worstF, worstForce, worstQ, stressScale, forceScale, plastic};
}

void expectRoundOff(const Differences& d)
{
    EXPECT_GT(d.stressScale, 1e4); // the motion loads the bonds
    EXPECT_GT(d.plastic, 1e-4);    // and they yield: the plastic returns are compared
    EXPECT_LT(d.stress, 1e-10 * d.stressScale);
    EXPECT_LT(d.F, 1e-12); // F ~ 1
    EXPECT_LT(d.force, 1e-10 * d.forceScale);
    EXPECT_LT(d.internal, 1e-10);
}

} // namespace

using FS = PeridynamicProperties::ForceState;
TEST(ReferenceImplementation, FastKernelAgreesIn2DVariational) { expectRoundOff(compareWithReference<2>(FS::variational)); }
TEST(ReferenceImplementation, FastKernelAgreesIn2DBondStress) { expectRoundOff(compareWithReference<2>(FS::bondStress)); }
TEST(ReferenceImplementation, FastKernelAgreesIn3DVariational) { expectRoundOff(compareWithReference<3>(FS::variational)); }
TEST(ReferenceImplementation, FastKernelAgreesIn3DBondStress) { expectRoundOff(compareWithReference<3>(FS::bondStress)); }

TEST(ReferenceImplementation, ParticlesSharingReferenceDataKeepThemWhenTheirOwnerLosesBonds)
{
    for (const FS fs : {FS::variational, FS::bondStress}) {
        expectRoundOff(compareWithReference<2>(fs, 0, weakSoil(), Broken::oneSharedOwner));
        expectRoundOff(compareWithReference<3>(fs, 0, weakSoil(), Broken::oneSharedOwner));
    }
}

TEST(ReferenceImplementation, MaterialWithOnlyAScalarUpdateRunsInTheFastKernel)
{
    // Von Mises has no batch of its own: the fast 2D kernel calls ConstitutiveModel's default
    // (its scalar update lane by lane) and agrees with the reference; bonds yield.
    expectRoundOff(compareWithReference<2>(FS::variational, 0, std::make_unique<VonMises>(2000, 20e6, 0.3, 20e3)));
}

TEST(ReferenceImplementation, TheComparisonSeesASmallSlipOfAnEquation)
{
    // m1 of eq. 12 off by 1e-6 in the reference alone: the tolerances above must not pass it.
    for (const FS fs : {FS::variational, FS::bondStress}) {
        const Differences d = compareWithReference<2>(fs, 1e-6);
        EXPECT_GT(d.force, 1e-8 * d.forceScale);
    }
}

TEST(ReferenceImplementation, WholeRunGivesTheSameDisplacements)
{
    // A block on a fixed base, sheared by an initial velocity profile under gravity, of
    // Drucker-Prager soil that yields, with bond failure (critical stretch) and particle failure:
    // pdFoam's time loop with `implementation reference` and with the default fast one, 200 steps.
    // (A collapsing run, with the weak soil of the tests above, is not compared: unstable flow
    // amplifies any difference, round-off included.)
    const double dx = 0.5;
    const auto cloud = test::squareLattice(16, 8, dx);
    const Eigen::Vector2d g(0, -9.81);
    std::vector<Eigen::Vector2d> displacement[2];
    std::size_t broken[2] = {0, 0};
    double dt = 0;
    for (const int which : {0, 1}) {
        PeridynamicProperties p;
        p.horizon = 3 * dx;
        if (which == 1) {
            p.implementation = PeridynamicProperties::Implementation::reference;
            ASSERT_TRUE(PeridynamicProperties::read(Dictionary::parse("implementation reference;"), dx).implementation ==
                        PeridynamicProperties::Implementation::reference);
        }
        ExplicitSolver<2> solver(cloud, p, std::make_unique<DruckerPrager>(Dictionary::parse(
            "model druckerPrager; rho 2000; E 20e6; nu 0.3; cohesion 5e3; frictionAngle 20; dilationAngle 5; beta -1;")),
                                 g);
        const auto d = Dictionary::parse("type criticalStretch; criticalStretch 0.01;");
        solver.setup().failure = MaterialFailure<2>(solver.model(), BondFailureRegistry::create("criticalStretch", d.where(), "criterion", d,
                                                                                        BondFailureContext{}),
                                            true);
        std::vector<label> base;
        for (std::size_t i = 0; i < cloud.size(); ++i)
            if (cloud.positions[i].y() < dx) base.push_back(static_cast<label>(i));
        solver.setup().boundaryConditions.addFixed(base);
        auto& s = solver.state();
        for (std::size_t i = 0; i < cloud.size(); ++i) s.v[i].x() = 0.3 * std::pow(cloud.positions[i].y() / (8 * dx), 2);
        solver.initialiseAccelerations(g);
        // One time step for both (the fast run's estimate): the estimate is a power iteration, which
        // itself converges to 1e-8 or so only.
        if (which == 0) dt = 0.5 * solver.stableTimeStep();
        for (int n = 0; n < 200; ++n) solver.step(dt, 0.0, g);
        for (std::size_t i = 0; i < cloud.size(); ++i) displacement[which].push_back(s.x[i] - solver.model().referencePositions()[i]);
        for (const auto f : s.bonds.intact) broken[which] += !f;
    }
    double scale = 0, worst = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        scale = std::max(scale, displacement[1][i].norm());
        worst = std::max(worst, (displacement[0][i] - displacement[1][i]).norm());
    }
    std::cout << "largest displacement " << scale << " m, difference " << worst << " m; broken bonds " << broken[0] << ", "
              << broken[1] << "\n";
    EXPECT_GT(scale, 1e-2);
    EXPECT_GT(broken[1], 100u);
    EXPECT_EQ(broken[0], broken[1]);
    EXPECT_LT(worst, 1e-10 * scale);
}

namespace {
// The stable time step of the fast model, whose estimate takes the linearised elastic force
// without a bond state (BondAssociatedModel::linearisedForces), and of the reference, which steps a
// bond state of its own through its stress update: the same to the power iteration's convergence.
template <int Dim> void expectTheSameStableTimeStep(FS forceState, const std::string& soil)
{
    const auto cloud = lattice<Dim>();
    double dt[2] = {0, 0};
    for (const int which : {0, 1}) {
        PeridynamicProperties p;
        p.horizon = 3 * cloud.dx;
        p.forceState = forceState;
        if (which == 1) p.implementation = PeridynamicProperties::Implementation::reference;
        Eigen::Matrix<double, Dim, 1> g = Eigen::Matrix<double, Dim, 1>::Zero();
        g[1] = -9.81;
        ExplicitSolver<Dim> solver(cloud, p, std::make_unique<DruckerPrager>(Dictionary::parse(soil)), g);
        dt[which] = solver.stableTimeStep();
    }
    std::cout << Dim << "D: stable time step " << dt[0] << " s (linearised force), " << dt[1] << " s (stepped bond state)\n";
    // Above the CFL bound dx / c_p of the soil below (E 20 MPa, nu 0.3, rho 2000: c_p = 116 m/s,
    // 4.3 ms at dx 0.5 m), as the nonlocal model's bound is with delta = 3 dx, within a few times it.
    const double cfl = cloud.dx / std::sqrt(20e6 * 0.7 / (1.3 * 0.4) / 2000);
    EXPECT_GT(dt[0], cfl);
    EXPECT_LT(dt[0], 4 * cfl);
    EXPECT_NEAR(dt[0], dt[1], 1e-6 * dt[1]);
}
const std::string cohesiveSoil = "model druckerPrager; rho 2000; E 20e6; nu 0.3; cohesion 5e3; frictionAngle 20; dilationAngle 5; beta -1;";
} // namespace

TEST(ReferenceImplementation, StableTimeStepFromTheLinearisedForceIsTheSteppedOne)
{
    expectTheSameStableTimeStep<2>(FS::variational, cohesiveSoil);
    expectTheSameStableTimeStep<2>(FS::bondStress, cohesiveSoil);
    expectTheSameStableTimeStep<3>(FS::variational, cohesiveSoil);
    expectTheSameStableTimeStep<3>(FS::bondStress, cohesiveSoil);
}

TEST(ReferenceImplementation, ImplementationKeyIsCheckedWhereItApplies)
{
    using test::peridynamicPropertiesError;
    EXPECT_EQ(peridynamicPropertiesError("implementation reference;"), "");
    EXPECT_EQ(peridynamicPropertiesError("implementation fast; pairStorage precomputed;"), "");
    EXPECT_NE(peridynamicPropertiesError("implementation slow;").find("implementation"), std::string::npos);
    const std::string storage = peridynamicPropertiesError("implementation reference; pairStorage precomputed;");
    EXPECT_NE(storage.find("constant/peridynamicProperties:1"), std::string::npos) << storage;
    EXPECT_NE(storage.find("implementation fast only"), std::string::npos) << storage;
    const std::string classic = peridynamicPropertiesError(
        "formulation correspondence; stabilisation { type silling2017; coefficient 0.1; } implementation reference;");
    EXPECT_NE(classic.find("bondAssociated only"), std::string::npos) << classic;
}
