// Single-step checks of the Drucker-Prager return mapping (eq. 18-36) against closed forms:
// sign convention, Hooke's law below yield, the returned stress on the yield surface with the plastic
// strain along dg/dsigma, the exact return of linear cohesion hardening (eq. 34), the apex return,
// objectivity under a superposed rotation, and the dictionary interface.

#include "Support.hpp"

#include "constitutive/HughesWinget.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <random>

using namespace periSlide;
using namespace periSlide::test;

namespace {

Eigen::Matrix3d randomRotation(std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::Vector3d axis(u(rng), u(rng), u(rng));
    return Eigen::AngleAxisd(3.0 * u(rng), axis.normalized()).toRotationMatrix();
}

} // namespace

TEST(DruckerPrager, SignConventionTensionPositiveAndCompressionStrengthens)
{
    const DruckerPrager model(soilParameters(5e3, 30, 0, -1));
    auto q = freshState(model);

    // A compressive strain (negative) gives compressive (negative) stress and p = tr(sigma)/3 < 0.
    Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d de = Eigen::Matrix3d::Zero();
    de(1, 1) = -1e-6;
    model.integrate(de, stress, q.data());
    const double M = 30e6 * 0.75 / (1.25 * 0.5); // constrained modulus E(1-nu)/((1+nu)(1-2nu))
    EXPECT_NEAR(stress(1, 1), M * -1e-6, 1e-9 * M * 1e-6);
    EXPECT_LT(stress.trace() / 3.0, 0.0);

    // The same deviator (twice the cohesive strength A c) is admissible under 100 kPa of mean
    // compression and not under 100 kPa of mean tension.
    const double A = DruckerPrager::coefficientA(30 * degree, -1);
    Eigen::Matrix3d s = Eigen::Vector3d(1, -1, 0).normalized().asDiagonal();
    s *= 2.0 * A * 5e3;
    const Eigen::Matrix3d compressed = s - 1e5 * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d stretched = s + 1e5 * Eigen::Matrix3d::Identity();
    EXPECT_LT(model.yieldFunction(compressed, q.data()), 0.0);
    EXPECT_GT(model.yieldFunction(stretched, q.data()), 0.0);
    // ... and the same holds for the textbook sqrt(J2) form of de Souza Neto et al. (sign of p there:
    // tension positive too), whose value is ||s||/sqrt2 scaled: f_model = sqrt2 f_textbook.
    EXPECT_NEAR(model.yieldFunction(compressed, q.data()), std::sqrt(2.0) * textbookYield(compressed, 5e3, 30, -1), 1e-9);
    EXPECT_NEAR(model.yieldFunction(stretched, q.data()), std::sqrt(2.0) * textbookYield(stretched, 5e3, 30, -1), 1e-9);

    // A zero strain increment leaves the admissible compressed state alone.
    Eigen::Matrix3d sigma = compressed;
    model.integrate(Eigen::Matrix3d::Zero(), sigma, q.data());
    EXPECT_EQ(sigma, compressed);
}

TEST(DruckerPrager, ElasticBelowYieldIsHookesLaw)
{
    const DruckerPrager model(soilParameters(5e3, 30, 10, 0));
    const auto C = hookeStiffness(30e6, 0.25);
    std::mt19937 rng(7);
    for (int k = 0; k < 50; ++k) {
        auto q = freshState(model);
        const Eigen::Matrix3d start = -2e5 * Eigen::Matrix3d::Identity() + randomSymmetric(rng, 1e4);
        Eigen::Matrix3d de = randomSymmetric(rng, 1e-5);
        if (k % 2 == 0) de(2, 2) = de(0, 2) = de(2, 0) = de(1, 2) = de(2, 1) = 0; // plane strain: sigma_zz still changes
        Eigen::Matrix3d stress = start;
        model.integrate(de, stress, q.data());
        const Eigen::Matrix3d expected = start + fromVoigtStress(C * toVoigtStrain(de));
        ASSERT_LT(model.yieldFunction(stress, q.data()), 0.0) << "the test state must stay elastic";
        // Tolerance: round-off of a 6x6 inverse on stresses of 2e5 Pa.
        EXPECT_LT((stress - expected).cwiseAbs().maxCoeff(), 1e-9 * 2e5);
        EXPECT_EQ(q[DruckerPrager::equivalentPlasticStrain], 0.0);
        if (k % 2 == 0) {
            EXPECT_NE(stress(2, 2), start(2, 2)) << "plane strain keeps and updates sigma_zz";
        }
    }
}

