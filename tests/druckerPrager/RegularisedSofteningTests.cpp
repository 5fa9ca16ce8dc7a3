// Softening per unit displacement (softeningDisplacement): the residual strength is reached when a
// band of softeningBandWidth horizons has slid by u_r, whatever the horizon. The plastic strain of
// the band is written here from its kinematics (simple shear gamma = u / w, epsBar = sqrt(2/3)
// ||dev eps^p||), not from the model's conversion.

#include "Support.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace periSlide;
using namespace periSlide::test;

namespace {

std::unique_ptr<ConstitutiveModel> material(const std::string& extra)
{
    return ConstitutiveModelRegistry::New(Dictionary::parse(
        "model druckerPrager; rho 2000; E 30e6; nu 0.25; cohesion 1e4; frictionAngle 30; dilationAngle 5; beta -1; " + extra,
        "materialProperties"));
}

/// The equivalent plastic strain of a band of width w sheared by u (simple shear, isochoric part).
double bandPlasticStrain(double u, double w)
{
    Eigen::Matrix3d e = Eigen::Matrix3d::Zero();
    e(0, 1) = e(1, 0) = 0.5 * u / w;
    return std::sqrt(2.0 / 3.0) * deviator(e).norm();
}

void expectInputError(const std::function<void()>& f, const std::string& key)
{
    try {
        f();
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("materialProperties:1"), std::string::npos) << e.what();
    }
}

} // namespace

TEST(DruckerPragerRegularisedSoftening, ResidualIsReachedAtTheSameBandDisplacementForEveryHorizon)
{
    const double ur = 0.05, bandWidth = 2;
    for (const double delta : {1.5, 0.75, 0.3}) {
        auto m = material("softeningDisplacement 0.05; residualCohesion 2e3; residualFrictionAngle 24;");
        m->regularise(delta);
        const auto& dp = dynamic_cast<const DruckerPrager&>(*m);
        std::vector<double> q(dp.nInternalVariables());
        dp.initialiseInternalVariables(q.data());
        const double w = bandWidth * delta;
        for (const double fraction : {0.0, 0.25, 0.5, 1.0, 2.0}) {
            const auto [c, phi, psi] = dp.strengthAt(q.data(), bandPlasticStrain(fraction * ur, w));
            const double f = std::min(fraction, 1.0);
            EXPECT_NEAR(c, 1e4 + f * (2e3 - 1e4), 1e-9 * 1e4) << "delta " << delta << " u/u_r " << fraction;
            EXPECT_NEAR(phi, 30 + f * (24 - 30), 1e-9 * 30) << "delta " << delta << " u/u_r " << fraction;
            EXPECT_EQ(psi, 5.0) << "no residualDilationAngle: psi keeps its value";
        }
    }
}

TEST(DruckerPragerRegularisedSoftening, BadKeysAreInputErrorsAtTheirLine)
{
    expectInputError([] { material("softeningDisplacement 0.05; residualCohesion 2e3; Hc -1e5;"); }, "Hc");
    expectInputError([] { material("softeningDisplacement 0.05;"); }, "softeningDisplacement");
    expectInputError([] { material("softeningDisplacement -0.05; residualCohesion 2e3;"); }, "softeningDisplacement");
    expectInputError([] { material("softeningDisplacement 0.05; residualCohesion 2e4;"); }, "residualCohesion");
    expectInputError([] { material("softeningBandWidth 2;"); }, "softeningBandWidth");
}

// The return stays unique only while 2 G + K B(phi) B(psi) + sqrt(2/3) A(phi) Hc > 0 (the header's
// UNIQUENESS, here from the textbook coefficients), i.e. for u_r above
// (c0 - c_r) sqrt(3) w sqrt(2/3) A / (2 G + K B B_psi): just above it is accepted, just below refused.
TEST(DruckerPragerRegularisedSoftening, TooSteepASofteningIsRefusedAtTheLimit)
{
    const double E = 30e6, nu = 0.25, K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu));
    const double A = std::sqrt(2.0) * xiCoefficient(30 * degree, -1), B = std::sqrt(2.0) * etaCoefficient(30 * degree, -1);
    const double Bpsi = std::sqrt(2.0) * etaCoefficient(5 * degree, -1);
    const double delta = 0.5, w = 2 * delta;
    const double smallest = (1e4 - 2e3) * std::sqrt(3.0) * w * std::sqrt(2.0 / 3.0) * A / (2 * G + K * B * Bpsi);
    auto withDisplacement = [](double u) {
        char text[128];
        std::snprintf(text, sizeof text, "softeningDisplacement %.17g; residualCohesion 2e3;", u);
        return material(text);
    };
    EXPECT_NO_THROW(withDisplacement(1.001 * smallest)->regularise(delta));
    expectInputError([&] { withDisplacement(0.999 * smallest)->regularise(delta); }, "softeningDisplacement");
}
