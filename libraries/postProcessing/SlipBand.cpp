#include "postProcessing/SlipBand.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace periSlide {

namespace {

// The angle about the centre of the circle's point at x on its lower half.
double lowerArcAngle(const Eigen::Vector2d& centre, double radius, double x)
{
    const double dx = std::clamp(x - centre.x(), -radius, radius);
    return std::atan2(-std::sqrt(radius * radius - dx * dx), dx);
}

} // namespace

SlipBand locateSlipBand(const std::vector<Vector3>& reference, const std::vector<double>& strain, const Eigen::Vector2d& centre,
                        double radius, double entryX, double exitX, int nSectors)
{
    if (reference.size() != strain.size())
        throw Error("slip band: " + std::to_string(strain.size()) + " strains for " + std::to_string(reference.size()) + " particles");
    if (nSectors < 1 || !(radius > 0)) throw Error("slip band: needs at least one sector and a positive radius");
    double from = lowerArcAngle(centre, radius, entryX), to = lowerArcAngle(centre, radius, exitX);
    if (from > to) std::swap(from, to);
    const double width = (to - from) / nSectors;

    // Each particle's sector, or -1 outside the arc's angles.
    std::vector<int> sectorOf(reference.size(), -1);
    std::vector<double> peak(nSectors, 0.0);
    for (std::size_t i = 0; i < reference.size(); ++i) {
        const Eigen::Vector2d r = reference[i].head<2>() - centre;
        const double angle = std::atan2(r.y(), r.x());
        if (!(angle >= from && angle < to) || !(strain[i] > 0)) continue;
        const int k = std::min(nSectors - 1, static_cast<int>((angle - from) / width));
        sectorOf[i] = k;
        peak[k] = std::max(peak[k], strain[i]);
    }
    const double arcPeak = *std::max_element(peak.begin(), peak.end());
    if (!(arcPeak > 0)) throw Error("slip band: no plastic strain along the circle's arc (the slope has not yielded there)");

    std::vector<double> weight(nSectors, 0.0), weightedRadius(nSectors, 0.0);
    std::vector<double> inner(nSectors, std::numeric_limits<double>::infinity()), outer(nSectors, 0.0);
    std::vector<std::size_t> count(nSectors, 0);
    for (std::size_t i = 0; i < reference.size(); ++i) {
        const int k = sectorOf[i];
        if (k < 0 || strain[i] < 0.5 * peak[k]) continue;
        const double r = (reference[i].head<2>() - centre).norm();
        weight[k] += strain[i];
        weightedRadius[k] += strain[i] * r;
        inner[k] = std::min(inner[k], r);
        outer[k] = std::max(outer[k], r);
        ++count[k];
    }
    SlipBand band;
    double sum = 0, widths = 0;
    for (int k = 0; k < nSectors; ++k) {
        SlipBandSector s;
        s.angle = from + (k + 0.5) * width;
        s.peakStrain = peak[k];
        s.located = peak[k] >= 0.1 * arcPeak;
        if (s.located) {
            s.bandRadius = weightedRadius[k] / weight[k];
            s.deviation = s.bandRadius - radius;
            s.width = outer[k] - inner[k];
            s.particles = count[k];
            widths += s.width;
            ++band.located;
            sum += std::abs(s.deviation);
            band.maximumAbsoluteDeviation = std::max(band.maximumAbsoluteDeviation, std::abs(s.deviation));
        }
        band.sectors.push_back(s);
    }
    band.meanAbsoluteDeviation = sum / static_cast<double>(band.located);
    band.meanWidth = widths / static_cast<double>(band.located);
    return band;
}

} // namespace periSlide
