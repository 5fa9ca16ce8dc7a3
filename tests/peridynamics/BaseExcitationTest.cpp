// The base excitation chosen by name: `components` (several records, each along its direction)
// against the sum it stands for and against the rigid motion of a free body, the default
// `uniform` from constant/groundMotion, and the error for an unknown type.

#include "ErrorOf.hpp"
#include "Lattice.hpp"
#include "TemporaryDirectory.hpp"
#include "constitutive/LinearElastic.hpp"
#include "core/TimeSeriesTable.hpp"
#include "peridynamics/ExplicitSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace periSlide;

namespace {

// a_x(t) = 2 t on [0, 2] and a_y(t) = 1 - 3 t on [0, 1] (linear: the tables' interpolation is
// exact), zero outside; written as prepareGroundMotion writes its tables, into the case.
void writeComponents(const test::TemporaryDirectory& tmp)
{
    TimeSeriesTable x({0, 1, 2}, {0, 2, 4});
    x.direction = Vector3::UnitX();
    TimeSeriesTable y({0, 0.5, 1}, {1, -0.5, -2});
    y.direction = Vector3::UnitY();
    std::filesystem::create_directories(tmp.path() / "constant");
    x.write(tmp.path() / "constant" / "groundMotionX");
    y.write(tmp.path() / "constant" / "groundMotionY");
}

const char* componentsDict = "baseExcitation { type components; files (\"constant/groundMotionX\" \"constant/groundMotionY\"); }";

} // namespace

TEST(BaseExcitation, ComponentsAddTheirRecordsAlongTheirDirections)
{
    test::TemporaryDirectory tmp;
    writeComponents(tmp);
    const auto excitation = readBaseExcitation<2>(Dictionary::parse(componentsDict, "controlDict"), Case(tmp.path()));
    for (double tau : {0.0, 0.3, 0.75, 1.0, 1.5, 2.0, 2.5}) {
        const double ax = tau <= 2 ? 2 * tau : 0.0, ay = tau <= 1 ? 1 - 3 * tau : 0.0;
        Eigen::Vector2d body(0.1, -9.81);
        excitation->addFrameAcceleration(tau, body);
        EXPECT_NEAR(body.x(), 0.1 - ax, 1e-14) << "tau " << tau;
        EXPECT_NEAR(body.y(), -9.81 - ay, 1e-14) << "tau " << tau;
    }
    EXPECT_EQ(excitation->duration(), 2.0); // the longer component's last non-zero value
}

TEST(BaseExcitation, AFreeBodyMovesRigidlyAgainstTheBase)
{
    // No gravity, no constraints: in the frame of the base every particle accelerates at -a_b(t)
    // and the body does not deform, so v(t) = -integral of a_b: -(t^2, t - 3 t^2 / 2) for t < 1.
    // Velocity Verlet integrates the piecewise-linear a(t) with the trapezoidal rule, exact for linear a.
    test::TemporaryDirectory tmp;
    writeComponents(tmp);
    const auto cloud = test::squareLattice(6, 6, 0.5);
    PeridynamicProperties props;
    props.horizonFactor = 3;
    props.horizon = 1.5;
    SolverSetup<2> setup;
    setup.baseExcitation = readBaseExcitation<2>(Dictionary::parse(componentsDict, "controlDict"), Case(tmp.path()));
    ExplicitSolver<2> solver(cloud, props, std::make_unique<LinearElastic>(2000.0, 1e7, 0.25), std::move(setup));
    StageSettings shaking;
    shaking.groundMotion = true;
    const double dt = 1e-3;
    solver.initialiseAccelerations(solver.bodyAcceleration(shaking, 0.0));
    for (int n = 1; n <= 900; ++n) solver.step(dt, 0.0, solver.bodyAcceleration(shaking, n * dt));
    const double t = 0.9;
    for (const auto& v : solver.state().v) {
        EXPECT_NEAR(v.x(), -t * t, 1e-9);
        EXPECT_NEAR(v.y(), -(t - 1.5 * t * t), 1e-9);
    }
}

TEST(BaseExcitation, UniformFromConstantGroundMotionWithoutTheKey)
{
    test::TemporaryDirectory tmp;
    TimeSeriesTable table({0, 1}, {0, 3});
    table.direction = Vector3(0.6, 0.8, 0);
    std::filesystem::create_directories(tmp.path() / "constant");
    table.write(tmp.path() / "constant" / "groundMotion");
    const auto excitation = readBaseExcitation<2>(Dictionary::parse("endTime 1;", "controlDict"), Case(tmp.path()));
    Eigen::Vector2d body = Eigen::Vector2d::Zero();
    excitation->addFrameAcceleration(0.5, body);
    EXPECT_NEAR(body.x(), -1.5 * 0.6, 1e-15);
    EXPECT_NEAR(body.y(), -1.5 * 0.8, 1e-15);
    EXPECT_NE(excitation->describe().find("constant/groundMotion: 2 samples"), std::string::npos) << excitation->describe();
}

TEST(BaseExcitation, AnUnknownTypeListsTheKnownOnes)
{
    test::TemporaryDirectory tmp;
    const std::string message = test::errorOf(
        [&] { (void)readBaseExcitation<2>(Dictionary::parse("baseExcitation { type component; }", "controlDict"), Case(tmp.path())); });
    for (const char* known : {"components", "uniform"}) EXPECT_NE(message.find(known), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean 'components'"), std::string::npos) << message;
}
