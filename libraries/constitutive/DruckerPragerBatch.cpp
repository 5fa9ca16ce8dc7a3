// DruckerPrager::integrate(const Batch&): the return of DruckerPrager.cpp (eq. 32-36) for sixteen
// bonds at once, in SIMD vectors (lanes/), for the vectorised plane-strain kernel. It is an
// optimisation only: the scalar integrate() is the model, and this file must agree with it lane by
// lane (bit-identical elastic lanes and hardening models; round-off for the closed-form returns,
// tests/druckerPrager/BatchTests.cpp). See DruckerPrager.hpp for what it does and does not do itself.

#include "constitutive/DruckerPrager.hpp"
#include "lanes/Two.hpp"

#include <algorithm>
#include <cmath>

namespace periSlide {

namespace {
using namespace lanes;

const double sqrtTwoThirds = std::sqrt(2.0 / 3.0); // d epsBar = sqrt(2/3) d gamma (as DruckerPrager.cpp)

/// evolve(x0, H, residual, epsBar).value, lane-wise, with the same expressions (bit-identical).
inline Lanes evolved(Lanes x0, double H, double residual, Lanes epsBar)
{
    if (H == 0) return x0;
    const Lanes x = x0 + H * epsBar;
    const Lanes r = splat(residual);
    if (H < 0) {
        const Lanes bound = select(x0 < r, x0, r); // std::min(residual, x0)
        return select(x > bound, x, bound);
    }
    const Lanes bound = select(r < x0, x0, r); // std::max(residual, x0)
    return select(x < bound, x, bound);
}

inline Wide evolved(const Wide& x0, double H, double residual, const Wide& epsBar)
{
    return {{evolved(x0.h[0], H, residual, epsBar.h[0]), evolved(x0.h[1], H, residual, epsBar.h[1])}};
}
} // namespace

void DruckerPrager::integrate(const Batch& b) const
{
    // Blocks of sixteen lanes, two vectors of eight (a batch of another width: the default's
    // scalar update, lane by lane). One block, the fast 2D kernel's batch, directly.
    if (b.width == batchBlock) {
        if (b.planeStrain) integrateBatch<true>(b);
        else integrateBatch<false>(b);
        return;
    }
    if (b.width % batchBlock != 0) {
        ConstitutiveModel::integrate(b);
        return;
    }
    for (int c0 = 0; c0 < b.count; c0 += batchBlock) {
        Batch block = b;
        block.width = batchBlock;
        block.count = std::min(batchBlock, b.count - c0);
        for (int k = 0; k < 6; ++k) {
            if (block.strainIncrement[k]) block.strainIncrement[k] += c0;
            if (block.stress[k]) block.stress[k] += c0;
        }
        if (block.q) block.q += c0;
        if (b.planeStrain) integrateBatch<true>(block);
        else integrateBatch<false>(block);
    }
}

template <bool PlaneStrain> void DruckerPrager::integrateBatch(const Batch& b) const
{
    constexpr int L = batchBlock;
    const int count = std::min(L, b.count);
    if (count <= 0) return;
    static_assert(L == wideWidth && L == 16, "the lane indices below");
    const WideMask laneIndex = {{{0, 1, 2, 3, 4, 5, 6, 7}, {8, 9, 10, 11, 12, 13, 14, 15}}};
    const WideMask active = laneIndex < count;
    // The internal variables of all 16 lanes, row by row (lanes past count hold a copy of some
    // bond's state: finite, never returned to the caller).
    auto variableRow = [&b](int variable) { return b.q + static_cast<std::size_t>(variable) * b.qStride; };
    const Wide c0 = loadWide(variableRow(initialCohesion)), phi0 = loadWide(variableRow(initialFrictionAngle)),
               psi0 = loadWide(variableRow(initialDilationAngle)), epsBar = loadWide(variableRow(equivalentPlasticStrain));

    // strengthAt for every lane (the same expressions as evolve(): a bit-identical strength), and the
    // coefficients A, B of phi where phi is one of the two cached angles (what coefficients() does).
    const double phiDict = par_.frictionAngle, psiDict = par_.dilationAngle;
    const Coefficients atPhi0 = phi0Coefficients_, atPsi0 = psi0Coefficients_;
    // (With nonlocalSoftening the strength's variable is max(0, epsBar + shift), as softeningVariable().)
    Wide kappa = epsBar;
    if (par_.nonlocalWeight > 0) {
        const Wide shifted = epsBar + loadWide(variableRow(nonlocalShift));
        kappa = select(shifted > 0.0, shifted, wideOf(0.0));
    }
    const Wide cN = evolved(c0, par_.Hc, par_.residualCohesion, kappa);
    const Wide phiN = evolved(phi0, par_.Hphi, par_.residualFrictionAngle, kappa);
    const Wide psiUnclamped = evolved(psi0, par_.Hpsi, par_.residualDilationAngle, kappa);
    const Wide psiN = select(phiN < psiUnclamped, phiN, psiUnclamped); // std::min(psi, phi)
    const WideMask isPhi0 = phiN == phiDict, isPsi0 = ~isPhi0 & (phiN == psiDict);
    Wide A = select(isPhi0, wideOf(atPhi0.A), select(isPsi0, wideOf(atPsi0.A), wideOf(0.0)));
    Wide B = select(isPhi0, wideOf(atPhi0.B), select(isPsi0, wideOf(atPsi0.B), wideOf(0.0)));
    if (anyLane(~(isPhi0 | isPsi0)))
        for (int l = 0; l < count; ++l)
            if (phiN[l] != phiDict && phiN[l] != psiDict) {
                const Coefficients k = coefficients(phiN[l]);
                A[l] = k.A;
                B[l] = k.B;
            }

    // Elastic predictor (eq. 32) and yield / cut-off check (eq. 33) for all lanes. The trial stress
    // repeats the scalar integrate()'s operations in its order (Eigen's trace of a 3x3 sums
    // d0 + (d1 + d2)): the elastic lanes are bit-identical. p and ||s|| are summed in another order
    // than Eigen's, so every decision keeps a margin of 1e-12 times the magnitudes involved (their
    // round-off is about 1e-15 of them): a lane that close to the cone, its apex or the cut-off is
    // left to the scalar code, which decides it exactly as integrate() does.
    // Without hardening (Hc = Hphi = Hpsi = 0, the method paper's soil) the return to the cone is
    // done here too, in closed form (eq. 34-35: the scalar code's first Newton step, exact for a
    // linear residual); it equals the scalar return to round-off (that one stops at |f| <= 8 eps of
    // the stresses involved), not to the bit. So is the return to the apex (its stress A c / B I,
    // and epsBar gets ||s_tr|| / 2 mu with ||s_tr|| summed in another order). Returns to the
    // cut-off, and every return with hardening, are the scalar code's.
    const double twoMu = 2.0 * mu_, lambda = lambda_, K = K_, cutoff = par_.tensionCutoff;
    const bool closedFormCone = par_.Hc == 0.0 && par_.Hphi == 0.0 && par_.Hpsi == 0.0;
    constexpr double margin = 1e-12;
    // xx xy xz yy yz zz, as in the Batch. In plane strain the out-of-plane rows are zero (the Batch
    // contract): the same values as from rows of zeros (x + 0 and 0 * 0 change no bit that matters)
    // without their loads, products and stores.
    auto isOutOfPlane = [](int k) { return PlaneStrain && (k == 2 || k == 4); };
    const Wide zero = wideOf(0.0);
    Wide t[6];
    {
        const Wide exx = loadWide(b.strainIncrement[0]), eyy = loadWide(b.strainIncrement[3]);
        const Wide ezz = PlaneStrain ? zero : loadWide(b.strainIncrement[5]);
        const Wide trace = exx + (eyy + ezz);
        for (int k = 0; k < 6; ++k) {
            if (isOutOfPlane(k)) {
                t[k] = zero;
                continue;
            }
            const Wide increment = PlaneStrain && k == 5 ? zero : loadWide(b.strainIncrement[k]);
            t[k] = loadWide(b.stress[k]) + twoMu * increment;
        }
        t[0] += lambda * trace;
        t[3] += lambda * trace;
        t[5] += lambda * trace;
    }
    const Wide txx = t[0], txy = t[1], txz = t[2], tyy = t[3], tyz = t[4], tzz = t[5];
    // (p by a multiplication: it only enters the decisions, which keep their margins, and the
    // returned stresses, which agree with the scalar code to round-off; the elastic lanes' stress
    // is the trial stress itself.)
    const Wide pl = (txx + tyy + tzz) * (1.0 / 3.0);
    const Wide sxx = txx - pl, syy = tyy - pl, szz = tzz - pl;
    const Wide shears = PlaneStrain ? txy * txy : txy * txy + txz * txz + tyz * tyz;
    const Wide sN = squareRoot(sxx * sxx + syy * syy + szz * szz + 2.0 * shears);

    const Wide diagonal = absolute(txx) + absolute(tyy) + absolute(tzz);
    const Wide Ac = A * cN, Bp = B * pl;
    const Wide fTrial = sN - (Ac - Bp);
    const Wide scale = sN + absolute(Ac) + absolute(Bp) + diagonal;
    const WideMask elasticOk = (fTrial + margin * scale <= 0.0) & (pl + margin * diagonal <= cutoff);

    // A batch whose live lanes are all elastic ends here (no division of the returns for it):
    // the trial stress is the new stress, the same bits as the selects below give.
    WideMask coneOk{}, apexOk{};
    Wide dgamma{}, dgammaApex{};
    if (!anyLane(~elasticOk & active)) {
        for (int k = 0; k < 6; ++k)
            if (!isOutOfPlane(k)) store(t[k], b.stress[k]);
    } else {
        // The closed-form cone return (the potential's B from the cached values, as potentialCoefficient() gives it).
        const WideMask psiIsPhi0 = psiN == phiDict;
        const WideMask psiCached = psiIsPhi0 | (psiN == psiDict);
        const Wide Bpsi = select(psiIsPhi0, wideOf(phi0Potential_), wideOf(psi0Potential_));
        dgammaApex = sN * (1.0 / twoMu);
        const Wide apexTerm = B * K * Bpsi * dgammaApex;
        const Wide rApex = sN - twoMu * dgammaApex - (Ac - B * (pl - K * Bpsi * dgammaApex));
        // The three quotients of the returns from one division (each a vector division whose
        // latency and throughput the batch otherwise waits on): dgamma = f / d (eq. 34,
        // d = 2 mu + K B(phi) B(psi)), the deviator's factor 1 - 2 mu dgamma / ||s|| (eq. 35) and
        // the apex's p = A c / B, with 1 / (d ||s|| B) (||s|| and B replaced by 1 where zero:
        // those lanes take neither return). A few roundings more than three divisions, far inside
        // the agreement with the scalar returns asked of the batch (1e-12 of the stresses).
        const Wide sNonZero = select(sN > 0.0, sN, wideOf(1.0)), BnonZero = select(B > 0.0, B, wideOf(1.0));
        const Wide d = twoMu + B * K * Bpsi;
        const Wide inverse = 1.0 / (d * sNonZero * BnonZero);
        dgamma = fTrial * (sNonZero * BnonZero) * inverse;
        const Wide pReturned = pl - dgamma * K * Bpsi;
        const WideMask plastic = allLanes(closedFormCone) & psiCached & (fTrial - margin * scale > 0.0);
        const Wide apexMargin = margin * (scale + absolute(apexTerm));
        coneOk = plastic & (sN > 0.0) & (rApex + apexMargin < 0.0) &
                 (pReturned + margin * (diagonal + absolute(pReturned)) <= cutoff);
        // Beyond the apex (the scalar code's test r(dgamma_apex) > 0; B > 0 there): p = A c / B, s = 0.
        const Wide pApex = Ac * (d * sNonZero) * inverse;
        apexOk = plastic & (B > 0.0) & (rApex - apexMargin > 0.0) & (pApex + margin * absolute(pApex) <= cutoff);
        const Wide factor = 1.0 - fTrial * twoMu * BnonZero * inverse; // eq. 35
        // (The three are exclusive: f > 0 or not, beyond the apex or not.)
        store(select(coneOk, factor * sxx + pReturned, select(apexOk, pApex, txx)), b.stress[0]);
        store(select(coneOk, factor * syy + pReturned, select(apexOk, pApex, tyy)), b.stress[3]);
        store(select(coneOk, factor * szz + pReturned, select(apexOk, pApex, tzz)), b.stress[5]);
        store(select(coneOk, factor * txy, select(apexOk, zero, txy)), b.stress[1]);
        if constexpr (!PlaneStrain) {
            store(select(coneOk, factor * txz, select(apexOk, zero, txz)), b.stress[2]);
            store(select(coneOk, factor * tyz, select(apexOk, zero, tyz)), b.stress[4]);
        }
    }
    const WideMask returned = coneOk | apexOk;
    const WideMask scalarLane = ~(elasticOk | returned) & active; // (padding lanes: never)

    // The strength the scalar code stores (without hardening a return leaves it unchanged), for all
    // lanes: the lanes left to the scalar code keep their epsBar here (correct() below reads it) and
    // get their c, phi, psi from correct(). (Stored even without hardening, where they do not
    // change: a solver may have set the initial values alone, by name, or restarted from a state
    // with other hardening moduli.)
    store(select(returned, epsBar + sqrtTwoThirds * select(coneOk, dgamma, dgammaApex), epsBar), variableRow(equivalentPlasticStrain));
    store(cN, variableRow(cohesion));
    store(phiN, variableRow(frictionAngle));
    store(psiN, variableRow(dilationAngle));

    // The remaining lanes (cut-off, hardening, or within the margins): the scalar integrate() from
    // its trial stress on, with the strength computed above (no second strengthAt, no second trigonometry).
    if (anyLane(scalarLane)) {
        static constexpr int row[6] = {0, 0, 0, 1, 1, 2}, col[6] = {0, 1, 2, 1, 2, 2};
        for (int l = 0; l < count; ++l) {
            if (!scalarLane[l]) continue;
            // t holds this lane's trial stress, bit-identical to the scalar integrate()'s.
            Eigen::Matrix3d trial, sigma;
            for (int k = 0; k < 6; ++k) trial(row[k], col[k]) = trial(col[k], row[k]) = t[k][l];
            correct(trial, cN[l], phiN[l], psiN[l], Coefficients{A[l], B[l]}, sigma, b.variables(l));
            for (int k = 0; k < 6; ++k) // symmetric: the scalar return keeps it so
                if (!isOutOfPlane(k)) b.stress[k][l] = sigma(row[k], col[k]);
        }
    }
}

} // namespace periSlide
