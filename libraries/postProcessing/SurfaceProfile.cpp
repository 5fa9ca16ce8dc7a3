#include "postProcessing/SurfaceProfile.hpp"

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/MemoryEstimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace periSlide {

namespace {
std::pair<double, double> extent(const std::vector<Vector3>& x, const Vector3& direction)
{
    double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
    for (const auto& p : x) {
        lo = std::min(lo, p.dot(direction));
        hi = std::max(hi, p.dot(direction));
    }
    return {lo, hi};
}
} // namespace

double surfaceProfileBins(const std::vector<Vector3>& x, const SurfaceProfileSettings& s)
{
    if (x.empty()) return 0;
    const auto [lo, hi] = extent(x, s.direction);
    // Bins aligned with multiples of the bin width (the same bins at every time).
    const double origin = std::floor(lo / s.binWidth) * s.binWidth;
    return std::floor((hi - origin) / s.binWidth) + 1;
}

SurfaceProfile surfaceProfile(const std::vector<Vector3>& x, const SurfaceProfileSettings& s)
{
    if (!(s.binWidth > 0)) throw Error("surfaceProfile: the bin width must be positive");
    if (x.empty()) throw Error("surfaceProfile: no particles");
    const double bins = surfaceProfileBins(x, s);
    requireMemory(bins * surfaceProfileBytesPerBin, "surfaceProfile: " + formatNumber(bins) + " bins of " + formatNumber(s.binWidth) + " m", {},
                  "a larger binWidth");
    const auto [lo, hi] = extent(x, s.direction);
    SurfaceProfile out;
    out.origin = std::floor(lo / s.binWidth) * s.binWidth;
    const auto n = static_cast<std::size_t>(bins);
    out.height.assign(n, std::numeric_limits<double>::quiet_NaN());
    out.count.assign(n, 0);
    out.binCentre.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.binCentre[i] = out.origin + (static_cast<double>(i) + 0.5) * s.binWidth;
    for (const auto& p : x) {
        const auto i = std::min(n - 1, static_cast<std::size_t>(std::floor((p.dot(s.direction) - out.origin) / s.binWidth)));
        const double h = p.dot(s.up) - s.groundLevel + s.halfSpacing;
        out.height[i] = out.count[i] == 0 ? h : std::max(out.height[i], h);
        ++out.count[i];
    }
    out.front = out.origin;
    for (std::size_t i = 0; i < n; ++i) {
        if (out.count[i] >= s.minimumCount) out.front = out.origin + static_cast<double>(i + 1) * s.binWidth;
        if (out.count[i] > 0) out.largestHeight = std::max(out.largestHeight, out.height[i]);
    }
    return out;
}

} // namespace periSlide
