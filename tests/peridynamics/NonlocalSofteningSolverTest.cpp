// The solver's part of the over-nonlocal softening: before a step it sets every bond's nonlocalShift
// to m (<epsBar>_delta - epsBar_bond) from the previous step's values. A hand computation on a square
// lattice (dx = 1, delta = 3 dx, constant influence: an interior family is 28 points and the particle
// itself, 29 equal weights): one particle's bonds at epsBar = 1, every other bond at 0, at rest.

#include "Lattice.hpp"

#include "constitutive/DruckerPrager.hpp"
#include "core/Dictionary.hpp"
#include "peridynamics/ExplicitSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace periSlide;

TEST(NonlocalSofteningSolver, TheShiftOfEveryBondIsTheWeightTimesTheFamilyAverageLessItsOwnStrain)
{
    const ParticleCloud cloud = test::squareLattice(15, 15, 1.0);
    const auto properties = PeridynamicProperties::read(Dictionary::parse("horizonFactor 3;", "peridynamicProperties"), cloud.dx);
    auto material = ConstitutiveModelRegistry::New(Dictionary::parse(
        "model druckerPrager; rho 2000; E 30e6; nu 0.25; cohesion 1e4; frictionAngle 30; dilationAngle 0; cone planeStrain; "
        "softeningDisplacement 1; residualCohesion 5e3; nonlocalSoftening { averaging family; weight 2; }",
        "materialProperties"));
    ExplicitSolver<2> solver(cloud, properties, std::move(material), Eigen::Vector2d::Zero());
    const Families& f = solver.model().families();
    auto& bonds = solver.state().bonds;
    const std::size_t stride = bonds.stride, centre = 7 * 15 + 7;
    double* epsBar = bonds.internal.data() + DruckerPrager::equivalentPlasticStrain * stride;
    const double* shift = bonds.internal.data() + DruckerPrager::nonlocalShift * stride;
    for (std::int64_t b = f.offsets[centre]; b < f.offsets[centre + 1]; ++b) epsBar[b] = 1.0;
    solver.initialiseAccelerations(Eigen::Vector2d::Zero());
    solver.step(1e-4, 0, Eigen::Vector2d::Zero()); // at rest: no strain, every bond elastic
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const double r = (cloud.positions[i] - cloud.positions[centre]).norm();
        const double average = r <= 3.0 + 1e-9 ? 1.0 / 29.0 : 0.0;
        for (std::int64_t b = f.offsets[i]; b < f.offsets[i + 1]; ++b) {
            const double own = i == centre ? 1.0 : 0.0;
            ASSERT_NEAR(shift[b], 2.0 * (average - own), 1e-15) << "particle " << i << " bond " << b;
            ASSERT_EQ(epsBar[b], own) << "the bond's own plastic strain is left alone";
        }
    }
}
