#pragma once
// Non-associative Drucker-Prager elastoplasticity with linear hardening/softening of c, phi and psi
// (method paper, section 2.4, eq. 18-36), integrated per bond by an elastic predictor and an
// implicit (backward-Euler) plastic corrector with return to the cone or to its apex.
//
// SIGN CONVENTION (the one place it is stated; test DruckerPrager.SignConvention... in
// tests/druckerPrager checks it):
//   stress is positive in TENSION, and p = tr(sigma)/3 is the mean stress, also positive in tension
//   (so p < 0 under compression; a soil at rest has p < 0). Strain is positive in extension.
//   With this sign the paper's yield function (eq. 18) strengthens the soil under compression:
//   f = ||s|| - (A c - B p) and -B p > 0 when p < 0. (The paper calls p' the "mean hydrostatic
//   pressure"; its eq. 18 only makes sense with p' = tr(sigma')/3 tension positive, Borja's convention.)
//
// YIELD FUNCTION AND PLASTIC POTENTIAL (eq. 18-19), s = sigma - p I, ||s|| = sqrt(s:s):
//   f = ||s|| - (A(phi) c - B(phi) p),      g = ||s|| + B(psi) p  (+ a constant)
//   A(x) = 2 sqrt(6) cos x / (3 + beta sin x),   B(x) = 2 sqrt(6) sin x / (3 + beta sin x),  -1 <= beta <= 1.
// The paper prints "3 + beta cos" in the denominator of B; that is a typo: only with the same
// denominator for A and B does the cone pass through Mohr-Coulomb corners. With the forms above
// (the Drucker-Prager approximations of Mohr-Coulomb in de Souza Neto, Peric & Owen, Computational
// Methods for Plasticity, 2008, ch. 6, sqrt(J2) + eta p - xi c, written for ||s|| = sqrt(2 J2)):
//   beta = -1: the cone passes through the TRIAXIAL COMPRESSION corners of Mohr-Coulomb (outer cone):
//              sigma_1 = sigma_2 > sigma_3 (tension positive) fails at the MC strength;
//   beta = +1: the cone passes through the TRIAXIAL EXTENSION corners (inner cone):
//              sigma_1 > sigma_2 = sigma_3 fails at the MC strength;
//   |beta| < 1: a cone between the two. The paper states the same correspondence (TE for beta = 1,
//   TC for beta = -1). Both corners are tested against the MC strengths in closed form.
// CONE. `cone corners;` (the default) is the family above, for beta. `cone planeStrain;` is instead the
// cone whose PLANE-STRAIN collapse is Mohr-Coulomb's, the match finite-element slope codes use
// (de Souza Neto et al. 2008, sec. 6.4; for associated flow their eq. 6.122, the "plane strain match"):
// at collapse in plane strain the total and the elastic strain rates out of the plane vanish, so
// d eps^p_zz = 0: n_zz = -B_g/3 (B_g the potential's B), which fixes s_zz = -b ||s||, b = B_g / 3, and
// ||s|| = R sqrt(2 / (1 - 3 b^2 / 2)) with R = (sigma_1 - sigma_3) / 2 the in-plane radius. Mohr-Coulomb
// in the plane, R = c cos(phi) - p_in sin(phi) with p_in = (sigma_1 + sigma_3)/2 = p + b ||s|| / 2, then
// is f = 0 with
//   A = k cos(phi),  B = k sin(phi),  k = r / (1 + r b sin(phi) / 2),  r = sqrt(2 / (1 - 3 b^2 / 2)),
// and the potential's B_g(psi) = sin(psi) sqrt(6 / (3 + sin^2 psi)), which gives the plane-strain
// dilatancy d eps_v / (d eps_1 - d eps_3) = sin(psi) of Mohr-Coulomb. (psi = 0: A = sqrt(2) cos(phi),
// B = sqrt(2) sin(phi), i.e. sqrt(J2) = c cos(phi) - p sin(phi); psi = phi: de Souza Neto's eq. 6.122.)
// b is taken at the dictionary's psi0: with psi softening or a per-particle psi the cone stays the one
// matched for psi0 (k changes by 1.4 % between psi = 0 and 9 degrees at phi = 20). Use it in 2D
// (plane strain) models; in 3D the corners are the consistent choice. Tested against the plane-strain
// Mohr-Coulomb strength and dilatancy of a material point driven to steady plastic flow.
// Flow rule (eq. 24): d eps^p = d gamma dg/dsigma = d gamma (n + B(psi)/3 I), n = s/||s||.
//
// HARDENING / SOFTENING. The brief of this project asks for moduli "per unit equivalent plastic
// strain", and that is what is implemented (instead of the paper's eq. 25-29, whose rate of phi and
// psi is Delta gamma H (dA/dphi c - dB/dphi p), a modulus with stress-dependent units; the paper's
// closed-form eq. 34 only holds for the cohesion anyway):
//   equivalent plastic strain  epsBar = integral of sqrt(2/3) ||dev d eps^p||,  so d epsBar = sqrt(2/3) d gamma
//     (the von Mises equivalent of the deviatoric plastic strain: it equals the axial plastic strain of
//      an isochoric uniaxial test; it is the "plastic strain" the solver writes);
//   c(epsBar)   = c0   + Hc   epsBar,   bounded by residualCohesion
//   phi(epsBar) = phi0 + Hphi epsBar,   bounded by residualFrictionAngle
//   psi(epsBar) = psi0 + Hpsi epsBar,   bounded by residualDilationAngle
// The residual is the value the property tends to: a lower bound when H < 0 (softening), an upper
// bound when H > 0 (hardening). A bond whose own initial value already lies beyond the residual (a
// random cohesion field can do that) keeps its initial value: the bound never pushes a value back.
// DILATION NEVER EXCEEDS FRICTION: strengthAt returns psi = min(psi(epsBar), phi(epsBar)). The
// dictionary must end consistent (the value psi tends to <= the value phi tends to, an InputError at
// residualDilationAngle, or at residualFrictionAngle when Hpsi = 0); the clamp covers the way there
// (a phi that softens faster than psi) and per-bond initial values with psi0 > phi0.
// Relation to the paper's moduli (eq. 25, 29 and 36: Delta q = Delta gamma H h, d epsBar = sqrt(2/3) d gamma):
//   Hc   = sqrt(3/2) A(phi) Hc_paper                                         (h^c = A; Pa -> Pa)
//   Hphi = sqrt(3/2) Hphi_paper (dA/dphi c - dB/dphi p)       * 180/pi       (h^phi of eq. 29)
//   Hpsi = sqrt(3/2) Hpsi_paper (dA/dpsi c - dB/dpsi p)       * 180/pi       (h^psi of eq. 29)
// (angles in radians inside the brackets, the 180/pi turns them into the degrees used here). The
// last two depend on the stress and the cohesion, so a paper's constant Hphi, Hpsi correspond to a
// constant modulus here only at one state: convert at a representative c and p (e.g. the initial
// mean stress of the slope) and expect the paper's rates to differ elsewhere.
// UNIQUENESS UNDER SOFTENING: the scalar consistency equation decreases monotonically in Delta gamma
// (one solution) only while 2 mu + K B(phi) B(psi) + sqrt(2/3) A(phi) Hc > 0 (eq. 34's denominator
// 2 mu + K B B + Hc_paper A^2 > 0). A more negative Hc is refused (InputError at Hc, with the limit),
// the limit taken at the worst phi in [phi0, phi_r] and the smallest psi. Softening of phi under
// compression lowers that slope further by a stress-dependent amount; that is not checked.
// With linear hardening of c alone (phi, psi constant) the return is exact in one step (the closed
// form of eq. 34 with Hc (A)^2 replaced by sqrt(2/3) Hc A); with phi or psi varying it is solved by a
// bracketed Newton iteration on the scalar Delta gamma to round-off.
//
// REGULARISED SOFTENING (`softeningDisplacement u_r;`, m, optional `softeningBandWidth n;`, default 2):
// the residual strength (residualCohesion, residualFrictionAngle, residualDilationAngle: each
// optional, at least one, the others keep their initial value) is reached after a plastic shear
// displacement u_r across a shear band of width w = n delta, delta the peridynamic horizon, which the
// solver passes to regularise() before the first step. A band of width w sheared by u carries the
// plastic shear strain gamma = u / w, whose equivalent plastic strain (simple shear) is
// epsBar = gamma / sqrt(3); so the moduli are
//   H_x = (x_r - x_0) sqrt(3) w / u_r          (x = c, phi, psi, with x_0 the dictionary's value).
// This is the crack-band regularisation (Bazant & Oh 1983; for shear bands Pietruszczak & Mroz 1981)
// with the band tied to the horizon, where peridynamics localises a band: the dissipation per unit
// band length, (c_0 - c_r) u_r / 2 for the cohesion, is then the same at every spacing with a fixed
// horizon factor, where a modulus per unit strain would dissipate less and less as the band thins with
// dx. The moduli are computed with the dictionary's values: a bond with its own initial cohesion (a
// random field) keeps the modulus and reaches c_r after u_r (c0_bond - c_r) / (c0 - c_r). Excludes Hc, Hphi, Hpsi. A u_r so small that the return is no longer unique (UNIQUENESS) is an
// error of regularise() naming the key and the smallest u_r allowed.
//
// NONLOCAL SOFTENING (`nonlocalSoftening { averaging family; weight m; }`, optional, with a softening):
// the strength is a function of the over-nonlocal variable of Vermeer & Brinkgreve (1994) (Galavi &
// Schweiger 2010 for Mohr-Coulomb softening), instead of the bond's own epsBar:
//   epsBar* = (1 - m) epsBar + m <epsBar>_delta,
// <epsBar>_delta the family average, with the case's influence function, of the particles' epsBar
// (each the mean over its intact bonds). m = 1 is the plain nonlocal average, m > 1 (2 is usual)
// over-nonlocal: the local part then hardens, which keeps the band from narrowing to one spacing.
// The average is explicit: the solver computes it once per step from the previous step's values
// (nonlocalVariable()) and stores m (<epsBar> - epsBar) per bond in the internal variable
// nonlocalShift, so that the strength in the step is strengthAt(epsBar + shift), the step's own
// increment of epsBar entering as in the local model (the return and its uniqueness unchanged); at
// the start of every step epsBar + shift is epsBar* exactly. epsBar* is bounded below by 0 (the
// strength is never raised above its initial value). equivalentPlasticStrain stays the bond's own.
//
// APEX. When the trial stress lies beyond the apex of the cone (the cone return would need
// ||s|| < 0: cohesionless sand in extension, any soil under enough mean tension), the stress returns
// to the apex: s = 0, p = A c / B (zero for c = 0). The deviatoric plastic strain is then the whole
// deviatoric trial strain s_tr/(2 mu) (which gives Delta epsBar), and the volumetric plastic strain is
// what brings p to the apex. For psi > 0 that flow lies in the cone of normals of g at its apex (the
// volumetric part exceeds B(psi) times the deviatoric one exactly when the trial lies beyond the apex);
// for psi = 0 no normal of g has a volumetric part, and the apex acts as a tension cut-off in mean
// stress (the apex return of de Souza Neto et al., sec. 8.3, with epsBar counting the deviatoric
// plastic strain only). Pure mean tension adds no equivalent plastic strain, so it does not soften
// c: breaking such bonds is the job of the critical stretch (eq. 16-17).
//
// TENSION CUT-OFF (optional, `tensionCutoff T;`, Pa, T >= 0): the mean stress p may not exceed T.
// Useful where T < c cot(phi), the apex: a cohesive soil then carries less mean tension than the cone
// allows. A trial state with p_tr > T is returned to p = T with its deviator kept (the plane alone,
// volumetric plastic strain only, no equivalent plastic strain), or, where the cone is violated too,
// to the corner of plane and cone: p = T and ||s|| = A c - B T, the deviator scaled along n.
// Without the key there is no cut-off other than the apex itself.
//
// PLANE STRAIN keeps sigma_zz: the model works on full 3x3 tensors; a plane-strain strain increment
// simply has zero zz, xz and yz components, and sigma_zz follows from the elastic and plastic parts.
//
// INTERNAL VARIABLES per bond (nInternalVariables() = 7, 8 with nonlocalSoftening; names as in
// internalVariableNames()):
//   0 initialCohesion (Pa)        1 initialFrictionAngle (deg)   2 initialDilationAngle (deg)
//   3 equivalentPlasticStrain (-) 4 cohesion (Pa)                5 frictionAngle (deg)
//   6 dilationAngle (deg)         7 nonlocalShift (-, with nonlocalSoftening: m (<epsBar> - epsBar))
// The initial strength c0, phi0, psi0 is an internal variable so that a solver can set it per bond
// from per-particle fields (the random cohesion field of setCohesionField, 0/cohesion): after
// initialiseInternalVariables(q) (the uniform values of constant/materialProperties), either call
// setInitialStrength(q, c0, phi0, psi0) for the bond, or - knowing nothing of this model - write the
// field's value into q[i] where internalVariableNames()[i] == "initialCohesion" (the field's name
// with "initial" prepended; e.g. the mean of the bond's two particles' values, or its own
// particle's). The strength used in each step is recomputed from 0-3 (strengthAt), so setting the
// initial value alone is enough; 4-6 are the current, hardened values (written at every step),
// stored for output only.
// Angles are kept in degrees, as in constant/materialProperties.
//
// constant/materialProperties:
//     model          druckerPrager;
//     rho            2500;       // kg/m^3
//     E              30e6;       // Pa
//     nu             0.25;
//     cohesion       5e3;        // Pa (c0; overridden per bond by a cohesion field)
//     frictionAngle  15;         // degrees (phi0)
//     dilationAngle  0;          // degrees (psi0 <= phi0; psi never exceeds phi)
//     cone           corners;    // corners (default, with beta) | planeStrain (see CONE; no beta then)
//     beta           -1;         // -1: MC triaxial-compression corners, +1: extension corners
//     Hc             0;          // Pa per unit equivalent plastic strain        (optional, default 0;
//                                 //  Hc > -(2 mu + K B B(psi)) / (sqrt(2/3) A), see UNIQUENESS)
//     Hphi           0;          // degrees per unit equivalent plastic strain   (optional, default 0)
//     Hpsi           0;          // degrees per unit equivalent plastic strain   (optional, default 0)
//     residualCohesion       1e3; // Pa, required when Hc != 0
//     residualFrictionAngle  10;  // degrees, required when Hphi != 0
//     residualDilationAngle  0;   // degrees, required when Hpsi != 0 (<= the phi the soil tends to)
//     tensionCutoff          0;   // Pa, largest mean stress (optional, default: none)
//     softeningDisplacement  0.1; // m: softening per unit displacement across a band of
//     softeningBandWidth     2;   //  softeningBandWidth horizons, to the residual values above (no Hc, Hphi, Hpsi)
//     nonlocalSoftening { averaging family; weight 2; }   // optional: see NONLOCAL SOFTENING

