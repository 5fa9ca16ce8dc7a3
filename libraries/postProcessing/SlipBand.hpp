#pragma once
// Where the particle model's slip surface lies against a limit-equilibrium slip circle.
//
// The circle's arc, from its entry to its exit point, is cut into sectors about the circle's
// centre. In each sector the band of plastic strain is located along the ray: the particles of the
// sector whose strain is at least half the sector's largest, and their strain-weighted mean distance
// from the centre, the band's radius there, and their radial extent, the band's width at half its
// peak. Its difference from the circle's radius is the slip
// surface's deviation from the circle in that sector; a sector whose largest strain is below a
// tenth of the whole arc's largest holds no band (the slip did not reach it) and is counted, not
// located. Reference positions are used: the band where it formed in the soil.

#include "core/Field.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace periSlide {

struct SlipBandSector {
    double angle = 0;          // the sector's middle, radians from +x about the centre
    bool located = false;      // a band was found in the sector
    double bandRadius = 0;     // the band's distance from the centre [m]
    double deviation = 0;      // bandRadius - the circle's radius [m]
    double width = 0;          // radial extent of the sector's particles at >= half its peak [m]
    double peakStrain = 0;     // the sector's largest strain
    std::size_t particles = 0; // particles of the sector in the band
};

struct SlipBand {
    std::vector<SlipBandSector> sectors;
    std::size_t located = 0;
    double meanAbsoluteDeviation = 0;    // over the located sectors [m]
    double maximumAbsoluteDeviation = 0; // [m]
    double meanWidth = 0;                // over the located sectors [m]
};

/// The band of `strain` (one value a particle, at the reference positions) along the circle's arc
/// between its points at x = entryX and x = exitX on its lower half, in nSectors sectors. An Error
/// when the arc holds no plastic strain at all.
SlipBand locateSlipBand(const std::vector<Vector3>& reference, const std::vector<double>& strain, const Eigen::Vector2d& centre,
                        double radius, double entryX, double exitX, int nSectors);

} // namespace periSlide
