// Consistency of the hardening laws: the dilation angle never exceeds the friction angle (refused in
// the dictionary where the end values disagree, clamped on the way), and cohesion softening steep
// enough to make the local return non-unique is refused, at the limit written here from eq. 34's
// denominator with the textbook coefficients (Support.hpp), not from the model; and the header's
// conversion of the paper's moduli (Hc, Hphi) reproduces the paper's eq. 36 on a small step.

#include "Support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>

using namespace periSlide;
using namespace periSlide::test;

namespace {

const std::string base = "model druckerPrager; rho 2000; E 30e6; nu 0.25; cohesion 1e4; beta -1; ";

// The error must be an InputError naming the key and the dictionary's line.
void expectInputError(const std::string& text, const std::string& key)
{
    try {
        ConstitutiveModelRegistry::New(Dictionary::parse(text, "materialProperties"));
        ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("materialProperties:1"), std::string::npos) << e.what();
    }
}

DruckerPrager::Parameters soil(double phi, double psi)
{
    DruckerPrager::Parameters p;
    p.rho = 2000;
    p.E = 30e6;
    p.nu = 0.25;
    p.cohesion = 1e4;
    p.frictionAngle = phi;
    p.dilationAngle = psi;
    p.beta = -1;
    return p;
}

std::string number(double x)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    return buffer;
}

// -(2 G + K B(phi) B(psi)) / (sqrt(2/3) A(phi)): below it eq. 34's denominator (in the modulus per
// unit equivalent plastic strain) is negative.
double softeningLimit(double phi, double psi, double beta)
{
    const double E = 30e6, nu = 0.25, K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu));
    const double A = std::sqrt(2.0) * xiCoefficient(phi * degree, beta);
    const double B = std::sqrt(2.0) * etaCoefficient(phi * degree, beta);
    const double Bpsi = std::sqrt(2.0) * etaCoefficient(psi * degree, beta);
    return -(2 * G + K * B * Bpsi) / (std::sqrt(2.0 / 3.0) * A);
}

} // namespace

TEST(DruckerPragerStrength, DilationTendingBeyondFrictionIsAnInputError)
{
    // psi hardens to 20 degrees while phi softens to 15.
    expectInputError(base + "frictionAngle 30; dilationAngle 10; Hphi -500; residualFrictionAngle 15; "
                            "Hpsi 100; residualDilationAngle 20;",
                     "residualDilationAngle");
    // psi stays at 20 while phi softens to 15.
    expectInputError(base + "frictionAngle 30; dilationAngle 20; Hphi -500; residualFrictionAngle 15;",
                     "residualFrictionAngle");
    // The same through the parameter constructor.
    auto p = soil(30, 20);
    p.Hphi = -500;
    p.residualFrictionAngle = 15;
    EXPECT_THROW(DruckerPrager{p}, Error);
    // Consistent end values are accepted.
    EXPECT_NO_THROW(ConstitutiveModelRegistry::New(Dictionary::parse(
        base + "frictionAngle 30; dilationAngle 20; Hphi -500; residualFrictionAngle 15; Hpsi -100; "
               "residualDilationAngle 5;",
        "materialProperties")));
}

