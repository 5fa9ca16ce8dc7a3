// The batched update DruckerPrager::integrate(Batch&) (the vectorised plane-strain kernel's call)
// against the scalar integrate() bond by bond, the independent reference here: random batches of
// 1..16 lanes mixing elastic steps, returns to the cone, to the apex and to the tension cut-off,
// states on the yield surface (the margin), plane-strain and full 3D increments, per-bond
// strengths (random cohesion / friction fields) and softening / hardening parameter sets.
//
// What must agree, and why:
//   - elastic lanes: bit-identical stress and internal variables (the batch repeats the scalar
//     elastic predictor's operations in its order; the constitutive library is built with
//     -ffp-contract=off, so no FMA fusion);
//   - models with hardening or softening: every lane bit-identical (yielding lanes ARE the scalar
//     code);
//   - models without hardening: the returns to the cone and the apex are closed forms in the batch.
//     The stress and epsBar then agree to round-off: the scalar Newton iteration stops at
//     |f| <= 8 eps of the stresses involved and the batch sums ||s|| in another order, both about
//     10 eps from the exact return; the tolerance is 1e-12 of the stress scale (about 4500 eps): far
//     below any modelling error (a missing K B(phi) B(psi) term in the return is off by ~1e-1), far
//     above round-off. The strength variables (c, phi, psi and the initial values) stay bit-identical.
// Also: the lanes past `count` hold another bond's valid state (the Batch contract; here lane 0's
// or the dictionary's) whatever the lanes below see, and elastic lanes follow Hooke's law written
// from E and nu (Support.hpp), an outside check of the predictor itself.

#include "Support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>

using namespace periSlide;
using namespace periSlide::test;

