#pragma once
// Eq. 15, the shape tensor of bond xi in the reference configuration,
//   K_xi = sum_xi' omega_xi(xi, xi') xi' (x) xi' V',
// over the family of its particle (the paper writes the summed bond as xi; it is the neighbour
// bond xi', as in eq. 14). A broken neighbour bond enters with V' = 0 (section 2.3). Part of the
// readable reference implementation (ReferenceBondAssociatedModel).

#include <Eigen/Core>

#include <vector>

namespace periSlide::reference {

/// K_xi of bond k of a family: xi[k'] the reference bonds, omega(k, k') = omega_xi_k(xi_k, xi_k')
/// (eq. 12), V[k'] the neighbours' volumes (zero where broken).
template <int Dim>
Eigen::Matrix<double, Dim, Dim> shapeTensor(int k, const std::vector<Eigen::Matrix<double, Dim, 1>>& xi, const Eigen::MatrixXd& omega,
                                            const std::vector<double>& V)
{
    Eigen::Matrix<double, Dim, Dim> K = Eigen::Matrix<double, Dim, Dim>::Zero();
    for (std::size_t kp = 0; kp < xi.size(); ++kp) K += omega(k, kp) * xi[kp] * xi[kp].transpose() * V[kp]; // eq. 15
    return K;
}

/// Whether K is too close to singular to invert: its neighbours span fewer than Dim directions
/// (a relative test, independent of units; the fast kernel uses the same one).
template <int Dim> bool isSingular(const Eigen::Matrix<double, Dim, Dim>& K)
{
    const double scale = K.trace() / Dim;
    return !(scale > 0) || std::abs(K.determinant()) < 1e-10 * std::pow(scale, Dim);
}

} // namespace periSlide::reference
