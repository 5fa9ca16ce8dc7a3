#pragma once
// Shared by the restart, thread-count, write-control and time-control tests: the shaken slope and
// the two-stage run they interrupt and resume, the bit-for-bit comparison of two solver states, and
// a case folder for the solver's output with the names of its time directories.

#include "Lattice.hpp"
#include "TemporaryDirectory.hpp"

#include "constitutive/LinearElastic.hpp"
#include "core/Case.hpp"
#include "peridynamics/ExplicitSolver.hpp"
#include "peridynamics/UniformBaseExcitation.hpp"

#include <gtest/gtest.h>

namespace periSlide::test {

/// An elastic block of nx x ny particles (dx 0.5 m; 60 x 20 is above the parallel threshold) under
/// gravity with a fixed base row, on the rigid ground y = 0 (friction 0.4), and a short pulse of
/// ground motion; `cloud` receives its particles.
inline std::unique_ptr<ExplicitSolver<2>> shakenSlope(ParticleCloud& cloud, int nx = 60, int ny = 20)
{
    const double dx = 0.5;
    cloud = squareLattice(nx, ny, dx);
    PeridynamicProperties properties;
    properties.horizon = 3 * dx;
    auto solver = std::make_unique<ExplicitSolver<2>>(cloud, properties, std::make_unique<LinearElastic>(2500, 30e6, 0.25),
                                                      Eigen::Vector2d(0, -9.81));
    std::vector<label> base;
    for (std::size_t i = 0; i < cloud.size(); ++i)
        if (cloud.positions[i].y() < dx) base.push_back(static_cast<label>(i));
    solver->setup().boundaryConditions.addFixed(base);
    solver->setup().ground = RigidGround<2>(Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1), 0.4);
    solver->setup().baseExcitation =
        std::make_unique<UniformBaseExcitation<2>>(TimeSeriesTable({0, 0.05, 0.1, 0.2}, {0, 3, -2, 0}));
    return solver;
}

/// A short geostatic stage (with displacement reset) followed by shaking, to `endTime`.
inline SolverSettings geostaticThenShaking(double endTime)
{
    SolverSettings st;
    StageSettings geo, dyn;
    geo.name = "geostatic";
    geo.geostatic = true;
    geo.duration = 0.1;
    geo.resetDisplacement = true;
    dyn.name = "shaking";
    dyn.groundMotion = true;
    st.stages = {geo, dyn};
    st.endTime = endTime;
    st.writeInterval = 40;
    st.logInterval = 1000000;
    return st;
}

/// Positions, velocities, accelerations, bond stresses and internal variables equal to the bit.
inline void expectSameBits(const SolverState<2>& a, const SolverState<2>& b)
{
    ASSERT_EQ(a.step, b.step);
    EXPECT_EQ(a.stage, b.stage);
    for (std::size_t i = 0; i < a.x.size(); ++i) {
        ASSERT_EQ(a.x[i], b.x[i]) << "particle " << i;
        ASSERT_EQ(a.v[i], b.v[i]) << "particle " << i;
        ASSERT_EQ(a.a[i], b.a[i]) << "particle " << i;
    }
    EXPECT_EQ(a.bonds.stress, b.bonds.stress);
    EXPECT_EQ(a.bonds.internal, b.bonds.internal);
}

/// A case folder for the solver's output (timePrecision 6: names as 0.02, 0.1).
struct OutputCase {
    TemporaryDirectory dir;
    Case c;
    OutputCase() : c((dir.write("system/controlDict", "writeFormat ascii;\nwritePrecision 6;\ntimePrecision 6;\n"), dir.path())) {}
};

/// The names of the case's time directories, in time order.
inline std::vector<std::string> timeNames(const Case& c)
{
    std::vector<std::string> names;
    for (const auto& t : c.times()) names.push_back(t.name);
    return names;
}

} // namespace periSlide::test