#include "constitutive/ConstitutiveModel.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace periSlide {

class DruckerPrager : public ConstitutiveModel {
public:
    /// Which Drucker-Prager cone stands for Mohr-Coulomb (see CONE above).
    enum class Cone { corners, planeStrain };
    struct Parameters {
        double rho = 0, E = 0, nu = 0;
        double cohesion = 0;      // Pa
        double frictionAngle = 0; // degrees
        double dilationAngle = 0; // degrees
        Cone cone = Cone::corners;
        double beta = -1;         // cone corners only
        double Hc = 0, Hphi = 0, Hpsi = 0; // per unit equivalent plastic strain (Pa, deg, deg)
        double residualCohesion = 0, residualFrictionAngle = 0, residualDilationAngle = 0;
        double tensionCutoff = std::numeric_limits<double>::infinity(); // largest mean stress p (Pa)
        // Regularised softening (see REGULARISED SOFTENING): > 0 when given per unit displacement.
        double softeningDisplacement = 0; // m of plastic shear displacement across the band
        double softeningBandWidth = 2;    // the band's width in horizons
        // Over-nonlocal softening (see NONLOCAL SOFTENING): the weight m of the family average, 0 = local.
        double nonlocalWeight = 0;
    };

    /// Indices into a bond's internal variables q.
    enum Variable : int {
        initialCohesion = 0,
        initialFrictionAngle,
        initialDilationAngle,
        equivalentPlasticStrain,
        cohesion,
        frictionAngle,
        dilationAngle,
        nVariables,
        nonlocalShift = nVariables // with nonlocalSoftening only: m (<epsBar>_delta - epsBar), set by the solver
    };

