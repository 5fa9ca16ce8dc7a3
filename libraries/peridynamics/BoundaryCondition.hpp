#pragma once
// One velocity constraint type of system/controlDict's boundaryConditions, chosen by `type`:
// the projector P and prescribed velocity v0 of v <- P v + v0 on the particles of its set
// (BoundaryConditions composes several on one particle). A new type is one new .cpp file that
// registers itself for Dim 2 and 3:
//
//     const bool registered2 = BoundaryConditionRegistry<2>::add("fixed", "v = 0", make<2>);
//
// with make<Dim>(const Dictionary& d) returning a std::unique_ptr<BoundaryCondition<Dim>> that
// reads its keys from d (the condition's sub-dictionary; `set` and `type` are read already).

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"

#include <Eigen/Core>

#include <string>

namespace periSlide {

template <int Dim> class BoundaryCondition {
public:
    using Vec = Eigen::Matrix<double, Dim, 1>;
    using Mat = Eigen::Matrix<double, Dim, Dim>;
    virtual ~BoundaryCondition() = default;
    /// P of v <- P v + v0.
    virtual Mat projector() const = 0;
    /// v0 of v <- P v + v0 (m/s).
    virtual Vec prescribedVelocity() const { return Vec::Zero(); }
    /// What the log adds after "<name>: <type> on set <set> (<n> particles)", e.g. ", normal (1 0)"; may be "".
    virtual std::string detail() const { return ""; }
};

template <int Dim> using BoundaryConditionRegistry = Registry<BoundaryCondition<Dim>, const Dictionary&>;

// The tables live in the peridynamics library (BoundaryConditions.cpp), so that a type registered
// by another library or a test is seen by the solver.
extern template class Registry<BoundaryCondition<2>, const Dictionary&>;
extern template class Registry<BoundaryCondition<3>, const Dictionary&>;

} // namespace periSlide
