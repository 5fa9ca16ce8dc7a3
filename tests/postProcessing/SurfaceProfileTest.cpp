// The free-surface profile against shapes whose profile is known by construction: a staircase of
// lattice columns (the height of each step, the front at its far edge), and one particle thrown
// far ahead, which must not move the front.

#include "postProcessing/SurfaceProfile.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace periSlide;

namespace {
// Cell-centred lattice columns i = 0..n-1 of width dx, column i holding rows[i] particles.
std::vector<Vector3> staircase(const std::vector<int>& rows, double dx)
{
    std::vector<Vector3> x;
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (int j = 0; j < rows[i]; ++j) x.emplace_back((static_cast<double>(i) + 0.5) * dx, (j + 0.5) * dx, 0.0);
    return x;
}
} // namespace

TEST(SurfaceProfile, StaircaseGivesEachStepsHeightAndTheFrontAtItsEdge)
{
    const double dx = 0.001;
    const std::vector<int> rows{50, 50, 40, 40, 30, 30, 10, 10, 4, 4};
    SurfaceProfileSettings s;
    s.binWidth = 2 * dx;
    s.halfSpacing = 0.5 * dx;
    const auto p = surfaceProfile(staircase(rows, dx), s);
    ASSERT_EQ(p.height.size(), 5u);
    for (std::size_t b = 0; b < 5; ++b) {
        EXPECT_NEAR(p.height[b], rows[2 * b] * dx, 1e-15) << "bin " << b;
        EXPECT_NEAR(p.binCentre[b], (2.0 * b + 1) * dx, 1e-15);
        EXPECT_EQ(p.count[b], 2 * rows[2 * b]);
    }
    EXPECT_NEAR(p.front, 10 * dx, 1e-15);
    EXPECT_NEAR(p.largestHeight, 50 * dx, 1e-15);
}

TEST(SurfaceProfile, OneEjectedParticleDoesNotMoveTheFront)
{
    const double dx = 0.001;
    auto x = staircase({20, 20, 20, 20}, dx);
    x.emplace_back(0.0205, 0.0005, 0.0); // far ahead of the 4 mm wide block
    SurfaceProfileSettings s;
    s.binWidth = 2 * dx;
    s.halfSpacing = 0.5 * dx;
    const auto p = surfaceProfile(x, s);
    EXPECT_NEAR(p.front, 4 * dx, 1e-15);
    EXPECT_EQ(p.count.back(), 1);
    EXPECT_TRUE(std::isnan(p.height[5])); // empty bins between the block and the particle
}