// Random trial states (cone returns and apex returns), with c, phi and psi all hardening or softening
// (the Newton branch): after the step f = 0 at the hardened strength, the plastic strain
// d eps^p = d eps - S : d sigma equals dgamma (n + B(psi)/3 I) with dgamma = sqrt(3/2) d epsBar,
// and c, phi, psi follow the hardening law of the brief at the new epsBar (psi clamped to psi <= phi).
// Apex returns: p = c cot(phi), and the plastic strain lies in the cone of normals of g at its apex:
// its volumetric part tr(d eps^p) >= B(psi) ||dev d eps^p||, with d epsBar = sqrt(2/3) ||dev d eps^p||.
TEST(DruckerPrager, ReturnLiesOnYieldSurfaceAndPlasticStrainFollowsThePotential)
{
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(0, 1);
    int coneReturns = 0, apexReturns = 0, elasticSteps = 0;
    for (int k = 0; k < 400; ++k) {
        auto par = soilParameters(2e4 * u(rng), 15 + 25 * u(rng), 0, -1 + 2 * u(rng));
        par.dilationAngle = par.frictionAngle * u(rng);
        par.Hc = (k % 3 == 0 ? 1 : -1) * 1e6 * u(rng);
        par.residualCohesion = par.Hc > 0 ? 3e4 : 1e3;
        par.Hphi = (k % 2 == 0 ? -200 : 100) * u(rng);
        par.residualFrictionAngle = par.Hphi > 0 ? 45 : 10;
        par.Hpsi = -300 * u(rng);
        par.residualDilationAngle = 0;
        const DruckerPrager model(par);
        auto q = freshState(model);
        q[DruckerPrager::equivalentPlasticStrain] = 0.01 * u(rng); // a bond that has yielded before
        const auto s0 = model.strengthAt(q.data(), q[DruckerPrager::equivalentPlasticStrain]);
        q[DruckerPrager::cohesion] = s0[0];
        q[DruckerPrager::frictionAngle] = s0[1];
        q[DruckerPrager::dilationAngle] = s0[2];

        const Eigen::Matrix3d start = -1e5 * u(rng) * Eigen::Matrix3d::Identity() + randomSymmetric(rng, 2e4);
        const Eigen::Matrix3d de = randomSymmetric(rng, 3e-3);
        if (model.yieldFunction(start, q.data()) > 0) continue; // start from an admissible state
        Eigen::Matrix3d stress = start;
        const auto qOld = q;
        model.integrate(de, stress, q.data());

        const double dEpsBar = q[DruckerPrager::equivalentPlasticStrain] - qOld[DruckerPrager::equivalentPlasticStrain];
        const Eigen::Matrix3d plastic = de - elasticStrain(par.E, par.nu, stress - start);
        const double epsBar = q[DruckerPrager::equivalentPlasticStrain];
        const double c = hardened(par.cohesion, par.Hc, par.residualCohesion, epsBar);
        const double phi = hardened(par.frictionAngle, par.Hphi, par.residualFrictionAngle, epsBar);
        const double psi = std::min(hardened(par.dilationAngle, par.Hpsi, par.residualDilationAngle, epsBar), phi);
        EXPECT_NEAR(q[DruckerPrager::cohesion], c, 1e-9 * (1 + c));
        EXPECT_NEAR(q[DruckerPrager::frictionAngle], phi, 1e-12 * phi + 1e-14);
        EXPECT_NEAR(q[DruckerPrager::dilationAngle], psi, 1e-12 * psi + 1e-14);
        // Scale of round-off: the trial stress magnitude (E * |de| ~ 1e5 Pa) times 1e-12.
        const double scale = (start + fromVoigtStress(hookeStiffness(par.E, par.nu) * toVoigtStrain(de))).norm();
        if (dEpsBar == 0 && plastic.norm() < 1e-12) {
            ++elasticSteps;
            EXPECT_LE(model.yieldFunction(stress, q.data()), 1e-12 * scale);
            continue;
        }
        const Eigen::Matrix3d s = deviator(stress);
        const double p = stress.trace() / 3.0;
        if (s.norm() < 1e-12 * scale) { // apex: p at the apex of the hardened cone, c cot(phi)
            ++apexReturns;
            EXPECT_NEAR(p, c / std::tan(phi * degree), 1e-12 * scale);
            // Tolerance: the plastic strain's round-off, as for the cone flow below.
            const double devNorm = deviator(plastic).norm(), strainTolerance = 1e-10 * plastic.norm() + 1e-12;
            EXPECT_NEAR(dEpsBar, std::sqrt(2.0 / 3.0) * devNorm, strainTolerance) << "epsBar counts the deviatoric part";
            EXPECT_GE(plastic.trace(), DruckerPrager::coefficientB(psi * degree, par.beta) * devNorm - strainTolerance)
                << "apex flow must lie in the cone of normals of g";
            continue;
        }
        ++coneReturns;
        EXPECT_NEAR(std::sqrt(2.0) * textbookYield(stress, c, phi, par.beta), 0.0, 1e-11 * scale)
            << "returned stress must lie on the yield surface";
        const double dgamma = std::sqrt(1.5) * dEpsBar;
        const Eigen::Matrix3d flow =
            dgamma * (s / s.norm() + DruckerPrager::coefficientB(psi * degree, par.beta) / 3.0 * Eigen::Matrix3d::Identity());
        // Tolerance: the plastic strain is a difference of strains of ~1e-3 computed through the
        // compliance (stress / E), so round-off is ~1e-16 * 1e5 Pa / 3e7 Pa ~ 1e-13 absolute.
        EXPECT_LT((plastic - flow).norm(), 1e-10 * plastic.norm() + 1e-12) << "flow must be along dg/dsigma";
        EXPECT_GT(dgamma, 0.0);
    }
    // The sample must exercise both branches, or the test checks nothing.
    EXPECT_GT(coneReturns, 100);
    EXPECT_GT(apexReturns, 5);
    std::cout << "cone returns " << coneReturns << ", apex returns " << apexReturns << ", elastic " << elasticSteps << "\n";
}

