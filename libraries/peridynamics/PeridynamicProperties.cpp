#include "peridynamics/PeridynamicProperties.hpp"

#include "peridynamics/CorrespondenceStabilisation.hpp"
#include "peridynamics/InfluenceFunction.hpp"
#include "peridynamics/PeridynamicModel.hpp"

#include <sstream>

namespace periSlide {

PeridynamicProperties PeridynamicProperties::read(const Dictionary& d, double dx)
{
    PeridynamicProperties p;
    if (d.found("horizon") && d.found("horizonFactor"))
        throw InputError(d.entry("horizon").where, "give either 'horizon' (metres) or 'horizonFactor' (times dx), not both");
    if (d.found("horizon")) {
        p.horizon = d.get<double>("horizon", Range::positive().meaning("(m)"));
        p.horizonFactor = p.horizon / dx;
    } else {
        p.horizonFactor = d.getOrDefault<double>("horizonFactor", 3.0, Range::atLeast(1).meaning("(lattice spacings)"));
        p.horizon = p.horizonFactor * dx;
    }
    if (!(p.horizon > 0) || p.horizonFactor < 1.0)
        throw InputError(d.found("horizon") ? d.entry("horizon").where : d.where(),
                         "the horizon must be at least one lattice spacing (horizonFactor >= 1)");
    // Eq. 12's weight exp(-m1 ...) (...)^m2 decays with both: a negative one would favour the
    // farthest, most oblique bonds.
    p.m1 = d.getOrDefault<double>("m1", 3.0, Range::nonNegative());
    p.m2 = d.getOrDefault<double>("m2", 3.0, Range::nonNegative());
    p.formulation = d.getWordOrDefault("formulation", "bondAssociated", PeridynamicModelRegistry<2>::names());
    if (d.found("formulation")) p.formulationWhere = d.entry("formulation").where;
    if (p.formulation == "correspondence") {
        if (!d.found("stabilisation"))
            throw InputError(d.entry("formulation").where,
                             "formulation correspondence needs a zero-energy-mode stabilisation: add 'stabilisation { type "
                             "silling2017; coefficient 0.1; }' (or type none, which is unstable)");
        const Dictionary& st = d.subDict("stabilisation");
        p.stabilisation = st.getWord("type", CorrespondenceStabilisationRegistry<2>::names());
        if (p.stabilisation == "none" && st.found("coefficient")) st.markUsed("coefficient");
        p.stabilisationCoefficient = p.stabilisation == "none" ? 0.0 : st.get<double>("coefficient", Range::nonNegative());
        st.checkAllKeysUsed("peridynamicProperties stabilisation");
    } else if (d.found("stabilisation")) {
        throw InputError(d.entry("stabilisation").where, "'stabilisation' applies to formulation correspondence only");
    }
    if (d.found("implementation") && p.formulation != "bondAssociated")
        throw InputError(d.entry("implementation").where, "'implementation' applies to formulation bondAssociated only");
    p.implementation = d.getWordOrDefault("implementation", "fast", {"fast", "reference"}) == "reference" ? Implementation::reference
                                                                                                         : Implementation::fast;
    p.influenceFunction = d.getWordOrDefault("influenceFunction", "constant", InfluenceFunction::names());
    p.forceState = d.getWordOrDefault("forceState", "variational", {"variational", "bondStress"}) == "bondStress"
                       ? ForceState::bondStress
                       : ForceState::variational;
    const auto n = d.getWordOrDefault("forceStateNormalisation", "consistent", {"consistent", "none", "horizonVolumeRatio"});
    p.normalisation = n == "none" ? Normalisation::none : n == "horizonVolumeRatio" ? Normalisation::horizonVolumeRatio
                                                                                     : Normalisation::consistent;
    p.volumeCorrection = d.getOrDefault<bool>("volumeCorrection", false);
    if (p.implementation == Implementation::reference)
        for (const char* key : {"pairStorage", "pairStorageLimit"})
            if (d.found(key)) throw InputError(d.entry(key).where, std::string("'") + key + "' applies to implementation fast only");
    const auto s = d.getWordOrDefault("pairStorage", "auto", {"auto", "precomputed", "onTheFly"});
    p.pairStorage = s == "precomputed" ? PairStorage::precomputed : s == "onTheFly" ? PairStorage::onTheFly
                                                                                     : PairStorage::automatic;
    p.pairStorageLimit = d.getOrDefault<double>("pairStorageLimit", 2048.0, Range::inRange(0, 0x1p40).openBelow().openAbove().meaning("(MiB)"));
    if (d.found("pairStorageLimit") && p.pairStorage != PairStorage::automatic)
        throw InputError(d.entry("pairStorageLimit").where, "pairStorageLimit applies to pairStorage auto only");
    return p;
}

std::string PeridynamicProperties::describe() const
{
    std::ostringstream os;
    os << (formulation == "bondAssociated" ? "bond-associated" : formulation == "correspondence" ? "classic correspondence" : formulation)
       << " NOSBPD, horizon " << horizon << " m (" << horizonFactor << " dx), influence function " << influenceFunction;
    if (formulation == "bondAssociated") {
        os << ", m1 " << m1 << ", m2 " << m2 << ", force state ";
        if (forceState == ForceState::variational) os << "variational";
        else os << "bondStress (eq. 10), normalisation "
           << (normalisation == Normalisation::consistent ? "consistent" : normalisation == Normalisation::none ? "none" : "horizonVolumeRatio");
    }
    else if (formulation == "correspondence") os << ", stabilisation " << stabilisation << (stabilisation == "none" ? " (zero-energy modes uncontrolled)" : ", coefficient " + formatNumber(stabilisationCoefficient));
    if (volumeCorrection) os << ", partial-volume correction";
    if (implementation == Implementation::reference) os << ", reference implementation";
    return os.str();
}

} // namespace periSlide
