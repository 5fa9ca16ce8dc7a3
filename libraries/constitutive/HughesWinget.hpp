#pragma once
// The Hughes-Winget objective stress update (eq. 37-46) for one bond, in 2D plane strain or 3D.
//
// Given the bond's deformation gradient at the start and end of the step (F_n, F_n+1), the
// mid-step configuration (eq. 37-38, alpha = 1/2) has F_n+1/2 = (F_n + F_n+1)/2 (F is linear in
// the positions) and the gradient of the displacement increment in the reference configuration
// is C = F_n+1 - F_n (eq. 39). Then
//   G = C F_n+1/2^-1                       (eq. 40)  increment gradient in the mid-step config
//   gamma = sym G,  omega = skew G         (eq. 41-42)
//   R = I + (I - omega/2)^-1 omega         (eq. 46)  the Cayley rotation of the step
//   sigma_hat = R sigma_n R^T              (eq. 45)
//   sigma_n+1 = sigma_hat + D : gamma      (eq. 43-44, in the material model)
// Eq. 45 prints R^T sigma R; with R of eq. 46 built from omega = skew(d Delta u / d x), R maps the
// old configuration onto the new one, so the push-forward is R sigma R^T (Hughes & Winget 1980).
// The objectivity test (a prestressed body rotated by Q ends with Q sigma Q^T) checks the sign.
// With alpha = 1/2 the update is exact for rigid rotations: gamma vanishes to round-off.
// In plane strain the in-plane quantities are embedded in 3x3 with zero out-of-plane strain and
// spin, so sigma_zz evolves through the model (lambda tr gamma for elasticity).

#include "constitutive/ConstitutiveModel.hpp"

#include <Eigen/Dense>

namespace periSlide {

template <int Dim>
inline void hughesWingetUpdate(const Eigen::Matrix<double, Dim, Dim>& Fold, const Eigen::Matrix<double, Dim, Dim>& Fnew,
                               const ConstitutiveModel& model, Eigen::Matrix3d& stress, InternalVariables q)
{
    using Mat = Eigen::Matrix<double, Dim, Dim>;
    const Mat C = Fnew - Fold;                                       // eq. 39
    const Mat Fmid = 0.5 * (Fold + Fnew);                            // eq. 37-38, alpha = 1/2
    Eigen::Matrix3d gamma3 = Eigen::Matrix3d::Zero();
    if constexpr (Dim == 2) {
        // The same formulas written out for 2x2 (the hot path of plane strain): the spin has one
        // component w, and R of eq. 46 is the rotation with cos = (1 - w^2/4)/d, sin = w/d,
        // d = 1 + w^2/4.
        const double r = 1.0 / (Fmid(0, 0) * Fmid(1, 1) - Fmid(0, 1) * Fmid(1, 0));
        Mat FmidInv;
        FmidInv << Fmid(1, 1) * r, -Fmid(0, 1) * r, -Fmid(1, 0) * r, Fmid(0, 0) * r;
        const Mat G = C * FmidInv;                                   // eq. 40
        gamma3(0, 0) = G(0, 0);                                      // eq. 41
        gamma3(1, 1) = G(1, 1);
        gamma3(0, 1) = gamma3(1, 0) = 0.5 * (G(0, 1) + G(1, 0));
        const double w = 0.5 * (G(0, 1) - G(1, 0));                  // eq. 42: omega = [0 w; -w 0]
        const double rd = 1.0 / (1.0 + 0.25 * w * w);
        const double c = (1.0 - 0.25 * w * w) * rd, s = w * rd;      // eq. 46: R = [c s; -s c]
        const double sxx = stress(0, 0), sxy = stress(0, 1), syy = stress(1, 1);
        // eq. 45: R sigma R^T on the in-plane block; (xz, yz) turn as a vector; zz is unchanged.
        const double nxx = c * c * sxx + 2 * c * s * sxy + s * s * syy;
        const double nyy = s * s * sxx - 2 * c * s * sxy + c * c * syy;
        const double nxy = (c * c - s * s) * sxy + c * s * (syy - sxx);
        const double sxz = stress(0, 2), syz = stress(1, 2);
        stress(0, 0) = nxx;
        stress(1, 1) = nyy;
        stress(0, 1) = stress(1, 0) = nxy;
        stress(0, 2) = stress(2, 0) = c * sxz + s * syz;
        stress(1, 2) = stress(2, 1) = -s * sxz + c * syz;
    } else {
        const Mat G = C * Fmid.inverse();                            // eq. 40
        const Mat gamma = 0.5 * (G + G.transpose());                 // eq. 41
        const Mat omega = 0.5 * (G - G.transpose());                 // eq. 42
        const Mat R = Mat::Identity() + (Mat::Identity() - 0.5 * omega).inverse() * omega; // eq. 46
        gamma3 = gamma;
        stress = R * stress * R.transpose();                         // eq. 45
    }
    model.integrate(gamma3, stress, q);                              // eq. 43-44
}

} // namespace periSlide
