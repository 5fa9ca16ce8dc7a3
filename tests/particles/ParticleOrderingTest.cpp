// ParticleOrdering: the order blockParticles gives (slabs along the longest side), checked against
// the index of each lattice point worked out by hand, and against the index bandwidth (the largest
// index distance between two particles within the horizon) found by a brute-force search over all
// pairs; reorderedCloud keeps every particle's data and set membership with its position.

#include "particles/ParticleCloud.hpp"
#include "particles/ParticleGenerator.hpp"
#include "particles/ParticleOrdering.hpp"

#include "core/Error.hpp"

#include "IndexBandwidth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

using namespace periSlide;
using periSlide::test::bandwidthByBruteForce;

TEST(ParticleOrdering, ARowByRowLatticeComesOutColumnByColumnAlongItsLongSide)
{
    // 40 x 10 points, dx = 0.5, given row by row (x fastest).
    const int nx = 40, ny = 10;
    const double dx = 0.5;
    std::vector<Vector3> rows;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) rows.emplace_back((i + 0.5) * dx + 1e-13 * j, (j + 0.5) * dx, 0); // x a hair off per row
    const auto order = bandwidthReducingOrder(rows, 2, dx);
    ASSERT_EQ(order.size(), rows.size());
    // Point (i, j) goes to i ny + j: columns along x, upwards within a column.
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) EXPECT_EQ(order[i * ny + j], static_cast<std::size_t>(j * nx + i)) << i << ' ' << j;
    // With horizon 3 dx: a neighbour 3 columns away is 3 ny indices away, 3 rows away 3 nx.
    EXPECT_EQ(bandwidthByBruteForce(rows, 3 * dx), static_cast<std::size_t>(3 * nx));
    EXPECT_EQ(bandwidthByBruteForce(permuted(rows, order), 3 * dx), static_cast<std::size_t>(3 * ny));
    // Tall instead of wide: slabs along y, x within a slab.
    std::vector<Vector3> tall;
    for (const Vector3& p : rows) tall.emplace_back(p.y(), p.x(), 0);
    EXPECT_EQ(bandwidthByBruteForce(permuted(tall, bandwidthReducingOrder(tall, 2, dx)), 3 * dx), static_cast<std::size_t>(3 * ny));
    // Without dx (0: the mean spacing from the bounding box) the same order.
    EXPECT_EQ(bandwidthReducingOrder(rows, 2, 0.0), order);
}

TEST(ParticleOrdering, ThreeDimensionalBlockAndHexagonalLattice)
{
    // 12 x 4 x 6 block given x fastest: slabs along x (the longest side), within a slab by z (the
    // second longest), then y.
    std::vector<Vector3> block;
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 12; ++i) block.emplace_back(i + 0.5, j + 0.5, k + 0.5);
    const auto order = bandwidthReducingOrder(block, 3, 1.0);
    for (int i = 0; i < 12; ++i)
        for (int k = 0; k < 6; ++k)
            for (int j = 0; j < 4; ++j) EXPECT_EQ(order[(i * 6 + k) * 4 + j], static_cast<std::size_t>((k * 4 + j) * 12 + i));
    // Hexagonal, wide: odd rows shifted by dx/2; a slab holds a column and the half-shifted one
    // beside it (8 points), and a neighbour within 2 dx lies at most three slabs on.
    std::vector<Vector3> hex;
    const double h = std::sqrt(3.0) / 2;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 30; ++i) hex.emplace_back(i + 0.5 + 0.5 * (j % 2), (j + 0.5) * h, 0);
    const std::size_t before = bandwidthByBruteForce(hex, 2.0);
    const std::size_t after = bandwidthByBruteForce(permuted(hex, bandwidthReducingOrder(hex, 2, 1.0)), 2.0);
    EXPECT_EQ(before, 2u * 30u + 1u); // two rows up and half a spacing along
    EXPECT_LE(after, 3u * 8u);        // at most three slabs of 8 points on
    // Hexagonal, tall (8 points a row, 30 rows dx sqrt(3)/2 apart): slabs along y one row each, so
    // the row-by-row order is kept; slabs as wide as dx would put two rows into some of them and
    // interleave their points.
    std::vector<Vector3> tall;
    for (int j = 0; j < 30; ++j)
        for (int i = 0; i < 8; ++i) tall.emplace_back(i + 0.5 + 0.5 * (j % 2), (j + 0.5) * h, 0);
    std::vector<std::size_t> identity(tall.size());
    std::iota(identity.begin(), identity.end(), std::size_t{0});
    EXPECT_EQ(bandwidthReducingOrder(tall, 2, 1.0, true), identity);
    EXPECT_GT(bandwidthByBruteForce(permuted(tall, bandwidthReducingOrder(tall, 2, 1.0, false)), 2.0),
              bandwidthByBruteForce(tall, 2.0));
}