// Linear cohesion hardening/softening with phi, psi constant: the return has the closed form of
// eq. 34 with the brief's modulus per unit equivalent plastic strain:
//   dgamma = f_tr / (2 mu + K B(phi) B(psi) + sqrt(2/3) Hc A(phi)).
TEST(DruckerPrager, LinearCohesionHardeningReturnsExactlyInClosedForm)
{
    for (const double Hc : {2e6, -2e5, 0.0}) {
        auto par = soilParameters(2e4, 30, 10, -1);
        par.Hc = Hc;
        par.residualCohesion = Hc > 0 ? 1e9 : 0.0;
        const DruckerPrager model(par);
        auto q = freshState(model);
        const Eigen::Matrix3d start = -1e5 * Eigen::Matrix3d::Identity();
        Eigen::Matrix3d de = Eigen::Matrix3d::Zero();
        de(0, 1) = de(1, 0) = 1e-2;
        de(1, 1) = -1e-3;

        const double K = par.E / (3 * (1 - 2 * par.nu)), G = par.E / (2 * (1 + par.nu));
        const Eigen::Matrix3d trial = start + fromVoigtStress(hookeStiffness(par.E, par.nu) * toVoigtStrain(de));
        const double A = 2 * std::sqrt(6.0) * std::cos(30 * degree) / (3 - std::sin(30 * degree));
        const double B = 2 * std::sqrt(6.0) * std::sin(30 * degree) / (3 - std::sin(30 * degree));
        const double Bpsi = 2 * std::sqrt(6.0) * std::sin(10 * degree) / (3 - std::sin(10 * degree));
        const double fTrial = deviator(trial).norm() - (A * 2e4 - B * trial.trace() / 3);
        ASSERT_GT(fTrial, 0.0);
        const double dgamma = fTrial / (2 * G + K * B * Bpsi + std::sqrt(2.0 / 3.0) * Hc * A);

        Eigen::Matrix3d stress = start;
        model.integrate(de, stress, q.data());
        EXPECT_NEAR(q[DruckerPrager::equivalentPlasticStrain], std::sqrt(2.0 / 3.0) * dgamma, 1e-12 * dgamma);
        EXPECT_NEAR(q[DruckerPrager::cohesion], 2e4 + Hc * std::sqrt(2.0 / 3.0) * dgamma, 1e-9);
        const Eigen::Matrix3d expected = trial - dgamma * (2 * G * deviator(trial) / deviator(trial).norm() +
                                                           K * Bpsi * Eigen::Matrix3d::Identity()); // eq. 35
        EXPECT_LT((stress - expected).norm(), 1e-10 * trial.norm());
    }
}