namespace {

constexpr int L = DruckerPrager::batchBlock; // one block of the batched update
constexpr int row[6] = {0, 0, 0, 1, 1, 2}, col[6] = {0, 1, 2, 1, 2, 2};

struct NamedModel {
    std::string name;
    DruckerPrager::Parameters parameters;
    bool hardening() const { return parameters.Hc != 0 || parameters.Hphi != 0 || parameters.Hpsi != 0; }
};

std::vector<NamedModel> models()
{
    std::vector<NamedModel> m;
    // The method paper's Table 2 soil (E 30 MPa, nu 0.25; rho does not matter here).
    m.push_back({"table2", soilParameters(5e3, 15, 0, -1)});
    m.push_back({"dilatant", soilParameters(8e3, 30, 10, 0)});
    m.push_back({"sand", soilParameters(0, 35, 5, 1)});
    auto cut = soilParameters(1e4, 25, 5, -1);
    cut.tensionCutoff = 2e3; // below the apex c cot(25) = 21 kPa
    m.push_back({"cutoff", cut});
    auto soft = soilParameters(6e3, 25, 8, 1);
    soft.Hc = -2e5;
    soft.residualCohesion = 1e3;
    soft.Hphi = -100;
    soft.residualFrictionAngle = 10;
    soft.Hpsi = -50;
    soft.residualDilationAngle = 0;
    m.push_back({"softening", soft});
    auto hard = soilParameters(3e3, 20, 20, -0.5); // psi = phi: the clamp psi <= phi
    hard.Hc = 5e5;
    hard.residualCohesion = 2e4;
    hard.tensionCutoff = 1e3;
    m.push_back({"hardeningCutoff", hard});
    // The plane-strain cone (its own A, B and potential), perfectly plastic and softening.
    auto planeStrain = soilParameters(1e4, 20, 9, 0);
    planeStrain.cone = DruckerPrager::Cone::planeStrain;
    m.push_back({"planeStrainCone", planeStrain});
    auto planeStrainSoft = planeStrain;
    planeStrainSoft.Hc = -1e5;
    planeStrainSoft.residualCohesion = 2e3;
    planeStrainSoft.Hphi = -60;
    planeStrainSoft.residualFrictionAngle = 12;
    planeStrainSoft.Hpsi = -40;
    planeStrainSoft.residualDilationAngle = 2;
    m.push_back({"planeStrainConeSoftening", planeStrainSoft});
    return m;
}

enum class Kind { elastic, cone, apex, cutoff, onSurface };

/// One lane's input: the objective stress, the strain increment, the internal variables.
struct LaneInput {
    Eigen::Matrix3d stress, strain;
    std::vector<double> q;
};

/// A random lane aimed at one kind of step (the reference decides what it really is).
LaneInput randomLane(const DruckerPrager& m, Kind kind, bool planeStrain, std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(0, 1);
    LaneInput in;
    in.q = freshState(m);
    const auto& par = m.parameters();
    // Per-bond strength (a cohesion field; sometimes a friction field, which needs trigonometry)
    // and an earlier plastic history.
    const double c0 = par.cohesion * (0.5 + u(rng));
    const double phi0 = u(rng) < 0.3 ? par.frictionAngle * (0.8 + 0.2 * u(rng)) : par.frictionAngle;
    // Sometimes a dilation angle above the friction angle (a per-bond field can give one): the
    // current psi is phi there, whether or not the lane yields.
    const double psi0 = u(rng) < 0.1 ? phi0 + 5.0 : std::min(par.dilationAngle, phi0);
    m.setInitialStrength(in.q.data(), c0, phi0, psi0);
    // Sometimes the initial cohesion set alone, by name, as a solver that knows only the variables'
    // names does: the current value is stale until the update writes it.
    if (u(rng) < 0.1) in.q[DruckerPrager::cohesion] = par.cohesion;
    if (u(rng) < 0.5) in.q[DruckerPrager::equivalentPlasticStrain] = 0.05 * u(rng);
    const auto [c, phi, psi] = m.strengthAt(in.q.data(), in.q[DruckerPrager::equivalentPlasticStrain]);
    const double A = DruckerPrager::coefficientA(phi * degree, par.beta);
    const double B = DruckerPrager::coefficientB(phi * degree, par.beta);

    // A stress inside the cone (a fraction of the strength at a compressive mean stress).
    const double p0 = kind == Kind::cutoff ? 0.0 : -(5e3 + 2e5 * u(rng));
    Eigen::Matrix3d dir = deviator(randomSymmetric(rng, 1.0));
    if (planeStrain) dir(0, 2) = dir(2, 0) = dir(1, 2) = dir(2, 1) = 0.0;
    dir /= dir.norm();
    const double strength = A * c - B * p0;
    const double fraction = kind == Kind::onSurface ? 1.0 : 0.9 * u(rng);
    in.stress = p0 * Eigen::Matrix3d::Identity() + fraction * strength * dir;
    if (kind == Kind::onSurface) {
        // Return a slightly overstressed state with the scalar code itself: that leaves it on the
        // cone to round-off; then a zero or tiny increment (fTrial within round-off of 0).
        in.stress = p0 * Eigen::Matrix3d::Identity() + 1.01 * strength * dir;
        m.integrate(Eigen::Matrix3d::Zero(), in.stress, in.q.data());
    }

    Eigen::Matrix3d de = Eigen::Matrix3d::Zero();
    switch (kind) {
    case Kind::elastic: de = randomSymmetric(rng, 1e-7); break;
    case Kind::cone: de = deviator(randomSymmetric(rng, 2e-3)) - 1e-4 * u(rng) * Eigen::Matrix3d::Identity(); break;
    case Kind::apex: de = (1e-2 + 1e-2 * u(rng)) * Eigen::Matrix3d::Identity() + randomSymmetric(rng, 1e-4); break;
    case Kind::cutoff: de = (3e-4 + 3e-4 * u(rng)) * Eigen::Matrix3d::Identity() + randomSymmetric(rng, 3e-5); break;
    case Kind::onSurface: de = u(rng) < 0.5 ? Eigen::Matrix3d::Zero() : randomSymmetric(rng, 1e-15); break;
    }
    if (planeStrain) de(2, 2) = de(0, 2) = de(2, 0) = de(1, 2) = de(2, 1) = 0.0;
    in.strain = de;
    return in;
}

struct Counts {
    int elastic = 0, cone = 0, apex = 0, cutoff = 0, lanes = 0;
};

/// Runs one batch and its scalar reference; checks every lane; tallies what the reference did.
/// With `planeStrainBatch` (all lanes plane strain) the batch says so, and its out-of-plane rows
/// must be neither read nor written: the strain's hold NaN (read, they would make the results
/// NaN), the stress's a finite sentinel (read, it would change the results; written, it would
/// change).
void checkBatch(const DruckerPrager& m, bool hardening, std::vector<LaneInput> in, bool paddingCopiesLaneZero,
                bool planeStrainBatch, Counts& counts, const std::string& what)
{
    const int count = static_cast<int>(in.size());
    const int nq = m.nInternalVariables();
    BatchArrays<L> batch;
    batch.count = count;
    batch.planeStrain = planeStrainBatch;
    std::vector<std::vector<double>> qRef(count);
    const double nan = std::numeric_limits<double>::quiet_NaN(), sentinel = 1234.5678;
    for (int l = 0; l < L; ++l)
        for (int k = 0; k < 6; ++k) {
            batch.stress[k][l] = l < count ? in[l].stress(row[k], col[k]) : nan; // padding: garbage
            batch.strainIncrement[k][l] = l < count ? in[l].strain(row[k], col[k]) : nan;
            if (planeStrainBatch && (k == 2 || k == 4 || k == 5)) batch.strainIncrement[k][l] = nan;
            if (planeStrainBatch && (k == 2 || k == 4)) batch.stress[k][l] = sentinel;
        }
    // The variables as the solver lays them out, row by row over all L lanes, the rows further
    // apart than L (as the solver's are: its bond count and padding); the padding lanes hold a
    // valid state (the Batch contract): lane 0's, or the dictionary's.
    const std::size_t stride = L + 5;
    std::vector<double> qBatch(nq * stride, std::numeric_limits<double>::quiet_NaN());
    const std::vector<double> fresh = freshState(m);
    for (int l = 0; l < L; ++l)
        for (int i = 0; i < nq; ++i) qBatch[i * stride + l] = l < count ? in[l].q[i] : (paddingCopiesLaneZero ? in[0].q[i] : fresh[i]);
    batch.q = qBatch.data();
    batch.qStride = stride;
    for (int l = 0; l < count; ++l) qRef[l] = in[l].q;

    m.integrate(batch.view());

    const double twoMu = 2.0 * m.shearModulus();
    for (int l = 0; l < count; ++l) {
        Eigen::Matrix3d ref = in[l].stress;
        m.integrate(in[l].strain, ref, qRef[l].data());
        Eigen::Matrix3d got;
        for (int k = 0; k < 6; ++k) {
            const bool outOfPlane = planeStrainBatch && (k == 2 || k == 4);
            if (outOfPlane) {
                EXPECT_EQ(batch.stress[k][l], sentinel) << what << ": out-of-plane row " << k << " written";
            }
            got(row[k], col[k]) = got(col[k], row[k]) = outOfPlane ? 0.0 : batch.stress[k][l];
        }

        // What the reference did.
        Eigen::Matrix3d trial = in[l].stress + fromVoigtStress(hookeStiffness(m.parameters().E, m.parameters().nu) *
                                                                toVoigtStrain(in[l].strain));
        const bool plasticStrain = qRef[l][DruckerPrager::equivalentPlasticStrain] != in[l].q[DruckerPrager::equivalentPlasticStrain];
        const double pRef = ref.trace() / 3.0;
        const double stressScale = trial.cwiseAbs().maxCoeff() + m.parameters().cohesion + 1.0;
        const bool onCutoff = std::abs(pRef - m.parameters().tensionCutoff) <= 1e-12 * stressScale;
        const bool atApex = plasticStrain && deviator(ref).norm() <= 1e-12 * stressScale;
        const bool elastic = !plasticStrain && !onCutoff;
        ++counts.lanes;
        if (elastic) ++counts.elastic;
        else if (onCutoff) ++counts.cutoff;
        else if (atApex) ++counts.apex;
        else ++counts.cone;

        const std::string where = what + ", lane " + std::to_string(l) + " of " + std::to_string(count);
        if (elastic) {
            // The predictor itself, against Hooke's law from E and nu (round-off of a 6x6 inverse).
            EXPECT_LT((got - trial).cwiseAbs().maxCoeff(), 1e-9 * stressScale) << where;
        }
        if (elastic || hardening) {
            for (int k = 0; k < 6; ++k) EXPECT_EQ(got(row[k], col[k]), ref(row[k], col[k])) << where << ", component " << k;
            for (int i = 0; i < nq; ++i) EXPECT_EQ(qBatch[i * stride + l], qRef[l][i]) << where << ", variable " << i;
        } else {
            const double tol = 1e-12 * stressScale; // see the head of this file
            EXPECT_LT((got - ref).cwiseAbs().maxCoeff(), tol) << where;
            for (int i = 0; i < nq; ++i) {
                if (i == DruckerPrager::equivalentPlasticStrain)
                    EXPECT_NEAR(qBatch[i * stride + l], qRef[l][i], tol / twoMu + 1e-15 * qRef[l][i]) << where;
                else
                    EXPECT_EQ(qBatch[i * stride + l], qRef[l][i]) << where << ", variable " << i;
            }
        }
    }
}

} // namespace

