#pragma once
// Brute force over all pairs, independent of the library's cell lists: the largest |i - j| of two
// particles at most `horizon` apart (how far in memory a family reaches).

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace periSlide::test {

inline std::size_t bandwidthByBruteForce(const std::vector<Eigen::Vector3d>& p, double horizon)
{
    std::size_t widest = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
            if ((p[i] - p[j]).norm() <= horizon * (1 + 1e-9)) widest = std::max(widest, j - i);
    return widest;
}

} // namespace periSlide::test