TEST(DruckerPrager, CohesionlessSandUnderTensionReturnsToZeroStress)
{
    for (const double psi : {0.0, 10.0, 35.0}) {
        const DruckerPrager model(soilParameters(0.0, 35, psi, -1));
        std::mt19937 rng(3);
        for (int k = 0; k < 20; ++k) {
            auto q = freshState(model);
            Eigen::Matrix3d stress = -5e4 * Eigen::Matrix3d::Identity(); // at rest, compressed
            Eigen::Matrix3d de = 5e-3 * Eigen::Matrix3d::Identity() + randomSymmetric(rng, 5e-4);
            if (k % 2) de(2, 2) = de(0, 2) = de(2, 0) = de(1, 2) = de(2, 1) = 0; // plane-strain extension
            model.integrate(de, stress, q.data());
            EXPECT_EQ(stress.norm(), 0.0) << "c = 0: the apex is the stress-free state, exactly";
            EXPECT_GT(q[DruckerPrager::equivalentPlasticStrain], 0.0);
            // and the sand picks up load again when compressed: elastic from zero.
            Eigen::Matrix3d squeeze = -1e-6 * Eigen::Matrix3d::Identity();
            model.integrate(squeeze, stress, q.data());
            EXPECT_NEAR(stress(0, 0), -1e-6 * 3 * model.bulkModulus(), 1e-9);
        }
    }
    // With cohesion the apex is the Mohr-Coulomb apex p = c cot(phi), for any beta.
    for (const double beta : {-1.0, 0.3, 1.0}) {
        const DruckerPrager model(soilParameters(1e4, 25, 5, beta));
        auto q = freshState(model);
        Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();
        model.integrate(1e-2 * Eigen::Matrix3d::Identity(), stress, q.data());
        const double apex = 1e4 / std::tan(25 * degree);
        EXPECT_LT((stress - apex * Eigen::Matrix3d::Identity()).norm(), 1e-12 * apex);
    }
}