    /// Throws Error on inconsistent parameters.
    explicit DruckerPrager(const Parameters& parameters);
    /// Reads constant/materialProperties (keys above); bad values are InputErrors at the value.
    explicit DruckerPrager(const Dictionary& dict);

    std::string type() const override { return "druckerPrager"; }
    double density() const override { return par_.rho; }
    double bulkModulus() const override { return K_; }
    double shearModulus() const override { return mu_; }
    const Parameters& parameters() const { return par_; }

    int nInternalVariables() const override { return nVariables + (par_.nonlocalWeight > 0 ? 1 : 0); }
    std::vector<std::string> internalVariableNames() const override;
    /// The uniform initial strength of the dictionary, zero plastic strain.
    void initialiseInternalVariables(InternalVariables q) const override;
    /// Override one bond's initial strength (c0 in Pa, angles in degrees) and reset its plastic state.
    void setInitialStrength(InternalVariables q, double c0, double phi0Degrees, double psi0Degrees) const;
    /// Per-particle fields: cohesion (Pa), frictionAngle and dilationAngle (degrees) set the bond's
    /// initial strength; the other two initial values stay as they are.
    std::vector<std::string> particleFieldNames() const override { return {"cohesion", "frictionAngle", "dilationAngle"}; }
    void applyParticleField(const std::string& name, double value, InternalVariables q) const override;
    /// Written per particle: equivalentPlasticStrain, and the current cohesion.
    std::vector<std::string> outputVariableNames() const override { return {"equivalentPlasticStrain", "cohesion"}; }

