#pragma once
// Eq. 12, the biased weight of the bond-associated deformation gradient (section 2.2): how much
// the neighbour bond xi' counts in the deformation gradient F_xi of the bond xi,
//   omega_xi(xi, xi') = exp(-m1 | |xi'| - |xi| | / |xi|) (1/2 + 1/2 cos(xi, xi'))^m2,
// largest (1) for xi' = xi and falling off with the difference in length and direction.
// Part of the readable reference implementation (ReferenceBondAssociatedModel); the fast kernel
// computes the same weights once into its pair blocks (BondAssociatedModel::buildPairBlock).

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace periSlide::reference {

template <int Dim>
double biasedWeight(const Eigen::Matrix<double, Dim, 1>& xi, const Eigen::Matrix<double, Dim, 1>& xiPrime, double m1, double m2)
{
    const double length = xi.norm(), lengthPrime = xiPrime.norm();
    // (Clamped: round-off may take the cosine of parallel bonds just past 1.)
    const double cosAngle = std::clamp(xi.dot(xiPrime) / (length * lengthPrime), -1.0, 1.0);
    return std::exp(-m1 * std::abs(lengthPrime - length) / length) * std::pow(0.5 + 0.5 * cosAngle, m2); // eq. 12
}

} // namespace periSlide::reference