// The apex boundary in closed form (perfect plasticity, from zero stress, trial p_tr = K e, s_tr = 2 G D,
// ||D|| = d): the trial lies beyond the apex exactly when e - c cot(phi)/K > B(psi) d. Just beyond it the
// stress is the apex and the plastic strain has ||dev|| = d and tr = e - c cot(phi)/K (> B(psi) d);
// just short of it the return is to the cone, with eq. 34's dgamma and tr/||dev|| = B(psi) exactly.
TEST(DruckerPrager, ApexReturnExactlyWhenTheFlowLeavesTheConeOfNormals)
{
    const double c = 1e4, phi = 30, E = 30e6, nu = 0.25, d = 1e-3;
    const double K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu));
    for (const double beta : {-1.0, 0.0, 1.0}) {
        for (const double psi : {0.0, 10.0, 30.0}) {
            const DruckerPrager model(soilParameters(c, phi, psi, beta));
            // ||s|| = sqrt2 sqrt(J2): the textbook coefficients times sqrt2 (Support.hpp).
            const double A = std::sqrt(2.0) * xiCoefficient(phi * degree, beta);
            const double B = std::sqrt(2.0) * etaCoefficient(phi * degree, beta);
            const double Bpsi = std::sqrt(2.0) * etaCoefficient(psi * degree, beta);
            const double pApex = c / std::tan(phi * degree);
            const Eigen::Matrix3d D = d * Eigen::Vector3d(1, -1, 0).normalized().asDiagonal();
            for (const double side : {+1.0, -1.0}) {
                const double e = pApex / K + Bpsi * d + side * 0.02 * d;
                const Eigen::Matrix3d de = D + e / 3 * Eigen::Matrix3d::Identity();
                auto q = freshState(model);
                Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();
                model.integrate(de, stress, q.data());
                const Eigen::Matrix3d plastic = de - elasticStrain(E, nu, stress);
                const double epsBar = q[DruckerPrager::equivalentPlasticStrain];
                // Tolerances: round-off of stresses ~1e5 Pa (1e-12 relative) and of strains ~1e-3 via S:sigma.
                if (side > 0) {
                    EXPECT_LT((stress - pApex * Eigen::Matrix3d::Identity()).norm(), 1e-11 * pApex)
                        << "beta " << beta << " psi " << psi;
                    EXPECT_NEAR(deviator(plastic).norm(), d, 1e-12);
                    EXPECT_NEAR(plastic.trace(), e - pApex / K, 1e-12);
                    EXPECT_GT(plastic.trace(), Bpsi * deviator(plastic).norm() + 0.01 * d);
                    EXPECT_NEAR(epsBar, std::sqrt(2.0 / 3.0) * d, 1e-14);
                } else {
                    const double fTrial = 2 * G * d - (A * c - B * K * e);
                    ASSERT_GT(fTrial, 0.0);
                    const double dgamma = fTrial / (2 * G + K * B * Bpsi); // eq. 34
                    ASSERT_LT(dgamma, d) << "the cone return must keep a deviator";
                    EXPECT_NEAR(deviator(stress).norm(), 2 * G * (d - dgamma), 1e-9 * G * d)
                        << "beta " << beta << " psi " << psi;
                    EXPECT_NEAR(plastic.trace(), Bpsi * deviator(plastic).norm(), 1e-12);
                    EXPECT_NEAR(epsBar, std::sqrt(2.0 / 3.0) * dgamma, 1e-12 * d);
                }
            }
        }
    }
}

// A superposed rigid rotation R of the state and of the strain increment gives R sigma R^T and the
// same internal variables (isotropy of the return mapping), for cone and apex returns.
TEST(DruckerPrager, SuperposedRotationChangesOnlyTheOrientation)
{
    auto par = soilParameters(1e4, 30, 10, -0.5);
    par.Hc = -5e5;
    par.residualCohesion = 2e3;
    par.Hphi = -50;
    par.residualFrictionAngle = 20;
    auto withCutoff = par;
    withCutoff.tensionCutoff = 3e3;
    for (const auto& parameters : {par, withCutoff}) {
        const DruckerPrager model(parameters);
        std::mt19937 rng(11);
        int plasticSteps = 0;
        for (int k = 0; k < 100; ++k) {
            const Eigen::Matrix3d R = randomRotation(rng);
            const Eigen::Matrix3d start = -5e4 * Eigen::Matrix3d::Identity() + randomSymmetric(rng, 1e4);
            const Eigen::Matrix3d de =
                randomSymmetric(rng, 2e-3) + (k % 4 == 0 ? 3e-3 : 0.0) * Eigen::Matrix3d::Identity();
            auto q1 = freshState(model), q2 = freshState(model);
            if (model.yieldFunction(start, q1.data()) > 0) continue;
            Eigen::Matrix3d s1 = start, s2 = R * start * R.transpose();
            model.integrate(de, s1, q1.data());
            model.integrate(R * de * R.transpose(), s2, q2.data());
            // Tolerance: round-off of rotating stresses of ~1e5 Pa.
            EXPECT_LT((s2 - R * s1 * R.transpose()).norm(), 1e-9 * (1e5 + s1.norm()));
            for (int i = 0; i < model.nInternalVariables(); ++i)
                EXPECT_NEAR(q1[i], q2[i], 1e-10 * (1 + std::abs(q1[i])));
            plasticSteps += q1[DruckerPrager::equivalentPlasticStrain] > 0;
        }
        EXPECT_GT(plasticSteps, 30);
    }
}

