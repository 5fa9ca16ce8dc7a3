// The slip band located against bands of plastic strain whose place and width are known: a band
// along the circle itself, one along a concentric circle 0.6 m outside it, and one along a circle of another
// centre, whose distance from the first centre along each ray is the ray-circle intersection.

#include "postProcessing/SlipBand.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace periSlide;

namespace {

const Eigen::Vector2d centre(28, 26);
const double radius = 21.5;

/// A lattice at 0.125 m over a box [0, 60] x [0, 15] that holds the whole arc.
std::vector<Vector3> lattice()
{
    std::vector<Vector3> p;
    for (double x = 0.0625; x < 60; x += 0.125)
        for (double y = 0.0625; y < 15; y += 0.125) p.emplace_back(x, y, 0);
    return p;
}

/// Plastic strain in a Gaussian band of half-width w about the circle (c, R).
std::vector<double> bandAlong(const std::vector<Vector3>& X, const Eigen::Vector2d& c, double R, double w)
{
    std::vector<double> strain;
    for (const auto& x : X) {
        const double d = (x.head<2>() - c).norm() - R;
        strain.push_back(0.05 * std::exp(-d * d / (w * w)));
    }
    return strain;
}

/// Where the circle's arc meets y = 15 (the entry and exit of a circle through the box's top).
std::pair<double, double> arcEnds()
{
    const double h = std::sqrt(radius * radius - (centre.y() - 15) * (centre.y() - 15));
    return {centre.x() - h, centre.x() + h};
}

} // namespace

TEST(SlipBand, BandOnTheCircleDeviatesByLessThanTheLattice)
{
    const auto X = lattice();
    const auto [entry, exit] = arcEnds();
    const auto band = locateSlipBand(X, bandAlong(X, centre, radius, 0.75), centre, radius, entry, exit, 20);
    ASSERT_EQ(band.sectors.size(), 20u);
    EXPECT_EQ(band.located, 20u);
    EXPECT_LT(band.maximumAbsoluteDeviation, 0.03); // a quarter of the spacing
    for (const auto& s : band.sectors) EXPECT_GT(s.particles, 20u);
    // A Gaussian exp(-d^2/w^2) is at half its peak at |d| = w sqrt(ln 2): width 2 w sqrt(ln 2),
    // within a lattice spacing and the sector's obliquity.
    EXPECT_NEAR(band.meanWidth, 2 * 0.75 * std::sqrt(std::log(2.0)), 0.15);
}

TEST(SlipBand, ConcentricBandOutsideTheCircleIsFoundAtItsRadius)
{
    const auto X = lattice();
    const auto [entry, exit] = arcEnds();
    const auto band = locateSlipBand(X, bandAlong(X, centre, radius + 0.6, 0.75), centre, radius, entry, exit, 16);
    // The sectors that still hold the band inside the box (the outer circle meets y = 15 later).
    ASSERT_GE(band.located, 14u);
    for (const auto& s : band.sectors) {
        if (s.located) {
            EXPECT_NEAR(s.deviation, 0.6, 0.03);
        }
    }
}

TEST(SlipBand, BandAlongAnotherCircleFollowsTheRayIntersection)
{
    const auto X = lattice();
    const auto [entry, exit] = arcEnds();
    const Eigen::Vector2d other = centre + Eigen::Vector2d(1.0, 0.5);
    const double otherRadius = radius + 0.3;
    const auto band = locateSlipBand(X, bandAlong(X, other, otherRadius, 0.5), centre, radius, entry, exit, 24);
    ASSERT_GE(band.located, 20u);
    for (const auto& s : band.sectors) {
        if (!s.located) continue;
        // |centre + t u - other| = otherRadius along u = (cos a, sin a).
        const Eigen::Vector2d u(std::cos(s.angle), std::sin(s.angle));
        const Eigen::Vector2d q = centre - other;
        const double b = u.dot(q);
        const double t = -b + std::sqrt(b * b - q.squaredNorm() + otherRadius * otherRadius);
        // Half a sector's angle times the band's slope across the ray bounds the centroid's offset.
        EXPECT_NEAR(s.bandRadius, t, 0.06) << "at angle " << s.angle;
    }
    EXPECT_GT(band.maximumAbsoluteDeviation, 0.5); // the other circle is up to ~1.4 m away
}

TEST(SlipBand, SectorsWithoutStrainAreNotLocatedAndNoStrainIsAnError)
{
    const auto X = lattice();
    const auto [entry, exit] = arcEnds();
    auto strain = bandAlong(X, centre, radius, 0.75);
    // Only the uphill half of the arc has yielded.
    for (std::size_t i = 0; i < X.size(); ++i)
        if (X[i].x() > centre.x() - 5) strain[i] = 0;
    const auto band = locateSlipBand(X, strain, centre, radius, entry, exit, 10);
    EXPECT_GT(band.located, 0u);
    EXPECT_LT(band.located, 10u);
    for (const auto& s : band.sectors) {
        if (centre.x() + radius * std::cos(s.angle) > centre.x() - 4) {
            EXPECT_FALSE(s.located);
        }
    }
    EXPECT_THROW(locateSlipBand(X, std::vector<double>(X.size(), 0.0), centre, radius, entry, exit, 10), Error);
    EXPECT_THROW(locateSlipBand(X, std::vector<double>(3, 0.0), centre, radius, entry, exit, 10), Error);
}