    /// Elastic predictor (eq. 32-33) and plastic corrector (eq. 34-36, exact backward Euler).
    /// (The using-declaration keeps any other overload of the base, e.g. a batched one, visible.)
    using ConstitutiveModel::integrate;
    void integrate(const Eigen::Matrix3d& strainIncrement, Eigen::Matrix3d& stress, InternalVariables q) const override;
    /// The same update for many bonds at once (the vectorised 2D kernel), in DruckerPragerBatch.cpp:
    /// blocks of `batchBlock` lanes as two vectors of eight in SIMD registers (lanes/Two.hpp; a
    /// batch whose width is not a multiple of it goes through the scalar default): the strength of
    /// each bond, the elastic predictor, ||s_tr||, the yield / cut-off check and, without hardening
    /// (Hc = Hphi = Hpsi = 0), the closed-form return to the cone or to its apex, selected lane by
    /// lane. The other lanes (cut-off returns, any return with hardening, lanes within round-off
    /// of a surface) go through the scalar code.
    /// Elastic lanes are bit-identical to the scalar integrate() (its operations in its order; the
    /// library is compiled with -ffp-contract=off: no FMA fusion), so are all lanes of a model with
    /// hardening; cone and apex returns without hardening agree with it to round-off (about 1e-15
    /// of the stresses: the scalar Newton iteration stops at |f| <= 8 eps, and ||s|| is summed in
    /// another order). Trigonometry only for bonds whose friction angle differs from the
    /// dictionary's phi0 and psi0 (a per-particle friction field, or softening of phi). All lanes'
    /// variables are loaded and stored as rows (lanes past `count` included: the Batch contract).
    void integrate(const Batch& batch) const override;
    /// The lanes the batched update takes at once (two vectors of eight doubles: two independent
    /// chains of square roots and divisions, whose latency one alone leaves exposed).
    static constexpr int batchBlock = 16;