TEST(DruckerPragerBatch, RandomBatchesAgreeWithTheScalarUpdateLaneByLane)
{
    std::mt19937 rng(20261213);
    std::uniform_int_distribution<int> countOf(1, L), kindOf(0, 4);
    for (const auto& nm : models()) {
        const DruckerPrager m(nm.parameters);
        Counts counts;
        for (int trial = 0; trial < 2000; ++trial) {
            const int count = countOf(rng);
            const bool planeStrain = trial % 2 == 0;
            std::vector<LaneInput> in;
            for (int l = 0; l < count; ++l) in.push_back(randomLane(m, static_cast<Kind>(kindOf(rng)), planeStrain, rng));
            // Plane-strain lanes in a general batch, and in a plane-strain one (every other time).
            const bool planeStrainBatch = planeStrain && trial % 4 == 0;
            checkBatch(m, nm.hardening(), in, trial % 3 == 0, planeStrainBatch, counts,
                       nm.name + ", batch " + std::to_string(trial) +
                           (planeStrainBatch ? " (a plane-strain batch)" : planeStrain ? " (plane strain)" : " (3D)"));
        }
        // Every kind of step occurred (else the comparison above proves little).
        std::cout << "[ " << nm.name << " ] " << counts.lanes << " lanes: " << counts.elastic << " elastic, " << counts.cone
                  << " cone, " << counts.apex << " apex, " << counts.cutoff << " cut-off\n";
        EXPECT_GT(counts.elastic, counts.lanes / 10) << nm.name;
        EXPECT_GT(counts.cone, counts.lanes / 10) << nm.name;
        // (A cut-off below the apex c cot(phi) leaves no apex to return to.)
        if (std::isfinite(nm.parameters.tensionCutoff)) EXPECT_GT(counts.cutoff, counts.lanes / 20) << nm.name;
        else EXPECT_GT(counts.apex, counts.lanes / 20) << nm.name;
    }
}

