// The partial-volume correction (`volumeCorrection true`): an interior particle's neighbour volumes
// against the area of the disc (volume of the ball) of radius delta, the independent number that the
// quadrature of the horizon approximates. The linear rule over the band delta -+ dx/2 is within 3.5 %
// of it from m = delta/dx = 3 on (2D: -3.1, -1.7, -0.5, -0.8, -0.25 % at m = 3-7; 3D: +2.4, +0.8,
// +1.0 % at m = 3-5; 3.6 % at m = 2), where whole cells alone are off by up to 8 % and, cut at delta,
// the rule loses 6-13 % in 2D.

#include "Lattice.hpp"

#include "peridynamics/ReferenceBonds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace periSlide;

namespace {

/// The neighbour volumes of the particle nearest the lattice's centre, over the horizon's measure.
template <int Dim> double familyMeasureRatio(int m, bool volumeCorrection)
{
    const int n = 2 * m + 5; // whole families around the centre
    const ParticleCloud cloud = test::squareLattice(n, n, 1.0, Dim == 3 ? n : 0);
    PeridynamicProperties p;
    p.horizonFactor = m;
    p.horizon = m;
    p.volumeCorrection = volumeCorrection;
    const ReferenceBonds<Dim> r = ReferenceBonds<Dim>::build(cloud, p, "test");
    const std::size_t centre = Dim == 2 ? (n / 2) * n + n / 2 : ((n / 2) * n + n / 2) * n + n / 2;
    double sum = 0;
    for (std::int64_t b = r.families.offsets[centre]; b < r.families.offsets[centre + 1]; ++b) sum += r.bondVolume[b];
    const double measure = Dim == 2 ? std::numbers::pi * m * m : 4.0 / 3.0 * std::numbers::pi * m * m * m;
    return sum / measure;
}

} // namespace

TEST(PartialVolumes, FillTheHorizonsAreaIn2D)
{
    EXPECT_NEAR(familyMeasureRatio<2>(2, true), 1.0, 0.04);
    for (int m = 3; m <= 7; ++m) {
        const double ratio = familyMeasureRatio<2>(m, true);
        EXPECT_NEAR(ratio, 1.0, m >= 5 ? 0.01 : 0.035) << "m = " << m;
    }
    // Whole cells: 80 lattice points within 5 dx, the 8 of (3, 4) and (4, 3) exactly on the horizon
    // among them, against 25 pi = 78.54; 48 within 4 dx against 50.27.
    EXPECT_NEAR(familyMeasureRatio<2>(5, false), 80 / (25 * std::numbers::pi), 1e-12);
    EXPECT_NEAR(familyMeasureRatio<2>(4, false), 48 / (16 * std::numbers::pi), 1e-12);
}

TEST(PartialVolumes, FillTheHorizonsVolumeIn3D)
{
    EXPECT_NEAR(familyMeasureRatio<3>(2, true), 1.0, 0.04);
    for (int m = 3; m <= 5; ++m) EXPECT_NEAR(familyMeasureRatio<3>(m, true), 1.0, 0.035) << "m = " << m;
    EXPECT_NEAR(familyMeasureRatio<3>(3, false), 122 / (36 * std::numbers::pi), 1e-12); // whole cells: +7.9 %
}