    /// Eq. 18 at the bond's current strength, strengthAt(q, q[equivalentPlasticStrain]).
    double yieldFunction(const Eigen::Matrix3d& stress, InternalVariables q) const;
    /// The hardened (c, phi, psi) of a bond at equivalent plastic strain epsBar (angles in degrees).
    std::array<double, 3> strengthAt(InternalVariables q, double epsBar) const;

    /// A(x), B(x) of eq. 18-19 for an angle in radians (the cone through the corners, for beta).
    static double coefficientA(double angleRadians, double beta);
    static double coefficientB(double angleRadians, double beta);
    struct Coefficients {
        double A, B;
    };
    /// The yield cone's A and B at friction angle x (radians), for the parameters' cone.
    static Coefficients yieldCoefficients(const Parameters& parameters, double angleRadians);
    /// The plastic potential's B at dilation angle x (radians): d eps^p_v = d gamma B (eq. 24).
    static double potentialCoefficient(const Parameters& parameters, double angleRadians);

    std::string describe() const override;
    /// The moduli of a softening given by softeningDisplacement, for horizon delta (REGULARISED SOFTENING).
    void regularise(double horizon) override;
    /// With nonlocalSoftening: source equivalentPlasticStrain, target nonlocalShift, the weight m.
    NonlocalVariable nonlocalVariable() const override;
    /// The variable the strength is a function of: epsBar, or with nonlocalSoftening
    /// max(0, epsBar + q[nonlocalShift]) = (1 - m) epsBar + m <epsBar>_delta at the start of a step.
    double softeningVariable(InternalVariables q, double epsBar) const
    {
        return par_.nonlocalWeight > 0 ? std::max(0.0, epsBar + q[nonlocalShift]) : epsBar;
    }

private:
    /// The return from the trial state (deviator sTrial of norm sNorm, mean stress pTrial) to the cone,
    /// to its apex, or (onCutoff) to the cone at p = tensionCutoff; returns the new epsBar.
    double plasticReturn(const Eigen::Matrix3d& sTrial, double sNorm, double pTrial, InternalVariables q, bool onCutoff,
                         Eigen::Matrix3d& stress) const;