TEST(ParticleOrdering, ReorderedCloudKeepsEachParticlesDataAndSets)
{
    ParticleCloud c;
    c.nDim = 2;
    c.dx = 1;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 5; ++i) {
            c.positions.emplace_back(i + 0.5, j + 0.5, 0);
            c.volumes.push_back(1 + 0.1 * static_cast<double>(c.volumes.size()));
            c.material.push_back(i % 2);
            c.globalId.push_back(100 + static_cast<label>(c.globalId.size()));
        }
    c.sets["left"] = {0, 5, 10};  // x = 0.5
    c.sets["corner"] = {4};       // (4.5, 0.5)
    const auto order = bandwidthReducingOrder(c.positions, 2, 1.0);
    const ParticleCloud r = reorderedCloud(c, order);
    ASSERT_EQ(r.size(), c.size());
    for (std::size_t k = 0; k < r.size(); ++k) {
        const std::size_t old = order[k];
        EXPECT_EQ(r.positions[k], c.positions[old]);
        EXPECT_EQ(r.volumes[k], c.volumes[old]);
        EXPECT_EQ(r.material[k], c.material[old]);
        EXPECT_EQ(r.globalId[k], c.globalId[old]);
    }
    // The sets hold the same positions, in ascending index order: the first column is now 0, 1, 2.
    EXPECT_EQ(r.set("left"), (std::vector<label>{0, 1, 2}));
    EXPECT_EQ(r.set("corner"), (std::vector<label>{12})); // column 4, first of 3
    EXPECT_EQ(r.positions[12], Vector3(4.5, 0.5, 0));
    EXPECT_FALSE(inBandwidthReducingOrder(c)); // row by row
    EXPECT_TRUE(inBandwidthReducingOrder(r));
    // Not a permutation, or a set member out of range: an error.
    std::vector<std::size_t> twice = order;
    twice[1] = twice[0];
    EXPECT_THROW(reorderedCloud(c, twice), Error);
    EXPECT_THROW(reorderedCloud(c, std::vector<std::size_t>(order.begin(), order.end() - 1)), Error);
    c.sets["bad"] = {15};
    EXPECT_THROW(reorderedCloud(c, order), Error);
    c.sets.erase("bad");
    c.volumes.pop_back(); // an array of another size
    EXPECT_THROW(reorderedCloud(c, order), Error);
}

TEST(ParticleOrdering, BlockParticlesWritesTheSlopeColumnByColumn)
{
    // The tutorial's slope (121 lattice columns, at most 20 points high): a neighbour within 3 dx is
    // at most 3 columns, 60 indices, away; row by row it would be 3 rows of up to 121.
    Dictionary d = Dictionary::parse(R"(
        dx 0.49;
        regions { soil { type polygon; vertices ((0 0) (60 0) (40 10) (0 10)); } }
    )", "blockParticlesDict");
    const ParticleCloud cloud = generateParticles(d);
    ASSERT_EQ(cloud.size(), 2040u);
    const double dx = 0.49;
    EXPECT_LE(bandwidthByBruteForce(cloud.positions, 3 * dx), 60u);
    std::vector<std::size_t> byRows(cloud.size());
    std::iota(byRows.begin(), byRows.end(), std::size_t{0});
    std::sort(byRows.begin(), byRows.end(), [&](std::size_t a, std::size_t b) {
        const Vector3 &p = cloud.positions[a], &q = cloud.positions[b];
        return p.y() != q.y() ? p.y() < q.y() : p.x() < q.x();
    });
    EXPECT_GE(bandwidthByBruteForce(permuted(cloud.positions, byRows), 3 * dx), 300u);
    // Ids in the written order; x never decreases (the sets are selected in this order: the
    // selector tests of ParticleGeneratorTest run on it).
    for (std::size_t i = 0; i < cloud.size(); ++i) EXPECT_EQ(cloud.globalId[i], static_cast<label>(i));
    for (std::size_t i = 1; i < cloud.size(); ++i) EXPECT_GE(cloud.positions[i].x(), cloud.positions[i - 1].x() - 1e-12);
}
