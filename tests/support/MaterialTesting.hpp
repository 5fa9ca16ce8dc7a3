#pragma once
// Independent helpers for the tests of any material model: Hooke's law written from E and nu
// through the compliance matrix (not from the model's Lame constants), Voigt notation, the mixed
// strain/stress control of an element test, random tensors.

#include "constitutive/ConstitutiveModel.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace periSlide::test {

constexpr double degree = std::numbers::pi / 180.0;

/// 6x6 isotropic stiffness in Voigt order (xx yy zz yz xz xy) with engineering shear strains,
/// the inverse of the compliance written from E and nu.
inline Eigen::Matrix<double, 6, 6> hookeStiffness(double E, double nu)
{
    Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Zero();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) S(i, j) = (i == j ? 1.0 : -nu) / E;
    for (int i = 3; i < 6; ++i) S(i, i) = 2.0 * (1.0 + nu) / E;
    return S.inverse();
}

inline Eigen::Matrix<double, 6, 1> toVoigtStrain(const Eigen::Matrix3d& e)
{
    Eigen::Matrix<double, 6, 1> v;
    v << e(0, 0), e(1, 1), e(2, 2), 2 * e(1, 2), 2 * e(0, 2), 2 * e(0, 1);
    return v;
}
inline Eigen::Matrix3d fromVoigtStress(const Eigen::Matrix<double, 6, 1>& v)
{
    Eigen::Matrix3d s;
    s << v(0), v(5), v(4), v(5), v(1), v(3), v(4), v(3), v(2);
    return s;
}
inline Eigen::Matrix<double, 6, 1> toVoigtStress(const Eigen::Matrix3d& s)
{
    Eigen::Matrix<double, 6, 1> v;
    v << s(0, 0), s(1, 1), s(2, 2), s(1, 2), s(0, 2), s(0, 1);
    return v;
}
inline Eigen::Matrix3d fromVoigtStrain(const Eigen::Matrix<double, 6, 1>& v)
{
    Eigen::Matrix3d e;
    e << v(0), v(5) / 2, v(4) / 2, v(5) / 2, v(1), v(3) / 2, v(4) / 2, v(3) / 2, v(2);
    return e;
}

/// Elastic strain of a stress change: S : dsigma.
inline Eigen::Matrix3d elasticStrain(double E, double nu, const Eigen::Matrix3d& dsigma)
{
    return fromVoigtStrain(hookeStiffness(E, nu).inverse() * toVoigtStress(dsigma));
}

inline Eigen::Matrix3d deviator(const Eigen::Matrix3d& a) { return a - a.trace() / 3.0 * Eigen::Matrix3d::Identity(); }

/// One step of an element test: the strain increment `base` plus `lateral` times `lateralShape`,
/// with the scalar `lateral` found (secant iteration) so that `measure(stress)` reaches `target`.
/// Returns the lateral increment used (a good first guess for the next step).
struct MixedControlStep {
    const ConstitutiveModel& model;
    Eigen::Matrix3d lateralShape;
    std::function<double(const Eigen::Matrix3d&)> measure;
    double lateralStiffness; // an estimate of d measure / d lateral (the elastic one)

    double operator()(const Eigen::Matrix3d& base, double target, double guess, Eigen::Matrix3d& stress,
                      double* q, int nq, double tolerance) const
    {
        std::vector<double> qTry(nq);
        Eigen::Matrix3d sTry;
        auto residual = [&](double lateral) {
            sTry = stress;
            std::copy(q, q + nq, qTry.begin());
            model.integrate(base + lateral * lateralShape, sTry, qTry.data());
            return measure(sTry) - target;
        };
        double x0 = guess, r0 = residual(x0);
        double x1 = x0 - r0 / lateralStiffness, r1 = residual(x1);
        for (int it = 0; it < 100 && std::abs(r1) > tolerance; ++it) {
            const double slope = (r1 - r0) / (x1 - x0);
            const double x2 = (slope != 0 && std::isfinite(slope)) ? x1 - r1 / slope : x1 - r1 / lateralStiffness;
            x0 = x1;
            r0 = r1;
            x1 = x2;
            r1 = residual(x1);
        }
        if (std::abs(r1) > tolerance) throw std::runtime_error("mixed control did not converge");
        stress = sTry;
        std::copy(qTry.begin(), qTry.end(), q);
        return x1;
    }
};

/// A bond's internal variables as the model initialises them.
inline std::vector<double> freshState(const ConstitutiveModel& m)
{
    std::vector<double> q(m.nInternalVariables());
    m.initialiseInternalVariables(q.data());
    return q;
}

/// A random symmetric tensor with components uniform in [-scale, scale].
inline Eigen::Matrix3d randomSymmetric(std::mt19937& rng, double scale)
{
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::Matrix3d a;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j <= i; ++j) a(i, j) = a(j, i) = scale * u(rng);
    return a;
}

} // namespace periSlide::test
