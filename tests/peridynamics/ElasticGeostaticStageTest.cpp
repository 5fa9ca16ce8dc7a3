// The elasticOnly geostatic stage: a Drucker-Prager column too weak to stand elastically (c = 0,
// phi = 10 deg: the K0 = nu/(1-nu) state lies outside the cone) takes its weight with the model's
// elastic part alone - the same motion as a linear elastic column to round-off, no plastic strain,
// the strength untouched - and the full model applies again in the next stage.

#include "Lattice.hpp"

#include "constitutive/DruckerPrager.hpp"
#include "constitutive/LinearElastic.hpp"
#include "peridynamics/ExplicitSolver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace periSlide;

namespace {

constexpr double rho = 2000, E = 20e6, nu = 0.25, dx = 0.5;

std::unique_ptr<ConstitutiveModel> weakSoil()
{
    return std::make_unique<DruckerPrager>(
        Dictionary::parse("model druckerPrager; rho 2000; E 20e6; nu 0.25; cohesion 0; frictionAngle 10; dilationAngle 0; beta -1;"));
}

std::unique_ptr<ExplicitSolver<2>> column(std::unique_ptr<ConstitutiveModel> material)
{
    const auto cloud = test::squareLattice(12, 24, dx);
    PeridynamicProperties p;
    p.horizon = 3 * dx;
    auto solver = std::make_unique<ExplicitSolver<2>>(cloud, p, std::move(material), Eigen::Vector2d(0, -9.81));
    std::vector<label> base, sides;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const auto& X = cloud.positions[i];
        if (X.y() < 2 * dx) base.push_back(static_cast<label>(i));
        if (X.x() < dx || X.x() > 12 * dx - dx) sides.push_back(static_cast<label>(i));
    }
    solver->setup().boundaryConditions.addFixed(base);
    solver->setup().boundaryConditions.addRoller(sides, Eigen::Vector2d::UnitX());
    return solver;
}

SolverSettings stages(bool elasticOnly, bool thenFull)
{
    SolverSettings s;
    StageSettings geo;
    geo.name = "geostatic";
    geo.geostatic = true;
    geo.duration = 0.3;
    geo.kineticEnergyTolerance = 0; // run the whole duration
    geo.elasticOnly = elasticOnly;
    s.stages = {geo};
    if (thenFull) {
        StageSettings dyn;
        dyn.name = "full";
        s.stages.push_back(dyn);
    }
    s.endTime = thenFull ? 0.4 : 0.3;
    s.logInterval = 1000000;
    return s;
}

double largestPlasticStrain(const ExplicitSolver<2>& solver)
{
    const auto& b = solver.state().bonds;
    double worst = 0;
    for (std::size_t k = 0; k < b.nBonds; ++k) worst = std::max(worst, b.internalVariable(k, DruckerPrager::equivalentPlasticStrain));
    return worst;
}

} // namespace

TEST(ElasticGeostaticStage, MovesLikeTheElasticPartAndLeavesTheStrengthAlone)
{
    const double dt = 1e-3;
    std::ostringstream log;
    auto elastic = column(std::make_unique<LinearElastic>(rho, E, nu));
    elastic->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    elastic->run(stages(false, false), dt, nullptr, log);

    auto elasticOnly = column(weakSoil());
    elasticOnly->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    elasticOnly->run(stages(true, false), dt, nullptr, log);

    auto plastic = column(weakSoil());
    plastic->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    plastic->run(stages(false, false), dt, nullptr, log);

    // The same displacements as the linear elastic column: E and nu go through K and G and back,
    // so the bits may differ; 1e-9 of the largest displacement is far below any plastic effect.
    double largest = 0, difference = 0, plasticDifference = 0;
    const auto& X = elastic->model().referencePositions();
    for (std::size_t i = 0; i < X.size(); ++i) {
        largest = std::max(largest, (elastic->state().x[i] - X[i]).norm());
        difference = std::max(difference, (elasticOnly->state().x[i] - elastic->state().x[i]).norm());
        plasticDifference = std::max(plasticDifference, (plastic->state().x[i] - elastic->state().x[i]).norm());
    }
    std::cout << "largest settlement " << largest << " m; elasticOnly differs by " << difference
              << " m, the full Drucker-Prager column by " << plasticDifference << " m\n";
    EXPECT_GT(largest, 1e-3);
    EXPECT_LT(difference, 1e-9 * largest);
    EXPECT_EQ(largestPlasticStrain(*elasticOnly), 0.0);
    // Without the elastic stage the same column yields: the stage is what kept it elastic.
    EXPECT_GT(largestPlasticStrain(*plastic), 1e-6);
    EXPECT_GT(plasticDifference, 1e-3 * largest);
    for (std::size_t k = 0; k < elasticOnly->state().bonds.nBonds; ++k) {
        const auto& bonds = elasticOnly->state().bonds;
        ASSERT_EQ(bonds.internalVariable(k, DruckerPrager::initialFrictionAngle), 10.0);
        ASSERT_EQ(bonds.internalVariable(k, DruckerPrager::initialCohesion), 0.0);
    }

    // The next stage integrates with the full model again: the column now yields.
    auto thenFull = column(weakSoil());
    thenFull->initialiseAccelerations(Eigen::Vector2d(0, -9.81));
    thenFull->run(stages(true, true), dt, nullptr, log);
    EXPECT_GT(largestPlasticStrain(*thenFull), 1e-6);
    EXPECT_NE(log.str().find("elastic part of druckerPrager only"), std::string::npos) << log.str();
}

// The default damping of the geostatic stage, 2 omega_1 = pi c_p / H, takes H along gravity: a 3D
// body whose gravity is along y (a slope extruded from its x-y section along z) gets the height of
// its y extent, not of its z extent (its width); with gravity along z the z extent, as before.
TEST(ElasticGeostaticStage, DefaultDampingTakesTheHeightAlongGravity)
{
    const auto cloud = test::squareLattice(4, 8, dx, 3); // 2 m x 4 m x 1.5 m
    PeridynamicProperties p;
    p.horizon = 3 * dx;
    const double cp = std::sqrt(LinearElastic(rho, E, nu).pWaveModulus() / rho);
    const ExplicitSolver<3> yUp(cloud, p, std::make_unique<LinearElastic>(rho, E, nu), Eigen::Vector3d(0, -9.81, 0));
    EXPECT_NEAR(yUp.defaultDamping(), std::numbers::pi * cp / (8 * dx), 1e-12 * cp);
    const ExplicitSolver<3> zUp(cloud, p, std::make_unique<LinearElastic>(rho, E, nu), Eigen::Vector3d(0, 0, -9.81));
    EXPECT_NEAR(zUp.defaultDamping(), std::numbers::pi * cp / (3 * dx), 1e-12 * cp);
}
