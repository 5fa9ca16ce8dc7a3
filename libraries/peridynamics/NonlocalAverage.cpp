#include "peridynamics/NonlocalAverage.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace periSlide {

NonlocalAverage::NonlocalAverage(const Families& families, const std::vector<Vector3>& positions,
                                 const std::vector<double>& volumes, const InfluenceFunction& influence)
    : families_(&families), bondWeight_(families.nBonds()), selfWeight_(families.nParticles())
{
    if (positions.size() != families.nParticles() || volumes.size() != families.nParticles())
        throw Error("NonlocalAverage: positions and volumes must have one value per particle");
    for (std::size_t i = 0; i < families.nParticles(); ++i) {
        // omega(0): the inverse-distance function is infinite there; the particle then weighs as
        // its nearest neighbour would at one spacing, the largest finite weight of its family.
        double self = influence(0.0);
        if (!std::isfinite(self)) {
            self = 0;
            for (std::int64_t b = families.offsets[i]; b < families.offsets[i + 1]; ++b)
                self = std::max(self, influence((positions[families.neighbours[b]] - positions[i]).norm()));
            if (self == 0) self = 1;
        }
        double sum = self * volumes[i];
        for (std::int64_t b = families.offsets[i]; b < families.offsets[i + 1]; ++b) {
            const std::size_t j = families.neighbours[b];
            bondWeight_[b] = influence((positions[j] - positions[i]).norm()) * volumes[j];
            sum += bondWeight_[b];
        }
        selfWeight_[i] = self * volumes[i] / sum;
        for (std::int64_t b = families.offsets[i]; b < families.offsets[i + 1]; ++b) bondWeight_[b] /= sum;
    }
}

void NonlocalAverage::apply(const std::vector<double>& values, std::vector<double>& out) const
{
    const Families& f = *families_;
    if (values.size() != f.nParticles()) throw Error("NonlocalAverage: one value per particle expected");
    out.resize(f.nParticles());
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(f.nParticles()); ++i) {
        double s = selfWeight_[i] * values[i];
        for (std::int64_t b = f.offsets[i]; b < f.offsets[i + 1]; ++b) s += bondWeight_[b] * values[f.neighbours[b]];
        out[i] = s;
    }
}

std::vector<double> NonlocalAverage::operator()(const std::vector<double>& values) const
{
    std::vector<double> out;
    apply(values, out);
    return out;
}

} // namespace periSlide
