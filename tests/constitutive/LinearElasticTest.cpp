// Linear elasticity through the Hughes-Winget update, checked against closed forms: Hooke's law
// for small strains, the plane-strain sigma_zz = nu (sigma_xx + sigma_yy), exact objectivity of a
// finite rotation split into steps, the batch update equal to the per-bond one (and a plane-strain
// batch to Hooke's law, its out-of-plane rows untouched), and the registry.

#include "constitutive/HughesWinget.hpp"
#include "constitutive/LinearElastic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

using namespace periSlide;

TEST(LinearElastic, UniaxialStrainGivesConstrainedModulus)
{
    const double E = 30e6, nu = 0.25;
    LinearElastic m(2500, E, nu);
    Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero(), eps = Eigen::Matrix3d::Zero();
    eps(0, 0) = 1e-4;
    m.integrate(eps, sigma, nullptr);
    const double M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)), lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
    EXPECT_NEAR(sigma(0, 0), M * 1e-4, 1e-9 * M * 1e-4);
    EXPECT_NEAR(sigma(1, 1), lambda * 1e-4, 1e-9 * M * 1e-4);
    EXPECT_NEAR(sigma(2, 2), lambda * 1e-4, 1e-9 * M * 1e-4);
    EXPECT_NEAR(m.pWaveModulus(), M, 1e-9 * M);
}

TEST(LinearElastic, PlaneStrainKeepsSigmaZz)
{
    // Plane strain (eps_zz = 0): sigma_zz = nu (sigma_xx + sigma_yy).
    const double nu = 0.3;
    LinearElastic m(2000, 1e7, nu);
    Eigen::Matrix2d F0 = Eigen::Matrix2d::Identity(), F1;
    F1 << 1.0 - 2e-4, 3e-5, 3e-5, 1.0 + 1e-4;
    Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();
    hughesWingetUpdate<2>(F0, F1, m, sigma, nullptr);
    EXPECT_NEAR(sigma(2, 2), nu * (sigma(0, 0) + sigma(1, 1)), 1e-6 * std::abs(sigma(0, 0)));
    EXPECT_EQ(sigma(0, 2), 0.0);
}

TEST(HughesWinget, FiniteRotationInStepsIsExact)
{
    // For a rigid rotation by dtheta per step, G = 2 tan(dtheta/2) J and the Cayley rotation of
    // eq. 46 turns by exactly dtheta, in 2D and 3D: sigma_end = Q sigma_0 Q^T with Q of 90 degrees.
    LinearElastic m(2000, 1e7, 0.3);
    Eigen::Matrix3d sigma0;
    sigma0 << -2e5, 3e4, 1e4, 3e4, -1e5, -2e4, 1e4, -2e4, -5e4;
    const int steps = 50;
    auto Q3 = [](double t) { return Eigen::AngleAxisd(t, Eigen::Vector3d(1, 2, 2).normalized()).toRotationMatrix(); };
    Eigen::Matrix3d sigma = sigma0;
    for (int n = 0; n < steps; ++n)
        hughesWingetUpdate<3>(Q3(0.5 * std::numbers::pi * n / steps), Q3(0.5 * std::numbers::pi * (n + 1) / steps), m, sigma, nullptr);
    const Eigen::Matrix3d Q = Q3(0.5 * std::numbers::pi);
    EXPECT_LT((sigma - Q * sigma0 * Q.transpose()).cwiseAbs().maxCoeff(), 1e-9 * 2e5);

    Eigen::Matrix3d s2 = sigma0;
    s2(0, 2) = s2(2, 0) = s2(1, 2) = s2(2, 1) = 0;
    const Eigen::Matrix3d s2start = s2;
    auto Q2 = [](double t) { return Eigen::Rotation2Dd(t).toRotationMatrix(); };
    for (int n = 0; n < steps; ++n)
        hughesWingetUpdate<2>(Q2(0.5 * std::numbers::pi * n / steps), Q2(0.5 * std::numbers::pi * (n + 1) / steps), m, s2, nullptr);
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    R.topLeftCorner<2, 2>() = Q2(0.5 * std::numbers::pi);
    EXPECT_LT((s2 - R * s2start * R.transpose()).cwiseAbs().maxCoeff(), 1e-9 * 2e5);
}

