#pragma once
// Velocity constraints on named particle sets (system/controlDict, boundaryConditions { ... }):
//     base     { set base;     type fixed; }                  // v = 0
//     leftSide { set leftSide; type roller; normal (1 0 0); } // v . n = 0
//     piston   { set top;      type velocity; value (0 -0.1 0); } // v = value
//     shaft    { set shaft;    type guided; direction (0 1 0); }  // v <- (v . e) e
// The types are chosen by name (BoundaryCondition.hpp: a new one is one new file).
// Each constrained particle gets v <- P v + v0 (P a projector); several conditions on one particle
// compose (a fixed corner of a roller side stays fixed).

#include "core/Dictionary.hpp"
#include "peridynamics/BoundaryCondition.hpp"
#include "particles/ParticleCloud.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace periSlide {

template <int Dim> class BoundaryConditions {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Mat = Eigen::Matrix<double, Dim, Dim>;

    BoundaryConditions() = default;
    /// Read the boundaryConditions dictionary; sets are looked up in the cloud.
    BoundaryConditions(const Dictionary& dict, const ParticleCloud& cloud);

    /// A condition of any type on `particles`.
    void add(const std::vector<label>& particles, const BoundaryCondition<Dim>& condition);
    void addFixed(const std::vector<label>& particles);
    void addRoller(const std::vector<label>& particles, const Vec& normal);
    void addVelocity(const std::vector<label>& particles, const Vec& value);

    /// Apply to every constrained particle's velocity.
    void apply(std::vector<Vec>& v) const
    {
        for (const auto& c : constraints_) v[c.particle] = c.P * v[c.particle] + c.v0;
    }
    /// Apply to one particle's velocity (inside a parallel loop over particles).
    void applyTo(std::size_t i, Vec& v) const
    {
        if (i < index_.size() && index_[i] >= 0) {
            const auto& c = constraints_[index_[i]];
            v = c.P * v + c.v0;
        }
    }
    std::size_t size() const { return constraints_.size(); }
    const std::vector<std::string>& descriptions() const { return descriptions_; }

private:
    struct Constraint {
        label particle;
        Mat P;
        Vec v0;
    };
    void add(const std::vector<label>& particles, const Mat& P, const Vec& v0);
    std::vector<Constraint> constraints_;
    std::vector<long> index_; // particle -> position in constraints_, or -1
    std::vector<std::string> descriptions_;
};

extern template class BoundaryConditions<2>;
extern template class BoundaryConditions<3>;

} // namespace periSlide