TEST(DruckerPragerBatch, PathsOfManyStepsStayWithTheScalarUpdate)
{
    // A full batch of bonds (16 lanes) driven through 400 steps of random loading (shear,
    // compression, extension): the batch and the scalar update side by side. With softening every
    // lane stays bit-identical; without hardening the round-off of the closed-form returns does not
    // grow (a return mapping is non-expansive), so 1e-11 of the stress scale after 400 steps bounds
    // it with room.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (const auto& nm : models()) {
        const DruckerPrager m(nm.parameters);
        BatchArrays<L> batch;
        batch.count = L;
        const int nq = m.nInternalVariables();
        std::vector<std::vector<double>> qRef(L, freshState(m));
        std::vector<double> qBatch(static_cast<std::size_t>(nq) * L);
        for (int l = 0; l < L; ++l)
            for (int i = 0; i < nq; ++i) qBatch[i * L + l] = qRef[l][i];
        batch.q = qBatch.data();
        batch.qStride = L;
        std::vector<Eigen::Matrix3d> ref(L, -5e4 * Eigen::Matrix3d::Identity());
        for (int l = 0; l < L; ++l) {
            for (int k = 0; k < 6; ++k) batch.stress[k][l] = ref[l](row[k], col[k]);
        }
        int plasticSteps = 0;
        for (int step = 0; step < 400; ++step) {
            for (int l = 0; l < L; ++l) {
                Eigen::Matrix3d de = randomSymmetric(rng, 2e-4);
                de += 1e-4 * u(rng) * Eigen::Matrix3d::Identity();
                if (l % 2 == 0) de(2, 2) = de(0, 2) = de(2, 0) = de(1, 2) = de(2, 1) = 0.0;
                for (int k = 0; k < 6; ++k) batch.strainIncrement[k][l] = de(row[k], col[k]);
                const Eigen::Matrix3d trial =
                    ref[l] + fromVoigtStress(hookeStiffness(nm.parameters.E, nm.parameters.nu) * toVoigtStrain(de));
                m.integrate(de, ref[l], qRef[l].data());
                plasticSteps += (ref[l] - trial).norm() > 1e-6 * trial.norm() ? 1 : 0; // returned (cone, apex or cut-off)
            }
            m.integrate(batch.view());
        }
        EXPECT_GT(plasticSteps, 8 * 400 / 10) << nm.name << ": the paths should yield in a tenth of the steps at least";
        for (int l = 0; l < L; ++l) {
            const double scale = ref[l].cwiseAbs().maxCoeff() + nm.parameters.cohesion + 1.0;
            for (int k = 0; k < 6; ++k) {
                if (nm.hardening()) EXPECT_EQ(batch.stress[k][l], ref[l](row[k], col[k])) << nm.name << ", lane " << l;
                else EXPECT_NEAR(batch.stress[k][l], ref[l](row[k], col[k]), 1e-11 * scale) << nm.name << ", lane " << l;
            }
            for (int i = 0; i < nq; ++i) {
                if (nm.hardening() || i != DruckerPrager::equivalentPlasticStrain) {
                    EXPECT_EQ(qBatch[i * L + l], qRef[l][i]) << nm.name << ", lane " << l << ", variable " << i;
                } else {
                    EXPECT_NEAR(qBatch[i * L + l], qRef[l][i], 1e-11 * (scale / (2 * m.shearModulus()) + qRef[l][i]))
                        << nm.name << ", lane " << l;
                }
            }
        }
    }
}

