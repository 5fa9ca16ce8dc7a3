#pragma once
// Per-particle vectors of a 2D or 3D case to and from the 3-component vectors of the field files
// (a 2D case writes z = 0).

#include "core/Field.hpp"

#include <Eigen/Core>

#include <vector>

namespace periSlide {

template <int Dim> std::vector<Vector3> toVector3(const std::vector<Eigen::Matrix<double, Dim, 1>>& v)
{
    std::vector<Vector3> out(v.size(), Vector3::Zero());
    for (std::size_t i = 0; i < v.size(); ++i) out[i].template head<Dim>() = v[i];
    return out;
}
template <int Dim> std::vector<Eigen::Matrix<double, Dim, 1>> fromVector3(const std::vector<Vector3>& v)
{
    std::vector<Eigen::Matrix<double, Dim, 1>> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i].template head<Dim>();
    return out;
}

} // namespace periSlide