TEST(LinearElastic, BatchEqualsBondByBond)
{
    LinearElastic m(2000, 1e7, 0.3);
    BatchArrays<16> batch; // (any width: the kernel's choice)
    batch.count = 16;
    for (int c = 0; c < batch.count; ++c)
        for (int k = 0; k < 6; ++k) {
            batch.strainIncrement[k][c] = 1e-5 * std::sin(1.0 + c + 7 * k);
            batch.stress[k][c] = 1e4 * std::cos(2.0 + 3 * c + k);
        }
    BatchArrays<16> reference = batch;
    m.integrate(batch.view());
    // The base class's generic batch loops over the per-bond update: compare with it.
    m.ConstitutiveModel::integrate(reference.view());
    for (int c = 0; c < batch.count; ++c)
        for (int k = 0; k < 6; ++k) EXPECT_NEAR(batch.stress[k][c], reference.stress[k][c], 1e-9 * 1e4);
}

TEST(LinearElastic, PlaneStrainBatchFollowsHookeWithoutTheOutOfPlaneRows)
{
    // A plane-strain batch (the 2D kernel's): the strain's xz, yz, zz rows hold NaN and the
    // stress's xz, yz rows a finite sentinel, which must be neither read nor written; the in-plane
    // and zz stresses follow Hooke's law in plane strain, written here from E and nu:
    // sigma += lambda tr(eps) I + 2 mu eps.
    const double E = 1e7, nu = 0.3;
    const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
    const LinearElastic m(2000, E, nu);
    const double nan = std::numeric_limits<double>::quiet_NaN(), sentinel = 1234.5678;
    BatchArrays<16> batch; // (any width: the kernel's choice)
    batch.count = 16;
    batch.planeStrain = true;
    for (int c = 0; c < batch.count; ++c)
        for (int k = 0; k < 6; ++k) {
            const bool outOfPlane = k == 2 || k == 4;
            batch.strainIncrement[k][c] = outOfPlane || k == 5 ? nan : 1e-5 * std::sin(1.0 + c + 7 * k);
            batch.stress[k][c] = outOfPlane ? sentinel : 1e4 * std::cos(2.0 + 3 * c + k);
        }
    BatchArrays<16> generic = batch;
    const BatchArrays<16> before = batch;
    m.integrate(batch.view());
    m.ConstitutiveModel::integrate(generic.view()); // the base class's bond-by-bond batch
    for (const auto* b : {&batch, &generic})
        for (int c = 0; c < batch.count; ++c) {
            const double exx = before.strainIncrement[0][c], exy = before.strainIncrement[1][c], eyy = before.strainIncrement[3][c];
            const double expected[6] = {before.stress[0][c] + lambda * (exx + eyy) + 2 * mu * exx, before.stress[1][c] + 2 * mu * exy, nan,
                                        before.stress[3][c] + lambda * (exx + eyy) + 2 * mu * eyy, nan,
                                        before.stress[5][c] + lambda * (exx + eyy)};
            for (const int k : {0, 1, 3, 5}) EXPECT_NEAR(b->stress[k][c], expected[k], 1e-9 * 1e4) << "lane " << c << ", row " << k;
            for (const int k : {2, 4}) EXPECT_EQ(b->stress[k][c], sentinel) << "lane " << c << ", row " << k << " written";
        }
}

TEST(ConstitutiveModelRegistry, ModelsByName)
{
    const auto d = Dictionary::parse("model linearElastic; rho 2500; E 30e6; nu 0.25;");
    const auto m = ConstitutiveModelRegistry::New(d);
    EXPECT_EQ(m->type(), "linearElastic");
    EXPECT_DOUBLE_EQ(m->density(), 2500);
    EXPECT_THROW(ConstitutiveModelRegistry::New(Dictionary::parse("model linearElasticc; rho 1; E 1; nu 0.2;")), InputError);
    EXPECT_THROW(ConstitutiveModelRegistry::New(Dictionary::parse("model linearElastic; rho 1; E -1; nu 0.2;")), InputError);
}
