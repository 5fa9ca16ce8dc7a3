#pragma once
// Eq. 2, the internal force density of particle A from the force states of its bonds and of the
// reverse bonds (the state of B on A), the discrete form of
//   integral over the horizon of (T_A<xi_AB> - T_B<xi_BA>) dV_B:
//   bondStress:  f_A = sum_B (T_A<xi_AB> - T_B<xi_BA>) V_B          (eq. 2)
//   variational: f_A = 1/V_A sum_B (t_A<xi_AB> - t_B<xi_BA>)       (t a force, ForceStates.hpp)
// Part of the readable reference implementation (ReferenceBondAssociatedModel).

#include "peridynamics/Families.hpp"

#include <Eigen/Core>

#include <vector>

namespace periSlide::reference {

/// Eq. 2 with the bondStress force states T (every bond's) and the neighbours' volumes V_B.
template <int Dim>
Eigen::Matrix<double, Dim, 1> bondStressForceDensity(std::size_t A, const Families& families,
                                                     const std::vector<Eigen::Matrix<double, Dim, 1>>& T,
                                                     const std::vector<double>& bondVolume)
{
    Eigen::Matrix<double, Dim, 1> f = Eigen::Matrix<double, Dim, 1>::Zero();
    for (std::int64_t b = families.offsets[A]; b < families.offsets[A + 1]; ++b)
        f += (T[b] - T[families.reverse[b]]) * bondVolume[b]; // eq. 2
    return f;
}

/// The variational form with the force states t (every bond's) and V_A.
template <int Dim>
Eigen::Matrix<double, Dim, 1> variationalForceDensity(std::size_t A, const Families& families,
                                                      const std::vector<Eigen::Matrix<double, Dim, 1>>& t, double volumeA)
{
    Eigen::Matrix<double, Dim, 1> f = Eigen::Matrix<double, Dim, 1>::Zero();
    for (std::int64_t b = families.offsets[A]; b < families.offsets[A + 1]; ++b) f += t[b] - t[families.reverse[b]];
    return f / volumeA;
}

} // namespace periSlide::reference
