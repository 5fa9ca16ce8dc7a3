// The von Mises (J2) perfectly plastic solid, the example of a material with only the scalar
// integrate(): simple shear against its closed form (tau = 2 mu eps_xy up to sigma_y / sqrt(3),
// then constant, the plastic shear strain taking the rest), and the default batch of
// ConstitutiveModel, which must be that scalar update lane by lane for any width, leaving the
// lanes past `count` alone. (tests/peridynamics/ReferenceImplementationTest.cpp runs it in the fast
// 2D kernel.)

#include "constitutive/VonMises.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace periSlide;

TEST(VonMises, SimpleShearYieldsAtTheShearStrengthAndFlowsAtIt)
{
    const double E = 30e6, nu = 0.25, sigmaY = 60e3;
    const VonMises m(2000, E, nu, sigmaY);
    const double mu = E / (2 * (1 + nu)), tauY = sigmaY / std::sqrt(3.0);
    Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero(), d = Eigen::Matrix3d::Zero();
    double q = 0;
    const double step = 1e-5; // eps_xy per step
    d(0, 1) = d(1, 0) = step;
    for (int n = 1; n <= 300; ++n) {
        m.integrate(d, sigma, &q);
        const double eps = n * step, elastic = std::min(eps, tauY / (2 * mu));
        EXPECT_NEAR(sigma(0, 1), 2 * mu * elastic, 1e-9 * tauY) << "step " << n;
        EXPECT_NEAR(sigma.trace(), 0.0, 1e-9 * tauY);
        // epsBar = sqrt(2/3) ||eps^p|| with eps^p_xy = eps^p_yx = eps - tauY / 2 mu.
        EXPECT_NEAR(q, 2.0 / std::sqrt(3.0) * (eps - elastic), 1e-12) << "step " << n;
    }
    EXPECT_GT(q, 1e-3); // it did flow
}

TEST(VonMises, DefaultBatchIsTheScalarUpdateLaneByLane)
{
    const VonMises m(2000, 30e6, 0.25, 40e3);
    for (const bool planeStrain : {false, true}) {
        BatchArrays<16> batch; // the rows of any width: the kernel's choice
        batch.count = 11;
        batch.planeStrain = planeStrain;
        double q[16];
        for (int c = 0; c < 16; ++c) {
            q[c] = 1e-3 * c;
            for (int k = 0; k < 6; ++k) {
                const bool outOfPlane = planeStrain && (k == 2 || k == 4 || k == 5);
                batch.strainIncrement[k][c] = outOfPlane ? 0.0 : 4e-3 * std::sin(1.0 + 3 * c + 7 * k); // yields most lanes
                batch.stress[k][c] = planeStrain && (k == 2 || k == 4) ? 0.0 : 2e4 * std::cos(2.0 + c + k);
            }
        }
        batch.q = q;
        batch.qStride = 1; // one variable
        const BatchArrays<16> before = batch;
        double qBefore[16];
        std::copy(q, q + 16, qBefore);
        m.integrate(batch.view());
        static constexpr int row[6] = {0, 0, 0, 1, 1, 2}, col[6] = {0, 1, 2, 1, 2, 2};
        int plastic = 0;
        for (int c = 0; c < 16; ++c) {
            Eigen::Matrix3d gamma, sigma;
            for (int k = 0; k < 6; ++k) {
                gamma(row[k], col[k]) = gamma(col[k], row[k]) = before.strainIncrement[k][c];
                sigma(row[k], col[k]) = sigma(col[k], row[k]) = before.stress[k][c];
            }
            double qc = qBefore[c];
            if (c < batch.count) m.integrate(gamma, sigma, &qc); // (past count: left alone)
            plastic += qc != qBefore[c];
            for (int k = 0; k < 6; ++k) EXPECT_EQ(batch.stress[k][c], sigma(row[k], col[k])) << "lane " << c << ", row " << k;
            EXPECT_EQ(q[c], qc) << "lane " << c;
        }
        EXPECT_GT(plastic, 3);
    }
}

TEST(VonMises, IsRegisteredByName)
{
    const auto m = ConstitutiveModelRegistry::New(Dictionary::parse("model vonMises; rho 2000; E 1e7; nu 0.3; yieldStress 1e4;"));
    EXPECT_EQ(m->type(), "vonMises");
    EXPECT_EQ(m->nInternalVariables(), 1);
    EXPECT_THROW(ConstitutiveModelRegistry::New(Dictionary::parse("model vonMises; rho 2000; E 1e7; nu 0.3; yieldStress -1;")),
                 InputError);
}
