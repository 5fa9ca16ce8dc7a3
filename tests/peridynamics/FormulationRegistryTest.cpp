// The formulation chosen by name: one registered by the test alone is built by the solver from
// the dictionary's `formulation`, and an unknown name lists the known ones.

#include "Lattice.hpp"
#include "PropertiesError.hpp"
#include "constitutive/LinearElastic.hpp"
#include "peridynamics/BondAssociatedModel.hpp"
#include "peridynamics/ExplicitSolver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

using namespace periSlide;

namespace {

int built = 0;
// A test-only formulation: the bond-associated model, counted. A new formulation's file registers
// its own model the same way.
template <int Dim>
std::unique_ptr<PeridynamicModel<Dim>> makeCounted(const ParticleCloud& cloud, const PeridynamicProperties& properties,
                                                   const ConstitutiveModel& material)
{
    ++built;
    return std::make_unique<BondAssociatedModel<Dim>>(cloud, properties, material);
}
const bool registered2 = PeridynamicModelRegistry<2>::add("testCounted", "bondAssociated, counted (test only)", makeCounted<2>);
const bool registered3 = PeridynamicModelRegistry<3>::add("testCounted", "bondAssociated, counted (test only)", makeCounted<3>);

} // namespace

TEST(FormulationRegistry, AFormulationRegisteredElsewhereIsBuiltFromTheDictionary)
{
    ASSERT_TRUE(registered2 && registered3);
    const double dx = 0.25;
    const auto cloud = test::squareLattice(20, 20, dx);
    const auto properties = PeridynamicProperties::read(Dictionary::parse("formulation testCounted;"), dx);
    EXPECT_EQ(properties.formulation, "testCounted");
    built = 0;
    ExplicitSolver<2> solver(cloud, properties, std::make_unique<LinearElastic>(2000.0, 1e7, 0.25), Eigen::Vector2d::Zero());
    EXPECT_EQ(built, 1);
    // The model it built is a working one: under a homogeneous deformation x = F X the stress is
    // uniform, so the particles more than two horizons inside the body (whose force involves
    // only full families) feel no force (the patch test), and those at the boundary carry the traction.
    Eigen::Matrix2d F;
    F << 1.001, 0.0004, -0.0002, 0.9995;
    auto& s = solver.state();
    for (std::size_t i = 0; i < cloud.size(); ++i) s.x[i] = F * cloud.positions[i].head<2>();
    std::vector<Eigen::Vector2d> f;
    solver.model().computeForces(s.x, s.bonds, f);
    const double scale = 1e7 * 1e-3 / dx; // E strain / dx
    const double delta = properties.horizon, L = 20 * dx;
    double worstInterior = 0, largestBoundary = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const auto& X = cloud.positions[i];
        const bool interior = X.x() > 2 * delta && X.x() < L - 2 * delta && X.y() > 2 * delta && X.y() < L - 2 * delta;
        double& worst = interior ? worstInterior : largestBoundary;
        worst = std::max(worst, f[i].norm() / scale);
    }
    EXPECT_LT(worstInterior, 1e-12);
    EXPECT_GT(largestBoundary, 1e-3);
}

TEST(FormulationRegistry, AnUnknownFormulationListsTheKnownOnes)
{
    const std::string message = test::peridynamicPropertiesError("formulation bondAssociate;");
    for (const char* known : {"bondAssociated", "correspondence"}) EXPECT_NE(message.find(known), std::string::npos) << message;
}
