#pragma once
// The force states of a family from the first Piola-Kirchhoff stresses P_xi of its bonds, in the
// two forms the model offers (`forceState` in constant/peridynamicProperties, a physics choice):
//
//  - bondStress, eq. 10 with the bond's own stress: T<xi> = P_xi m_xi, where
//    m_xi = omega(|xi|) K_xi^-1 xi, times S^-1 with the consistent normalisation (S = sum_xi
//    omega(|xi|) K_xi^-1 xi (x) xi V, see PeridynamicProperties.hpp) or V_xi / V_H with
//    horizonVolumeRatio;
//  - variational: the forces are minus the gradient of the stored energy V_A sum_xi alpha_xi
//    W(F_xi), alpha_xi = V_xi / sum V the bond's share, with P_xi = dW/dF_xi. As
//    dF_xi / dY<xi'> = omega_xi(xi, xi') V' K_xi^-1 xi' (eq. 13-14), the force state on the
//    neighbour xi' is
//      t<xi'> = V_A sum_xi omega_xi(xi, xi') V' alpha_xi P_xi K_xi^-1 xi'
//    (a force, not a force per volume squared as T of eq. 10: ForceDensity.hpp divides by V_A).
//
// Part of the readable reference implementation (ReferenceBondAssociatedModel); the fast kernel
// computes the variational sum as a pair product (kernels/PairProduct.hpp).

#include <Eigen/Core>

#include <vector>

namespace periSlide::reference {

/// Eq. 10: T<xi> = P_xi m_xi for one bond.
template <int Dim>
Eigen::Matrix<double, Dim, 1> bondStressForceState(const Eigen::Matrix<double, Dim, Dim>& P, const Eigen::Matrix<double, Dim, 1>& m)
{
    return P * m; // eq. 10
}

/// The variational force states t<xi'> of every bond xi' of a family: volumeA = V_A, omega and V
/// as for shapeTensor, alpha[k] the energy shares, P[k] the stresses, KInverse[k] = K_xi_k^-1.
template <int Dim>
std::vector<Eigen::Matrix<double, Dim, 1>> variationalForceStates(double volumeA, const std::vector<Eigen::Matrix<double, Dim, 1>>& xi,
                                                                  const Eigen::MatrixXd& omega, const std::vector<double>& V,
                                                                  const std::vector<double>& alpha,
                                                                  const std::vector<Eigen::Matrix<double, Dim, Dim>>& P,
                                                                  const std::vector<Eigen::Matrix<double, Dim, Dim>>& KInverse)
{
    const std::size_t n = xi.size();
    std::vector<Eigen::Matrix<double, Dim, 1>> t(n, Eigen::Matrix<double, Dim, 1>::Zero());
    for (std::size_t kp = 0; kp < n; ++kp) {
        Eigen::Matrix<double, Dim, Dim> sum = Eigen::Matrix<double, Dim, Dim>::Zero();
        for (std::size_t k = 0; k < n; ++k) sum += omega(k, kp) * V[kp] * alpha[k] * P[k] * KInverse[k];
        t[kp] = volumeA * sum * xi[kp];
    }
    return t;
}

} // namespace periSlide::reference