// phi softens faster than psi: phi = 30 - 1000 epsBar (to 15), psi = 20 - epsBar (to 0); they meet
// at epsBar = 10/999. Beyond it psi = phi, and the flow of a return uses B(phi) for the volumetric part.
TEST(DruckerPragerStrength, DilationIsClampedToFrictionOnTheWay)
{
    auto par = soil(30, 20);
    par.Hphi = -1000;
    par.residualFrictionAngle = 15;
    par.Hpsi = -1;
    par.residualDilationAngle = 0;
    const DruckerPrager model(par);
    std::vector<double> q(model.nInternalVariables());
    model.initialiseInternalVariables(q.data());

    const double meet = 10.0 / 999.0;
    for (const double epsBar : {0.5 * meet, 0.999 * meet, 1.001 * meet, 0.012, 0.05}) {
        const double phi = std::max(30 - 1000 * epsBar, 15.0);
        const double psi = std::min(20 - epsBar, phi);
        const auto strength = model.strengthAt(q.data(), epsBar);
        EXPECT_NEAR(strength[1], phi, 1e-12 * phi);
        EXPECT_NEAR(strength[2], psi, 1e-12 * psi) << "epsBar " << epsBar;
    }
    // A per-bond psi0 above phi0 is clamped too.
    std::vector<double> strong(model.nInternalVariables());
    model.setInitialStrength(strong.data(), 1e4, 25, 28);
    EXPECT_EQ(model.strengthAt(strong.data(), 0.0)[2], 25.0);

    // Plastic steps starting before the meeting point and ending beyond it (the clamp inside the
    // Newton iteration) and starting after it: f = 0 at the end strength and the plastic strain is
    // dgamma (n + B(psi)/3 I) with psi = min(psi_law, phi) at the end.
    for (const double epsBarStart : {0.9 * meet, 0.02}) {
        std::vector<double> qs = q;
        qs[DruckerPrager::equivalentPlasticStrain] = epsBarStart;
        const auto s0 = model.strengthAt(qs.data(), epsBarStart);
        const double A0 = std::sqrt(2.0) * xiCoefficient(s0[1] * degree, -1);
        const double B0 = std::sqrt(2.0) * etaCoefficient(s0[1] * degree, -1);
        const double p0 = -5e4;
        // Start on the yield surface (deviator along diag(1, -1, 0)), shear further.
        Eigen::Matrix3d start = p0 * Eigen::Matrix3d::Identity();
        const double sNorm = A0 * s0[0] - B0 * p0;
        start(0, 0) += sNorm / std::sqrt(2.0);
        start(1, 1) -= sNorm / std::sqrt(2.0);
        Eigen::Matrix3d de = Eigen::Matrix3d::Zero();
        de(0, 0) = 2e-3;
        de(1, 1) = -2e-3;
        Eigen::Matrix3d stress = start;
        model.integrate(de, stress, qs.data());

        const double epsBar = qs[DruckerPrager::equivalentPlasticStrain];
        if (epsBarStart < meet) {
            ASSERT_GT(epsBar, meet) << "the step must cross the meeting point";
        }
        const double phi = std::max(30 - 1000 * epsBar, 15.0);
        const double psi = std::min(20 - epsBar, phi);
        EXPECT_NEAR(qs[DruckerPrager::dilationAngle], psi, 1e-12 * psi);
        const double scale = stress.norm();
        // Tolerance: round-off of the returned stress (~1e5 Pa) times 1e-11.
        EXPECT_NEAR(std::sqrt(2.0) * textbookYield(stress, par.cohesion, phi, -1), 0.0, 1e-11 * scale);
        const Eigen::Matrix3d plastic = de - elasticStrain(par.E, par.nu, stress - start);
        const Eigen::Matrix3d s = deviator(stress);
        const double dgamma = std::sqrt(1.5) * (epsBar - epsBarStart);
        const Eigen::Matrix3d flow = dgamma * (s / s.norm() + std::sqrt(2.0) * etaCoefficient(psi * degree, -1) / 3.0 *
                                                                  Eigen::Matrix3d::Identity());
        // Tolerance: plastic strain ~1e-3 from differences through the compliance (~1e-13 absolute).
        EXPECT_LT((plastic - flow).norm(), 1e-10 * plastic.norm() + 1e-12) << "start epsBar " << epsBarStart;
    }
}

TEST(DruckerPragerStrength, TooSteepCohesionSofteningIsRefused)
{
    // phi, psi constant: the limit is one number. Just beyond it: refused; just inside: accepted, and
    // the return is eq. 34's closed form with its small positive denominator.
    const double limit = softeningLimit(30, 10, -1);
    const std::string angles = "frictionAngle 30; dilationAngle 10; residualCohesion 0; ";
    expectInputError(base + angles + "Hc " + number(1.01 * limit) + ";", "Hc");
    auto p = soil(30, 10);
    p.Hc = 1.01 * limit;
    EXPECT_THROW(DruckerPrager{p}, Error);

    p.Hc = 0.99 * limit;
    const DruckerPrager model(p);
    std::vector<double> q(model.nInternalVariables());
    model.initialiseInternalVariables(q.data());
    const double E = 30e6, nu = 0.25, K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu));
    const double A = std::sqrt(2.0) * xiCoefficient(30 * degree, -1), B = std::sqrt(2.0) * etaCoefficient(30 * degree, -1);
    const double Bpsi = std::sqrt(2.0) * etaCoefficient(10 * degree, -1);
    const Eigen::Matrix3d start = -5e4 * Eigen::Matrix3d::Identity();
    Eigen::Matrix3d de = Eigen::Matrix3d::Zero();
    const double sYield = A * 1e4 + B * 5e4;     // ||s|| at yield, p = -5e4
    de(0, 1) = de(1, 0) = 1.001 * sYield / (2 * G * std::sqrt(2.0)); // f_trial = 0.1 % of the strength
    const double fTrial = 0.001 * sYield;
    const double dgamma = fTrial / (2 * G + K * B * Bpsi + std::sqrt(2.0 / 3.0) * A * p.Hc);
    Eigen::Matrix3d stress = start;
    model.integrate(de, stress, q.data());
    // Tolerance: the denominator is 1 % of its elastic value, so round-off of f_trial (1e-16 of 1e5 Pa)
    // is amplified 100x; 1e-9 relative is far above that and far below any other root.
    EXPECT_NEAR(q[DruckerPrager::equivalentPlasticStrain], std::sqrt(2.0 / 3.0) * dgamma, 1e-9 * dgamma);

    // phi softening from 30 to 20 degrees (psi 0): A(phi) grows as phi falls (beta = -1), so the limit at
    // phi0 alone is too lenient; a value between the limits at 30 and 20 degrees must be refused.
    const double at30 = softeningLimit(30, 0, -1), at20 = softeningLimit(20, 0, -1);
    ASSERT_LT(at30, at20) << "the test needs the limit to tighten as phi softens";
    const std::string softening = "frictionAngle 30; dilationAngle 0; Hphi -200; residualFrictionAngle 20; "
                                  "residualCohesion 0; ";
    expectInputError(base + softening + "Hc " + number(0.5 * (at30 + at20)) + ";", "Hc");
    // The worst phi in [20, 30] (written here by brute force over a fine grid): just inside it, accepted.
    double worst = -std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 10000; ++i) worst = std::max(worst, softeningLimit(20 + i * 1e-3, 0, -1));
    EXPECT_NO_THROW(ConstitutiveModelRegistry::New(
        Dictionary::parse(base + softening + "Hc " + number(0.99 * worst) + ";", "materialProperties")));
    expectInputError(base + softening + "Hc " + number(1.001 * worst) + ";", "Hc");
}

