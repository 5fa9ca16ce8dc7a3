#pragma once
// constant/peridynamicProperties:
//     horizonFactor   3;            // delta = horizonFactor * dx  (or: horizon 1.5; in metres)
//     m1              3;            // eq. 12 length bias
//     m2              3;            // eq. 12 angular bias
//     formulation     bondAssociated;   // bondAssociated (section 2.2) | correspondence (one F per particle, eq. 5-7),
//                                   // or any other registered by name (PeridynamicModel.hpp)
//     implementation  fast;         // bondAssociated only: fast (the vectorised kernels, default) | reference
//                                   // (the plain per-bond code of peridynamics/reference/: same physics, slower)
//     stabilisation   { type silling2017; coefficient 0.1; }  // correspondence only, required there:
//                                   // none | silling2017 | breitenfeld2014 (CorrespondenceStabilisation.hpp)
//     influenceFunction constant;   // constant | gaussian | inverseDistance
//     forceState      variational;  // variational | bondStress (eq. 10 as printed; see BondAssociatedModel.hpp)
//     forceStateNormalisation consistent;  // bondStress only: consistent | none | horizonVolumeRatio
//     volumeCorrection false;       // partial volumes of neighbours cut by the horizon
//     pairStorage     auto;         // implementation fast only: precomputed | onTheFly | auto (precomputed below pairStorageLimit)
//     pairStorageLimit 2048;        // MiB of pair blocks that auto keeps: the blocks of particles
//                                   // rebuilt after bond failure beyond it are computed on the fly
//
// forceStateNormalisation: eq. 10 with the bond-associated K_xi over-counts the divergence of P
// (sum_B K_xi^-1 xi (x) xi V_B = S != I: S = 5.5 I on a 2D square lattice with delta = 3 dx and
// m1 = m2 = 3), which would make the material 5.5 times too stiff. `consistent` (the default)
// uses T = omega P_xi S^-1 K_xi^-1 xi with S = sum_B omega K_xi^-1 xi (x) xi V_B of the particle,
// so that a linear stress field gives exactly div P, as the classic model does; `none` is eq. 10
// as printed; `horizonVolumeRatio` scales eq. 10 by V_xi / V_H (Chen 2018), about right only.

#include "core/Dictionary.hpp"

#include <string>

namespace periSlide {

struct PeridynamicProperties {
    enum class Normalisation { consistent, none, horizonVolumeRatio };
    enum class PairStorage { automatic, precomputed, onTheFly };
    enum class ForceState { variational, bondStress };
    /// How the bond-associated model is computed, not what: the same physics either way.
    enum class Implementation { fast, reference };

    double horizon = 0;            // delta (m)
    double horizonFactor = 3;      // delta / dx
    double m1 = 3, m2 = 3;
    std::string formulation = "bondAssociated"; // the PeridynamicModel by name (PeridynamicModelRegistry)
    SourceLocation formulationWhere;            // where the dictionary gave it
    Implementation implementation = Implementation::fast;
    std::string influenceFunction = "constant";
    ForceState forceState = ForceState::variational;
    Normalisation normalisation = Normalisation::consistent;
    bool volumeCorrection = false;
    PairStorage pairStorage = PairStorage::automatic;
    double pairStorageLimit = 2048; // MiB (auto)
    std::string stabilisation = "none";  // correspondence: the CorrespondenceStabilisation by name
    double stabilisationCoefficient = 0; // its dimensionless coefficient (G of Silling 2017)

    /// Read a dictionary (constant/peridynamicProperties); dx is the lattice spacing.
    static PeridynamicProperties read(const Dictionary& dict, double dx);
    std::string describe() const;
};

} // namespace periSlide