TEST(DruckerPragerBatch, AnyBatchWidthIsTheKernelsChoice)
{
    // The batch width is the caller's: 32 lanes (27 of them bonds) give exactly what the same
    // bonds give in blocks of 16 (16 + 11), and a width that is not a multiple of 16 (24) goes
    // through the scalar update, bit for bit.
    const DruckerPrager m(soilParameters(5e3, 15, 0, -1));
    std::mt19937 rng(3);
    const int count = 27, nq = m.nInternalVariables();
    std::vector<LaneInput> in;
    for (int l = 0; l < count; ++l) in.push_back(randomLane(m, static_cast<Kind>(l % 4), l % 2 == 0, rng));
    auto fill = [&](auto& batch, int first, int n, std::vector<double>& q, std::size_t stride) {
        batch.count = n;
        q.assign(nq * stride, 0.0);
        for (int l = 0; l < static_cast<int>(stride); ++l) {
            const LaneInput& lane = in[first + std::min(l, n - 1)]; // lanes past n: a copy of a bond's state
            for (int k = 0; k < 6; ++k) {
                batch.stress[k][l] = lane.stress(row[k], col[k]);
                batch.strainIncrement[k][l] = lane.strain(row[k], col[k]);
            }
            for (int i = 0; i < nq; ++i) q[i * stride + l] = lane.q[i];
        }
        batch.q = q.data();
        batch.qStride = stride;
    };
    BatchArrays<32> wide;
    BatchArrays<16> first, second;
    BatchArrays<24> odd;
    std::vector<double> qWide, qFirst, qSecond, qOdd;
    fill(wide, 0, count, qWide, 32);
    fill(first, 0, 16, qFirst, 16);
    fill(second, 16, count - 16, qSecond, 16);
    fill(odd, 0, 24, qOdd, 24);
    m.integrate(wide.view());
    m.integrate(first.view());
    m.integrate(second.view());
    m.integrate(odd.view());
    for (int l = 0; l < count; ++l) {
        const auto& block = l < 16 ? first : second;
        const std::vector<double>& qBlock = l < 16 ? qFirst : qSecond;
        const int c = l % 16;
        for (int k = 0; k < 6; ++k) EXPECT_EQ(wide.stress[k][l], block.stress[k][c]) << "lane " << l << ", row " << k;
        for (int i = 0; i < nq; ++i) EXPECT_EQ(qWide[i * 32 + l], qBlock[i * 16 + c]) << "lane " << l << ", variable " << i;
        if (l >= 24) continue;
        Eigen::Matrix3d sigma = in[l].stress;
        std::vector<double> q = in[l].q;
        m.integrate(in[l].strain, sigma, q.data());
        for (int k = 0; k < 6; ++k) EXPECT_EQ(odd.stress[k][l], 0.5 * (sigma(row[k], col[k]) + sigma(col[k], row[k]))) << "lane " << l;
        for (int i = 0; i < nq; ++i) EXPECT_EQ(qOdd[i * 24 + l], q[i]) << "lane " << l << ", variable " << i;
    }
}
