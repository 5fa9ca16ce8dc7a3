// The over-nonlocal softening variable (nonlocalSoftening): the keys and their checks, the extra
// internal variable the solver fills, and the strength as a function of
// (1 - m) epsBar + m <epsBar> = epsBar + shift, shift = m (<epsBar> - epsBar), against the
// hardening law written out (Support.hpp: hardened), for the scalar and the batched update.

#include "Support.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

using namespace periSlide;
using namespace periSlide::test;

namespace {

const std::string soil = "model druckerPrager; rho 2000; E 30e6; nu 0.25; cohesion 1e4; frictionAngle 30; dilationAngle 0; beta -1; ";

std::unique_ptr<ConstitutiveModel> material(const std::string& extra)
{
    return ConstitutiveModelRegistry::New(Dictionary::parse(soil + extra, "materialProperties"));
}

std::string errorOf(const std::string& extra)
{
    try {
        material(extra);
    } catch (const InputError& e) {
        return e.what();
    }
    return {};
}

} // namespace

TEST(DruckerPragerNonlocalSoftening, KeysAreCheckedAtTheirValue)
{
    EXPECT_TRUE(errorOf("Hc -1e5; residualCohesion 2e3; nonlocalSoftening { averaging family; weight 2; }").empty());
    const std::string none = errorOf("nonlocalSoftening { averaging family; weight 2; }");
    EXPECT_NE(none.find("needs a softening"), std::string::npos) << none;
    const std::string zero = errorOf("Hc -1e5; residualCohesion 2e3; nonlocalSoftening { averaging family; weight 0; }");
    EXPECT_NE(zero.find("'weight'"), std::string::npos) << zero;
    EXPECT_NE(zero.find("(0, 10]"), std::string::npos) << zero;
    const std::string other = errorOf("Hc -1e5; residualCohesion 2e3; nonlocalSoftening { averaging gauss; weight 2; }");
    EXPECT_NE(other.find("family"), std::string::npos) << other;
    EXPECT_NE(other.find("materialProperties:1"), std::string::npos) << other;
}

TEST(DruckerPragerNonlocalSoftening, OneMoreVariableNamedForTheSolver)
{
    const auto local = material("Hc -1e5; residualCohesion 2e3;");
    EXPECT_EQ(local->nInternalVariables(), 7);
    EXPECT_LT(local->nonlocalVariable().target, 0);
    const auto m = material("softeningDisplacement 0.1; residualCohesion 2e3; nonlocalSoftening { averaging family; weight 2; }");
    EXPECT_EQ(m->nInternalVariables(), 8);
    EXPECT_EQ(m->internalVariableNames().back(), "nonlocalShift");
    const auto v = m->nonlocalVariable();
    EXPECT_EQ(m->internalVariableNames()[v.source], "equivalentPlasticStrain");
    EXPECT_EQ(v.target, 7);
    EXPECT_EQ(v.weight, 2.0);
    std::vector<double> q(8, -1.0);
    m->initialiseInternalVariables(q.data());
    EXPECT_EQ(q[7], 0.0);
}

TEST(DruckerPragerNonlocalSoftening, TheStrengthFollowsTheOverNonlocalStrain)
{
    const double Hc = -4e5, cr = 2e3, weight = 2;
    const auto m = material("Hc -4e5; residualCohesion 2e3; nonlocalSoftening { averaging family; weight 2; }");
    const auto& dp = dynamic_cast<const DruckerPrager&>(*m);
    std::vector<double> q(8);
    dp.initialiseInternalVariables(q.data());
    // (own epsBar, family average): the over-nonlocal value 2 <e> - e, bounded below by 0.
    for (const auto& [own, average] : {std::pair{0.002, 0.006}, std::pair{0.01, 0.004}, std::pair{0.0, 0.03}, std::pair{0.004, 0.004}}) {
        q[DruckerPrager::equivalentPlasticStrain] = own;
        q[DruckerPrager::nonlocalShift] = weight * (average - own);
        const double star = std::max(0.0, (1 - weight) * own + weight * average);
        EXPECT_NEAR(dp.strengthAt(q.data(), own)[0], hardened(1e4, Hc, cr, star), 1e-9) << own << " " << average;
    }
}

TEST(DruckerPragerNonlocalSoftening, TheBatchedUpdateGivesTheScalarOneLaneByLane)
{
    // Sheared bonds at several plastic states and shifts: the batch (every softening lane through the
    // scalar return) must give the scalar integrate()'s stresses and variables bit for bit.
    const auto m = material("Hc -4e5; residualCohesion 2e3; nonlocalSoftening { averaging family; weight 2; }");
    const auto& dp = dynamic_cast<const DruckerPrager&>(*m);
    constexpr int L = DruckerPrager::batchBlock;
    const int nq = dp.nInternalVariables();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    BatchArrays<L> batch;
    batch.count = L;
    batch.planeStrain = true;
    std::vector<double> qBatch(static_cast<std::size_t>(nq) * L);
    std::vector<std::vector<double>> qScalar(L, std::vector<double>(nq));
    std::vector<Eigen::Matrix3d> sScalar(L), eScalar(L);
    for (int l = 0; l < L; ++l) {
        dp.initialiseInternalVariables(qScalar[l].data());
        qScalar[l][DruckerPrager::equivalentPlasticStrain] = 0.02 * u(rng);
        qScalar[l][DruckerPrager::nonlocalShift] = 0.04 * (u(rng) - 0.5);
        Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero(), e = Eigen::Matrix3d::Zero();
        sigma(0, 0) = sigma(1, 1) = -5e4 * u(rng);
        sigma(2, 2) = 0.5 * (sigma(0, 0) + sigma(1, 1));
        e(0, 1) = e(1, 0) = 2e-3 * u(rng);
        e(0, 0) = -2e-4 * u(rng);
        sScalar[l] = sigma;
        eScalar[l] = e;
        static constexpr int row[6] = {0, 0, 0, 1, 1, 2}, col[6] = {0, 1, 2, 1, 2, 2};
        for (int k = 0; k < 6; ++k) {
            batch.strainIncrement[k][l] = e(row[k], col[k]);
            batch.stress[k][l] = sigma(row[k], col[k]);
        }
        for (int i = 0; i < nq; ++i) qBatch[static_cast<std::size_t>(i) * L + l] = qScalar[l][i];
    }
    batch.q = qBatch.data();
    batch.qStride = L;
    dp.integrate(batch.view());
    int plastic = 0;
    for (int l = 0; l < L; ++l) {
        const double before = qScalar[l][DruckerPrager::equivalentPlasticStrain];
        dp.integrate(eScalar[l], sScalar[l], InternalVariables{qScalar[l].data(), 1});
        plastic += qScalar[l][DruckerPrager::equivalentPlasticStrain] > before;
        static constexpr int row[6] = {0, 0, 0, 1, 1, 2}, col[6] = {0, 1, 2, 1, 2, 2};
        for (int k : {0, 1, 3, 5}) EXPECT_EQ(batch.stress[k][l], sScalar[l](row[k], col[k])) << "lane " << l << " component " << k;
        for (int i = 0; i < nq; ++i) EXPECT_EQ(qBatch[static_cast<std::size_t>(i) * L + l], qScalar[l][i]) << "lane " << l << " variable " << i;
    }
    EXPECT_GT(plastic, L / 4) << "the test should yield a good part of the lanes";
}
