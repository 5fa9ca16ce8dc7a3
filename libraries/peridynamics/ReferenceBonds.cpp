#include "peridynamics/ReferenceBonds.hpp"

#include "peridynamics/InfluenceFunction.hpp"

#include <algorithm>

namespace periSlide {

template <int Dim>
ReferenceBonds<Dim> ReferenceBonds<Dim>::build(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                               const std::string& model)
{
    if (cloud.nDim != Dim)
        throw Error(model + "<" + std::to_string(Dim) + ">: the particle cloud has nDim " + std::to_string(cloud.nDim));
    ReferenceBonds r;
    const std::size_t n = cloud.size();
    r.X.resize(n);
    for (std::size_t i = 0; i < n; ++i) r.X[i] = cloud.positions[i].template head<Dim>();
    r.volume = cloud.volumes;
    const double dx = cloud.dx > 0 ? cloud.dx : properties.horizon / properties.horizonFactor;
    // With partial volumes the cells that the horizon cuts count with the share inside, those whose
    // centres lie within half a spacing beyond it as well: cut at the horizon, the rule would leave
    // out the outer half of the cut band and lose 6-13 % of the disc's area at delta = 3-7 dx.
    r.families = buildFamilies(cloud.positions, Dim, properties.horizon + (properties.volumeCorrection ? 0.5 * dx : 0.0));

    const std::size_t nb = r.families.nBonds();
    const InfluenceFunction omega = InfluenceFunction::byName(properties.influenceFunction, properties.horizon);
    r.bondVolume.resize(nb);
    r.influence.resize(nb);
    for (std::size_t A = 0; A < n; ++A)
        for (std::int64_t b = r.families.offsets[A]; b < r.families.offsets[A + 1]; ++b) {
            const std::size_t B = r.families.neighbours[b];
            const double L = (r.X[B] - r.X[A]).norm();
            // Partial volume: a neighbour whose cell the horizon cuts counts with the fraction inside
            // (the linear rule of the peridynamics literature, over a band of one spacing centred on
            // the horizon).
            double beta = 1.0;
            if (properties.volumeCorrection && L > properties.horizon - 0.5 * dx)
                beta = std::clamp((properties.horizon + 0.5 * dx - L) / dx, 0.0, 1.0);
            r.bondVolume[b] = r.volume[B] * beta;
            r.influence[b] = omega(L);
        }
    return r;
}

template struct ReferenceBonds<2>;
template struct ReferenceBonds<3>;

} // namespace periSlide
