// Boundary conditions chosen by name: the new type `guided` against the projection it stands for,
// a type registered by the test alone used through the dictionary, and the error for an unknown one.

#include "ErrorOf.hpp"
#include "Lattice.hpp"
#include "peridynamics/BoundaryConditions.hpp"

#include <gtest/gtest.h>

#include <memory>

using namespace periSlide;

namespace {

ParticleCloud cloudWithSets(int nz = 0)
{
    auto cloud = test::squareLattice(4, 3, 0.5, nz);
    cloud.sets["left"] = {0, 4, 8};
    cloud.sets["corner"] = {0};
    return cloud;
}

// A test-only type: halves the velocity (v <- v / 2), registered here, as any new type's file does.
template <int Dim> class HalfSpeed final : public BoundaryCondition<Dim> {
public:
    typename BoundaryCondition<Dim>::Mat projector() const override { return 0.5 * BoundaryCondition<Dim>::Mat::Identity(); }
};
template <int Dim> std::unique_ptr<BoundaryCondition<Dim>> makeHalfSpeed(const Dictionary&)
{
    return std::make_unique<HalfSpeed<Dim>>();
}
const bool halfSpeedRegistered = BoundaryConditionRegistry<2>::add("testHalfSpeed", "v <- v / 2 (test only)", makeHalfSpeed<2>);

} // namespace

TEST(BoundaryConditionTypes, GuidedKeepsOnlyTheComponentAlongItsDirection)
{
    // v <- (v . e) e with e = (3, 4) / 5, computed here by hand for v = (2, -1): v . e = 2/5.
    const auto cloud = cloudWithSets();
    const BoundaryConditions<2> bc(Dictionary::parse("rail { set left; type guided; direction (3 4); }"), cloud);
    std::vector<Eigen::Vector2d> v(cloud.size(), Eigen::Vector2d(2, -1));
    bc.apply(v);
    for (label i : {0, 4, 8}) {
        EXPECT_NEAR(v[i].x(), 0.4 * 0.6, 1e-15);
        EXPECT_NEAR(v[i].y(), 0.4 * 0.8, 1e-15);
    }
    EXPECT_EQ(v[1], Eigen::Vector2d(2, -1)); // not in the set
    ASSERT_EQ(bc.descriptions().size(), 1u);
    EXPECT_NE(bc.descriptions()[0].find("rail: guided on set left (3 particles), direction (0.6 0.8)"), std::string::npos)
        << bc.descriptions()[0];
}

TEST(BoundaryConditionTypes, GuidedIn3DStopsBothComponentsNormalToIt)
{
    const auto cloud = cloudWithSets(2);
    const BoundaryConditions<3> bc(Dictionary::parse("rail { set left; type guided; direction (0 0 2); }"), cloud);
    std::vector<Eigen::Vector3d> v(cloud.size(), Eigen::Vector3d(1, -2, 3));
    bc.apply(v);
    EXPECT_EQ(v[4], Eigen::Vector3d(0, 0, 3));
}

TEST(BoundaryConditionTypes, ComposeOnAParticleOfTwoSets)
{
    // A roller of normal x on the set, and a guided corner along x: the corner cannot move at all
    // ((I - x x^T) then x x^T is zero), the rest of the set slides along y.
    const auto cloud = cloudWithSets();
    const BoundaryConditions<2> bc(Dictionary::parse("side { set left; type roller; normal (1 0); }\n"
                                                     "pin { set corner; type guided; direction (1 0); }"),
                                   cloud);
    std::vector<Eigen::Vector2d> v(cloud.size(), Eigen::Vector2d(1, 2));
    bc.apply(v);
    EXPECT_EQ(v[0], Eigen::Vector2d(0, 0));
    EXPECT_EQ(v[4], Eigen::Vector2d(0, 2));
}

TEST(BoundaryConditionTypes, ATypeRegisteredElsewhereIsUsedByName)
{
    ASSERT_TRUE(halfSpeedRegistered);
    const auto cloud = cloudWithSets();
    const BoundaryConditions<2> bc(Dictionary::parse("slow { set left; type testHalfSpeed; }"), cloud);
    std::vector<Eigen::Vector2d> v(cloud.size(), Eigen::Vector2d(1, -3));
    bc.apply(v);
    EXPECT_EQ(v[8], Eigen::Vector2d(0.5, -1.5));
    EXPECT_EQ(v[2], Eigen::Vector2d(1, -3));
}

TEST(BoundaryConditionTypes, AnUnknownTypeListsTheKnownOnes)
{
    const auto cloud = cloudWithSets();
    const std::string message =
        test::errorOf([&] { BoundaryConditions<2>(Dictionary::parse("b { set left; type fixd; }", "controlDict"), cloud); });
    for (const char* known : {"fixed", "guided", "roller", "velocity"}) EXPECT_NE(message.find(known), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean 'fixed'"), std::string::npos) << message;
    EXPECT_NE(test::errorOf([&] {
                  BoundaryConditions<2>(Dictionary::parse("b { set left; type guided; direction (0 0); }"), cloud);
              }).find("must not be zero"),
              std::string::npos);
}
