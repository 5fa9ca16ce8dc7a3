#pragma once
// The family average of a particle field over the horizon, the nonlocal operator of an
// over-nonlocal softening (Vermeer & Brinkgreve 1994; Galavi & Schweiger 2010):
//   <f>_i = sum_{j in H_i and j = i} omega(|X_j - X_i|) V_j f_j  /  sum_{same j} omega(|X_j - X_i|) V_j,
// over the particle's family H_i (the bonds of Families, in the reference configuration) and the
// particle itself (omega(0)), with the case's influence function omega. A uniform field is returned
// unchanged (the weights are normalised per particle), also where a family is cut by a free surface;
// the weights are computed once, the average is one pass over the bonds.

#include "core/Field.hpp"
#include "peridynamics/Families.hpp"
#include "peridynamics/InfluenceFunction.hpp"

#include <vector>

namespace periSlide {

class NonlocalAverage {
public:
    NonlocalAverage() = default;
    NonlocalAverage(const Families& families, const std::vector<Vector3>& positions, const std::vector<double>& volumes,
                    const InfluenceFunction& influence);

    /// <f>_i for every particle (values: one per particle).
    std::vector<double> operator()(const std::vector<double>& values) const;
    /// The same into `out` (resized), without allocating once it has the size.
    void apply(const std::vector<double>& values, std::vector<double>& out) const;

    /// The normalised weight of bond b (of particle i's family) and of i itself, for tests.
    double bondWeight(std::size_t b) const { return bondWeight_[b]; }
    double selfWeight(std::size_t i) const { return selfWeight_[i]; }

private:
    const Families* families_ = nullptr;
    std::vector<double> bondWeight_; // omega V_j / (sum), per bond
    std::vector<double> selfWeight_; // omega(0) V_i / (sum), per particle
};

} // namespace periSlide
