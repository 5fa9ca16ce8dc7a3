// The critical-stretch criterion of section 2.3: a bond breaks once its stretch
// s = (|Y| - |xi|) / |xi| (eq. 16) reaches s0, given directly or from the energy release rate Gc
// by eq. 17. Only extension breaks a bond (s >= s0 > 0), as in the paper.

#include "peridynamics/BondFailureCriterion.hpp"

#include "core/Error.hpp"

namespace periSlide {

namespace {

class CriticalStretchCriterion final : public BondFailureCriterion {
public:
    CriticalStretchCriterion(const Dictionary& d, const BondFailureContext& context)
    {
        const bool given = d.found("criticalStretch"), fromGc = d.found("energyReleaseRate");
        if (given == fromGc)
            throw InputError(d.where(), "bondFailure (criticalStretch) needs exactly one of 'criticalStretch' (s0) and "
                                        "'energyReleaseRate' (Gc in J/m^2, s0 from eq. 17)");
        const bool planeStress = d.getOrDefault<bool>("planeStress", false);
        if (d.found("planeStress") && (context.dimension != 2 || given))
            throw InputError(d.entry("planeStress").where,
                             "planeStress chooses kappa' of eq. 17 in 2D: it needs energyReleaseRate in a 2D case");
        if (given) {
            s0_ = d.get<double>("criticalStretch", Range::positive());
            source_ = "given";
        } else {
            const double Gc = d.get<double>("energyReleaseRate", Range::positive().meaning("(J/m^2)"));
            s0_ = criticalStretchFromEnergyReleaseRate(Gc, context.youngsModulus, context.poissonsRatio, context.horizon,
                                                       context.dimension, planeStress);
            source_ = "eq. 17 from Gc = " + formatNumber(Gc) + " J/m^2" +
                      (context.dimension == 2 ? (planeStress ? ", plane stress" : ", plane strain") : "");
        }
    }

    void findBreakingBonds(int n, const double* L, const double* l, const double*, std::size_t, std::uint8_t* breaks) const override
    {
        // s >= s0 (eq. 16) as l >= (1 + s0) L: no division.
        const double limit = 1.0 + s0_;
        for (int k = 0; k < n; ++k) breaks[k] = l[k] >= limit * L[k];
    }

    std::string describe() const override { return "critical stretch s0 = " + formatNumber(s0_) + " (" + source_ + ")"; }

private:
    double s0_ = 0;
    std::string source_;
};

const bool registered = BondFailureRegistry::add(
    "criticalStretch", "a bond breaks when its stretch reaches s0 (eq. 16-17)",
    [](const Dictionary& d, const BondFailureContext& c) { return std::make_unique<CriticalStretchCriterion>(d, c); });

} // namespace

} // namespace periSlide
