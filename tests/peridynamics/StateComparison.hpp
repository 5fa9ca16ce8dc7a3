#pragma once
// Comparisons of two bond states shared by the peridynamics tests.

#include "peridynamics/BondState.hpp"

#include <algorithm>
#include <cmath>

namespace periSlide::test {

/// The largest difference of each internal variable between two states, relative to that
/// variable's largest value over the bonds of `b` (cohesion in Pa and plastic strain of order 1e-3
/// alike), the worst over the variables.
template <int Dim> double largestRelativeInternalDifference(const BondState<Dim>& a, const BondState<Dim>& b)
{
    double worst = 0;
    for (int v = 0; v < b.nInternal; ++v) {
        double size = 0, difference = 0;
        for (std::size_t k = 0; k < b.nBonds; ++k) {
            size = std::max(size, std::abs(b.internalVariable(k, v)));
            difference = std::max(difference, std::abs(a.internalVariable(k, v) - b.internalVariable(k, v)));
        }
        if (size > 0) worst = std::max(worst, difference / size);
    }
    return worst;
}

} // namespace periSlide::test