// Through the solver's Hughes-Winget update (eq. 37-46): a rigid in-plane rotation of a bond that is
// at yield rotates its stress and yields no plastic strain (gamma vanishes to round-off).
TEST(DruckerPrager, RigidRotationThroughHughesWingetAddsNoPlasticStrain)
{
    const DruckerPrager model(soilParameters(5e3, 30, 0, -1));
    auto q = freshState(model);
    // A plane-strain state exactly on the yield surface: s along diag(1,-1,0) at p = -50 kPa.
    const double A = DruckerPrager::coefficientA(30 * degree, -1), B = DruckerPrager::coefficientB(30 * degree, -1);
    const double sNorm = A * 5e3 + B * 5e4;
    Eigen::Matrix3d start = -5e4 * Eigen::Matrix3d::Identity();
    start(0, 0) += sNorm / std::sqrt(2.0);
    start(1, 1) -= sNorm / std::sqrt(2.0);
    Eigen::Matrix3d stress = start;
    const double theta = 0.3;
    Eigen::Matrix2d Fnew;
    Fnew << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
    hughesWingetUpdate<2>(Eigen::Matrix2d::Identity(), Fnew, model, stress, q.data());
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    R.topLeftCorner<2, 2>() = Fnew;
    EXPECT_LT((stress - R * start * R.transpose()).norm(), 1e-9 * start.norm());
    EXPECT_LT(q[DruckerPrager::equivalentPlasticStrain], 1e-15);
}

TEST(DruckerPrager, PerBondInitialStrengthOverridesTheUniformValue)
{
    const DruckerPrager model(soilParameters(5e3, 30, 0, -1));
    auto weak = freshState(model), strong = freshState(model);
    model.setInitialStrength(strong.data(), 2e4, 30, 0); // e.g. from 0/cohesion of setCohesionField
    EXPECT_EQ(strong[DruckerPrager::initialCohesion], 2e4);
    EXPECT_EQ(strong[DruckerPrager::cohesion], 2e4);
    // Pure shear at zero mean stress: yields at ||s|| = A c, so the strong bond carries 4x the stress.
    Eigen::Matrix3d de = Eigen::Matrix3d::Zero();
    de(0, 1) = de(1, 0) = 1e-2;
    Eigen::Matrix3d s1 = Eigen::Matrix3d::Zero(), s2 = Eigen::Matrix3d::Zero();
    model.integrate(de, s1, weak.data());
    model.integrate(de, s2, strong.data());
    const double A = 2 * std::sqrt(6.0) * std::cos(30 * degree) / (3 - std::sin(30 * degree));
    EXPECT_NEAR(s1.norm(), A * 5e3, 1e-9 * A * 5e3);
    EXPECT_NEAR(s2.norm(), A * 2e4, 1e-9 * A * 2e4);

    // The generic route of a solver that knows only the names: write "initialCohesion" alone.
    auto byName = freshState(model);
    const auto names = model.internalVariableNames();
    const auto it = std::find(names.begin(), names.end(), "initialCohesion");
    ASSERT_NE(it, names.end());
    byName[it - names.begin()] = 2e4;
    Eigen::Matrix3d s3 = Eigen::Matrix3d::Zero();
    model.integrate(de, s3, byName.data());
    EXPECT_NEAR(s3.norm(), A * 2e4, 1e-9 * A * 2e4);
    EXPECT_EQ(byName[DruckerPrager::cohesion], 2e4) << "the current value follows the initial one";
    auto elasticByName = freshState(model);
    elasticByName[it - names.begin()] = 3e4;
    Eigen::Matrix3d s4 = Eigen::Matrix3d::Zero();
    model.integrate(Eigen::Matrix3d::Zero(), s4, elasticByName.data());
    EXPECT_EQ(elasticByName[DruckerPrager::cohesion], 3e4) << "also after an elastic step (for output)";
}

