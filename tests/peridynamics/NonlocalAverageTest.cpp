// The family average of the over-nonlocal softening against a hand computation on a square
// lattice (dx = 1, delta = 2: an interior family is the 12 points within two spacings and the
// particle itself): a uniform field is unchanged, at the free surface too; a spike at one particle
// is spread over its horizon with the weights omega V / sum(omega V), and nowhere beyond it.

#include "Lattice.hpp"

#include "peridynamics/NonlocalAverage.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace periSlide;

namespace {

struct Grid {
    ParticleCloud cloud = test::squareLattice(11, 11, 1.0);
    Families families = buildFamilies(cloud.positions, 2, 2.0);
    std::size_t index(int i, int j) const { return static_cast<std::size_t>(j * 11 + i); }
};

} // namespace

TEST(NonlocalAverage, AUniformFieldIsUnchangedAlsoAtTheFreeSurface)
{
    Grid s;
    for (const char* name : {"constant", "gaussian", "inverseDistance"}) {
        const NonlocalAverage average(s.families, s.cloud.positions, s.cloud.volumes, InfluenceFunction::byName(name, 2.0));
        const std::vector<double> out = average(std::vector<double>(s.cloud.size(), 0.37));
        for (std::size_t i = 0; i < out.size(); ++i) ASSERT_NEAR(out[i], 0.37, 1e-15) << name << " particle " << i;
    }
}

TEST(NonlocalAverage, ASpikeIsSpreadOverTheHorizonWithTheHandWeights)
{
    Grid s;
    const std::size_t centre = s.index(5, 5);
    std::vector<double> spike(s.cloud.size(), 0.0);
    spike[centre] = 1.0;
    // Constant influence: 13 equal weights (the particle and its 12 neighbours within delta).
    const NonlocalAverage constant(s.families, s.cloud.positions, s.cloud.volumes, InfluenceFunction::byName("constant", 2.0));
    const std::vector<double> c = constant(spike);
    for (int j = 0; j < 11; ++j)
        for (int i = 0; i < 11; ++i) {
            const double r = std::hypot(i - 5, j - 5);
            EXPECT_NEAR(c[s.index(i, j)], r <= 2.0 + 1e-12 ? 1.0 / 13.0 : 0.0, 1e-15) << i << " " << j;
        }
    // Gaussian exp(-(r/delta)^2): an interior particle's weights sum to
    // 1 + 4 e^-1/4 (r = 1) + 4 e^-1/2 (r = sqrt 2) + 4 e^-1 (r = 2).
    const double sum = 1 + 4 * std::exp(-0.25) + 4 * std::exp(-0.5) + 4 * std::exp(-1.0);
    const NonlocalAverage gaussian(s.families, s.cloud.positions, s.cloud.volumes, InfluenceFunction::byName("gaussian", 2.0));
    const std::vector<double> g = gaussian(spike);
    EXPECT_NEAR(g[centre], 1 / sum, 1e-15);
    EXPECT_NEAR(g[s.index(6, 5)], std::exp(-0.25) / sum, 1e-15);
    EXPECT_NEAR(g[s.index(6, 6)], std::exp(-0.5) / sum, 1e-15);
    EXPECT_NEAR(g[s.index(5, 3)], std::exp(-1.0) / sum, 1e-15);
    EXPECT_EQ(g[s.index(7, 6)], 0.0); // sqrt 5 > delta
    // Interior families are alike, so the spike's integral is kept: sum V <f> = V f.
    double total = 0;
    for (double v : g) total += v;
    EXPECT_NEAR(total, 1.0, 1e-14);
}
