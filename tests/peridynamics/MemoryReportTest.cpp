// The memory report of the bond-associated model (arrays(), printed by pdBenchmark): every array it
// names holds the bytes a count from the cloud gives (particles, bonds, and the pair blocks and
// reference data of the distinct neighbourhoods, counted here from the lattice's geometry), and nothing it holds is
// left out of the total (the bytes per bond that pdBenchmark prints).

#include "Lattice.hpp"

#include "constitutive/LinearElastic.hpp"
#include "peridynamics/BondAssociatedModel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

using namespace periSlide;

namespace {

// The neighbourhood of a lattice particle with delta = 3 dx is fixed by how many layers (0 to 3,
// clipped) lie beyond it towards each face: the distinct configurations of the pair blocks.
template <int Dim> std::vector<int> signature(const ParticleCloud& cloud, std::size_t A, const std::array<int, 3>& counts)
{
    std::vector<int> s;
    for (int d = 0; d < Dim; ++d) {
        const int i = static_cast<int>(std::lround(cloud.positions[A][d] / cloud.dx - 0.5));
        s.push_back(std::min(i, 3));
        s.push_back(std::min(counts[d] - 1 - i, 3));
    }
    return s;
}

template <int Dim> void expectArraysCounted(const std::array<int, 3>& counts)
{
    const ParticleCloud cloud = test::squareLattice(counts[0], counts[1], 0.1, Dim == 3 ? counts[2] : 0);
    PeridynamicProperties p;
    p.horizon = 3 * cloud.dx;
    const LinearElastic soil(2000, 20e6, 0.3);
    BondAssociatedModel<Dim> model(cloud, p, soil);
    const std::size_t n = cloud.size(), nb = model.nBonds();
    const auto& fam = model.families();

    // Distinct neighbourhoods and their pair blocks: W in both orders (2 n rows), K_xi^-1 (Dim^2
    // rows), xi (Dim rows) and alpha (one row), each row of n padded to whole vectors of 8 doubles.
    std::map<std::vector<int>, std::size_t> distinct;
    for (std::size_t A = 0; A < n; ++A) distinct.emplace(signature<Dim>(cloud, A, counts), A);
    std::size_t blockDoubles = 0, distinctBonds = 0;
    for (const auto& [s, A] : distinct) {
        const std::size_t m = static_cast<std::size_t>(fam.familySize(A)), padded = (m + 7) / 8 * 8;
        blockDoubles += (2 * m + Dim * Dim + Dim + 1) * padded;
        distinctBonds += m;
    }
    EXPECT_EQ(model.nUniqueBlocks(), Dim == 3 ? 343u : 49u); // 7 per axis: 3 near each face and the interior
    EXPECT_EQ(distinct.size(), model.nUniqueBlocks());

    const std::size_t d = sizeof(double), v = Dim * d;
    const std::map<std::string, std::size_t> expected{
        {"reference positions", n * v},  {"volumes", n * d},
        {"family offsets", (n + 1) * 8}, {"family neighbours", nb * 4},
        {"reverse bonds", nb * 8},       {"bond volumes", nb * d},
        {"influence", nb * d},
        // K_xi^-1, m and alpha once per distinct neighbourhood, as the pair blocks
        {"K_xi^-1", distinctBonds * Dim * v}, {"force-state vectors m", distinctBonds * v},
        {"energy shares alpha", distinctBonds * d},
        {"reference-data offsets", n * 8}, {"private reference-data flags", n},
        {"inverse volumes", n * d},      {"reference intact flags", nb},
        {"pair-block offsets", n * 8},   {"pair-block owners", n * 8},
        {"pair blocks", blockDoubles * d}, {"private-block flags", n},
        {"inverted flags", n},           {"force states t", nb * v}};
    std::set<std::string> named;
    std::size_t total = 0;
    for (const auto& a : model.arrays()) {
        EXPECT_TRUE(named.insert(a.name).second) << a.name << " twice";
        total += a.bytes;
        if (a.name == "threads' scratch") continue; // grows with the threads that ran a step: none yet
        const auto it = expected.find(a.name);
        ASSERT_NE(it, expected.end()) << "an array the count here does not know: " << a.name;
        EXPECT_EQ(a.bytes, it->second) << a.name;
    }
    EXPECT_EQ(named.size(), expected.size() + 1) << "an array of the count is not reported";
    std::size_t sum = 0;
    for (const auto& [name, bytes] : expected) sum += bytes;
    EXPECT_EQ(total, sum); // no scratch before the first step

    // After a step the scratch is counted too, and the rest is unchanged.
    auto state = model.initialState();
    std::vector<Eigen::Matrix<double, Dim, 1>> f;
    model.computeForces(model.referencePositions(), state, f);
    std::size_t after = 0, scratch = 0;
    for (const auto& a : model.arrays()) {
        after += a.bytes;
        if (a.name == "threads' scratch") scratch = a.bytes;
    }
    EXPECT_GT(scratch, 0u);
    EXPECT_EQ(after, sum + scratch);
}

} // namespace

TEST(MemoryReport, BondAssociatedArraysMatchTheirCount2D) { expectArraysCounted<2>({12, 10, 0}); }

TEST(MemoryReport, BondAssociatedArraysMatchTheirCount3D) { expectArraysCounted<3>({9, 8, 10}); }