TEST(DruckerPrager, TheOldSpellingOfTheNameIsStillReadWithAWarning)
{
    // Cases written before the model names were made lowerCamelCase say `model DruckerPrager;`.
    const std::string soil = " rho 2500; E 30e6; nu 0.25; cohesion 5e3; frictionAngle 15; dilationAngle 0; beta -1;";
    testing::internal::CaptureStderr();
    const auto old = ConstitutiveModelRegistry::New(Dictionary::parse("model DruckerPrager;" + soil, "materialProperties"));
    const std::string warning = testing::internal::GetCapturedStderr();
    EXPECT_EQ(old->type(), "druckerPrager");
    EXPECT_NE(warning.find("materialProperties:1"), std::string::npos) << warning;
    EXPECT_NE(warning.find("old spelling of 'druckerPrager'"), std::string::npos) << warning;
    EXPECT_EQ(ConstitutiveModelRegistry::currentName("DruckerPrager"), "druckerPrager");
    EXPECT_EQ(ConstitutiveModelRegistry::currentName("linearElastic"), "linearElastic");

    testing::internal::CaptureStderr();
    const auto current = ConstitutiveModelRegistry::New(Dictionary::parse("model druckerPrager;" + soil, "materialProperties"));
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << "no warning for the current name";
    EXPECT_EQ(current->type(), "druckerPrager");
}

TEST(DruckerPrager, ReadsMaterialPropertiesThroughTheRegistry)
{
    const std::string good = "model druckerPrager; rho 2500; E 30e6; nu 0.25; cohesion 5e3; frictionAngle 15;"
                             " dilationAngle 0; beta -1; Hc -1e5; residualCohesion 1e3;";
    const auto model = ConstitutiveModelRegistry::New(Dictionary::parse(good, "materialProperties"));
    ASSERT_EQ(model->type(), "druckerPrager");
    const auto& dp = dynamic_cast<const DruckerPrager&>(*model);
    EXPECT_EQ(dp.parameters().cohesion, 5e3);
    EXPECT_EQ(dp.parameters().Hc, -1e5);
    EXPECT_EQ(dp.parameters().residualCohesion, 1e3);
    EXPECT_NEAR(model->shearModulus(), 12e6, 1e-6);
    EXPECT_NEAR(model->bulkModulus(), 20e6, 1e-6);
    EXPECT_EQ(model->internalVariableNames().size(), std::size_t(model->nInternalVariables()));

    auto expectError = [](const std::string& text, const std::string& mention) {
        try {
            ConstitutiveModelRegistry::New(Dictionary::parse(text, "materialProperties"));
            ADD_FAILURE() << "accepted: " << text;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(mention), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("materialProperties:1"), std::string::npos) << e.what();
        }
    };
    const std::string base = "model druckerPrager; rho 2500; E 30e6; nu 0.25; cohesion 5e3; frictionAngle 15; ";
    expectError(base + "dilationAngle 0; beta 2;", "'beta'");
    expectError(base + "dilationAngle 20; beta 1;", "'dilationAngle'");
    expectError(base + "dilationAngle 0; beta 1; Hc -1e4;", "residualCohesion");
    expectError(base + "beta 1;", "dilationAngle");
}
