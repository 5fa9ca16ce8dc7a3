// Families (section 2.1) from the cell list against a brute-force search over every pair of an
// irregular cloud, in 2D and 3D; the CSR layout (sorted neighbours, the reverse bond of each
// bond); and the lattice counts of the points within 3 dx: 28 in 2D and 122 in 3D (the lattice
// points of the disc and the ball of radius 3, less the centre), those exactly at 3 dx included.

#include "Lattice.hpp"

#include "peridynamics/Families.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

using namespace periSlide;

namespace {

std::vector<Vector3> randomCloud(std::size_t n, int nDim, std::uint32_t seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vector3> X(n, Vector3::Zero());
    for (auto& x : X) {
        x.x() = 3.0 * u(rng); // a box 3 x 1 (x 1): cells of unequal counts per direction
        x.y() = u(rng);
        if (nDim == 3) x.z() = u(rng);
    }
    return X;
}

void expectSameAsBruteForce(const std::vector<Vector3>& X, int nDim, double horizon)
{
    const Families f = buildFamilies(X, nDim, horizon);
    ASSERT_EQ(f.nParticles(), X.size());
    std::size_t bonds = 0;
    for (std::size_t i = 0; i < X.size(); ++i) {
        std::vector<std::int32_t> expected;
        for (std::size_t j = 0; j < X.size(); ++j)
            if (j != i && (X[j] - X[i]).head(nDim).norm() <= horizon) expected.push_back(static_cast<std::int32_t>(j));
        const std::vector<std::int32_t> found(f.neighbours.begin() + f.offsets[i], f.neighbours.begin() + f.offsets[i + 1]);
        ASSERT_EQ(found, expected) << "particle " << i; // (expected is in index order: the CSR's order)
        bonds += expected.size();
    }
    EXPECT_EQ(f.nBonds(), bonds);
    for (std::size_t i = 0; i < X.size(); ++i)
        for (std::int64_t b = f.offsets[i]; b < f.offsets[i + 1]; ++b) {
            const std::int64_t r = f.reverse[b];
            const std::size_t j = static_cast<std::size_t>(f.neighbours[b]);
            ASSERT_TRUE(r >= f.offsets[j] && r < f.offsets[j + 1]) << "bond " << b;
            ASSERT_EQ(static_cast<std::size_t>(f.neighbours[r]), i) << "bond " << b;
            ASSERT_EQ(f.reverse[r], b) << "bond " << b;
        }
}

} // namespace

TEST(Families, CellListEqualsBruteForceOnAnIrregularCloud2D)
{
    const auto X = randomCloud(1500, 2, 11);
    for (const double horizon : {0.02, 0.07, 0.4}) expectSameAsBruteForce(X, 2, horizon);
}

TEST(Families, CellListEqualsBruteForceOnAnIrregularCloud3D)
{
    const auto X = randomCloud(1200, 3, 12);
    for (const double horizon : {0.05, 0.15, 0.6}) expectSameAsBruteForce(X, 3, horizon);
}

TEST(Families, LatticePointsAtTheHorizonAreIn)
{
    const double dx = 0.1;
    const auto square = test::squareLattice(11, 11, dx);
    const Families f2 = buildFamilies(square.positions, 2, 3 * dx);
    EXPECT_EQ(f2.familySize(5 * 11 + 5), 28);
    EXPECT_EQ(f2.maxFamilySize(), 28);
    const auto cube = test::squareLattice(9, 9, dx, 9);
    const Families f3 = buildFamilies(cube.positions, 3, 3 * dx);
    EXPECT_EQ(f3.familySize(4 * 81 + 4 * 9 + 4), 122);
    EXPECT_EQ(f3.maxFamilySize(), 122);
}
