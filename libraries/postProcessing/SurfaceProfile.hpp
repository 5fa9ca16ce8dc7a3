#pragma once
// The free-surface profile of a granular mass (the sand-column collapse of section 2.5, Fig. 4:
// the deformed profile at 40, 80 and 320 ms): the current configuration x = X + D is cut into bins
// of width `binWidth` along the horizontal direction e, and the profile is the height above the
// ground of the highest particle centre in each bin, plus half a spacing (the particle's own
// extent), so that an undeformed box of height H gives H exactly. Bins without particles have no
// height (written as gaps). The front is the far edge of the last bin, along e, that holds at least
// `minimumCount` particles (so that one ejected particle does not decide it).

#include "core/Field.hpp"

#include <vector>

namespace periSlide {

struct SurfaceProfileSettings {
    double binWidth = 0;
    double halfSpacing = 0;     // added to the highest centre: dx / 2
    double groundLevel = 0;
    int minimumCount = 3;
    Vector3 direction = Vector3::UnitX();
    Vector3 up = Vector3::UnitY();
};

struct SurfaceProfile {
    double origin = 0;                  // coordinate along e of the left edge of bin 0
    std::vector<double> binCentre;      // along e
    std::vector<double> height;         // above the ground; NaN in an empty bin
    std::vector<int> count;
    double front = 0;                   // along e
    double largestHeight = 0;
};

/// The profile of the positions x (current configuration). Bins more than the machine's memory
/// holds are an Error naming the numbers, before any is allocated.
SurfaceProfile surfaceProfile(const std::vector<Vector3>& x, const SurfaceProfileSettings& settings);

/// The number of bins the profile of x takes (a double: a bin width far too small gives more than
/// an integer holds), and the bytes they take.
double surfaceProfileBins(const std::vector<Vector3>& x, const SurfaceProfileSettings& settings);
constexpr double surfaceProfileBytesPerBin = 2 * sizeof(double) + sizeof(int);

} // namespace periSlide
