#pragma once
// Eq. 13-14, the bond-associated deformation gradient of bond xi at the current positions,
//   N_xi = sum_xi' omega_xi(xi, xi') Y<xi'> (x) xi' V'      (eq. 14)
//   F_xi = N_xi K_xi^-1                                     (eq. 13)
// with Y<xi'> = x_B' - x_A the deformed neighbour bond and K_xi of eq. 15 (ShapeTensor.hpp). For
// an affine motion x = F X + c every Y<xi'> = F xi', so N_xi = F K_xi and F_xi = F exactly (the
// patch test). Part of the readable reference implementation (ReferenceBondAssociatedModel); the
// fast kernel computes the same sums as register-blocked pair products (kernels/PairProduct.hpp).

#include <Eigen/Core>

#include <vector>

namespace periSlide::reference {

/// F_xi of bond k of a family: xi[k'] the reference bonds, Y[k'] the deformed ones, omega and V as
/// for shapeTensor, KInverse = K_xi^-1.
template <int Dim>
Eigen::Matrix<double, Dim, Dim> bondDeformationGradient(int k, const std::vector<Eigen::Matrix<double, Dim, 1>>& xi,
                                                        const std::vector<Eigen::Matrix<double, Dim, 1>>& Y,
                                                        const Eigen::MatrixXd& omega, const std::vector<double>& V,
                                                        const Eigen::Matrix<double, Dim, Dim>& KInverse)
{
    Eigen::Matrix<double, Dim, Dim> N = Eigen::Matrix<double, Dim, Dim>::Zero();
    for (std::size_t kp = 0; kp < xi.size(); ++kp) N += omega(k, kp) * Y[kp] * xi[kp].transpose() * V[kp]; // eq. 14
    return N * KInverse;                                                                                    // eq. 13
}

} // namespace periSlide::reference