    /// The yield cone's A and B for a friction angle in degrees (cached for the dictionary's phi0 and psi0).
    Coefficients coefficients(double degrees) const;
    /// The potential's B for a dilation angle in degrees (cached likewise).
    double potentialCoefficient(double degrees) const;
    /// dA/dx, dB/dx of the yield cone and dB_g/dx of the potential (x in radians).
    Coefficients yieldCoefficientSlopes(double angleRadians) const;
    double potentialCoefficientSlope(double angleRadians) const;

    /// integrate() from its elastic trial stress on: the yield check (eq. 33) at the strength
    /// (cN, phiN, psiN) = strengthAt(q, epsBar_n) with atN = coefficients(phiN), and the return.
    /// The batched update calls it for the lanes it leaves to the scalar code, with the strength it
    /// has already computed (bit-identical to strengthAt and coefficients).
    void correct(const Eigen::Matrix3d& trial, double cN, double phiN, double psiN, Coefficients atN,
                 Eigen::Matrix3d& stress, InternalVariables q) const;
    /// integrate(const Batch&) for one block of batchBlock lanes, with or without the plane-strain
    /// batch's out-of-plane rows.
    template <bool PlaneStrain> void integrateBatch(const Batch& batch) const;

    Parameters par_;
    SourceLocation softeningWhere_; // of softeningDisplacement, for the error of regularise()
    double regularisedHorizon_ = 0;
    Coefficients phi0Coefficients_{}, psi0Coefficients_{};
    double phi0Potential_ = 0, psi0Potential_ = 0;
    double K_, mu_, lambda_;
};

} // namespace periSlide