// The header's conversion from the paper's moduli (eq. 25, 29, 36: Delta q = Delta gamma H h with
// h^c = A, h^phi = dA/dphi c - dB/dphi p, phi in radians) to the moduli per unit equivalent plastic
// strain used here: Hc = sqrt(3/2) A Hc_paper, Hphi = sqrt(3/2) Hphi_paper h^phi 180/pi. A small plastic
// step in simple shear (psi = 0: p stays put) must change c and phi as eq. 36 does with the paper's
// moduli, Delta gamma measured from the plastic strain (||dev d eps^p|| = Delta gamma, eq. 24) and the
// derivatives of A and B taken by central differences of the textbook coefficients.
TEST(DruckerPragerStrength, ConvertedPaperModuliReproduceEquation36)
{
    const double c0 = 1e4, phi0 = 30, p0 = -5e4, beta = -1;
    const double HcPaper = -1e5, HphiPaper = -1e-5; // Pa (h^c = A is dimensionless), rad^2 / Pa (eq. 23)
    auto A = [&](double phiDeg) { return std::sqrt(2.0) * xiCoefficient(phiDeg * degree, beta); };
    auto B = [&](double phiDeg) { return std::sqrt(2.0) * etaCoefficient(phiDeg * degree, beta); };
    const double h = 1e-4; // degrees
    const double dA = (A(phi0 + h) - A(phi0 - h)) / (2 * h * degree), dB = (B(phi0 + h) - B(phi0 - h)) / (2 * h * degree);
    const double hPhi = dA * c0 - dB * p0; // eq. 29, per radian

    auto par = soil(phi0, 0);
    par.Hc = std::sqrt(1.5) * A(phi0) * HcPaper;
    par.residualCohesion = 0;
    par.Hphi = std::sqrt(1.5) * HphiPaper * hPhi / degree;
    par.residualFrictionAngle = 5;
    const DruckerPrager model(par);
    std::vector<double> q(model.nInternalVariables());
    model.initialiseInternalVariables(q.data());

    Eigen::Matrix3d start = p0 * Eigen::Matrix3d::Identity();
    const double sYield = A(phi0) * c0 - B(phi0) * p0;
    start(0, 1) = start(1, 0) = sYield / std::sqrt(2.0); // on the yield surface
    const double G = par.E / (2 * (1 + par.nu));
    Eigen::Matrix3d de = Eigen::Matrix3d::Zero();
    de(0, 1) = de(1, 0) = 1e-5 * sYield / (2 * G * std::sqrt(2.0)) + 1e-5 / std::sqrt(2.0);
    Eigen::Matrix3d stress = start;
    model.integrate(de, stress, q.data());

    const Eigen::Matrix3d plastic = de - elasticStrain(par.E, par.nu, stress - start);
    const double dgamma = deviator(plastic).norm();
    ASSERT_GT(dgamma, 1e-6);
    // Tolerance 1e-4 relative: eq. 36 is explicit (h at the start), the step moves phi by ~1e-5 rad, so
    // h and A change by ~1e-5 relative; round-off of the plastic strain is ~1e-8 relative.
    const double dcPaper = dgamma * HcPaper * A(phi0);
    const double dphiPaper = dgamma * HphiPaper * hPhi / degree;
    EXPECT_NEAR(q[DruckerPrager::cohesion] - c0, dcPaper, 1e-4 * std::abs(dcPaper));
    EXPECT_NEAR(q[DruckerPrager::frictionAngle] - phi0, dphiPaper, 1e-4 * std::abs(dphiPaper));
    std::cout << "dgamma " << dgamma << ": dc " << q[DruckerPrager::cohesion] - c0 << " Pa (eq. 36: " << dcPaper
              << "), dphi " << q[DruckerPrager::frictionAngle] - phi0 << " deg (eq. 36: " << dphiPaper << ")\n";
}

// `cone planeStrain` has no beta (beta places a cone between the corners), and cone is one of two words.
TEST(DruckerPragerStrength, PlaneStrainConeWithBetaOrAnUnknownConeIsAnInputError)
{
    const std::string soil = "model druckerPrager; rho 2000; E 30e6; nu 0.25; cohesion 1e4; frictionAngle 20; dilationAngle 5; ";
    expectInputError(soil + "cone planeStrain; beta 1;", "beta");
    expectInputError(soil + "cone innerCorners;", "cone");
    EXPECT_NO_THROW(ConstitutiveModelRegistry::New(Dictionary::parse(soil + "cone planeStrain;", "materialProperties")));
}
