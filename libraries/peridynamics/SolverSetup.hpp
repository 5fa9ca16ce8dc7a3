#pragma once
// What the explicit solver is given besides its model and the run control (SolverSettings): the
// body forces and the constraints, one object. pdFoam reads it from the case:
//
//     constant/g                    gravity
//     system/controlDict
//         boundaryConditions { ... }   BoundaryConditions.hpp (types by name, BoundaryCondition.hpp)
//         rigidGround { ... }          RigidGround.hpp (optional)
//         contact { ... }              ShortRangeContact.hpp (optional)
//         baseExcitation { ... }       BaseExcitation.hpp (by name; default: uniform from constant/groundMotion),
//                                      read when a stage shakes
//
// and failure (bondFailure, particleFailure of constant/peridynamicProperties: MaterialFailure.hpp),
// which refers to the solver's model and so is set once the solver is built.

#include "core/Case.hpp"
#include "particles/ParticleCloud.hpp"
#include "peridynamics/BaseExcitation.hpp"
#include "peridynamics/BoundaryConditions.hpp"
#include "peridynamics/MaterialFailure.hpp"
#include "peridynamics/RigidGround.hpp"
#include "peridynamics/ShortRangeContact.hpp"
#include "peridynamics/SolverSettings.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>

namespace periSlide {

template <int Dim> struct SolverSetup {
    using Vec = Eigen::Matrix<double, Dim, 1>;

    Vec gravity = Vec::Zero();                          // m/s^2
    BoundaryConditions<Dim> boundaryConditions;          // velocity constraints on particle sets
    std::optional<RigidGround<Dim>> ground;              // none: no rigid ground
    std::unique_ptr<const BaseExcitation<Dim>> baseExcitation; // none: the ground-motion stages apply no shaking
    std::optional<ContactSettings> contact;              // none: no contact between unbonded particles
    std::optional<MaterialFailure<Dim>> failure;         // none: an inverted bond is an error

    /// The set-up of case c for `cloud` with `gravity` (constant/g, read by the caller): the
    /// controlDict's keys above; the base excitation only when one of the stages of `settings` shakes.
    static SolverSetup read(const Case& c, const ParticleCloud& cloud, const SolverSettings& settings, const Vec& gravity);
};

extern template struct SolverSetup<2>;
extern template struct SolverSetup<3>;

} // namespace periSlide
