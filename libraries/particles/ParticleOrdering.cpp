#include "particles/ParticleOrdering.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace periSlide {

std::vector<std::size_t> bandwidthReducingOrder(const std::vector<Vector3>& positions, int nDim, double dx, bool hexagonal)
{
    const std::size_t n = positions.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    if (n < 2) return order;
    Vector3 lo = positions.front(), hi = positions.front();
    for (const Vector3& p : positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    // The axes from the longest side of the bounding box to the shortest (ties: x before y before z).
    std::array<int, 3> axes = {0, 1, 2};
    const Vector3 extent = hi - lo;
    std::stable_sort(axes.begin(), axes.begin() + nDim, [&](int a, int b) { return extent[a] > extent[b]; });
    if (!(dx > 0)) {
        double measure = 1;
        for (int d = 0; d < nDim; ++d) measure *= extent[d];
        dx = std::pow(measure / static_cast<double>(n), 1.0 / nDim);
        // A cloud flat along an axis (zero measure): the longest side shared out instead.
        if (!(dx > 0) || !std::isfinite(dx)) dx = extent[axes[0]] / static_cast<double>(n);
        if (!(dx > 0)) return order; // all particles at one point
    }
    // Slab index along the longest axis; a lattice column sits a quarter of a spacing inside its slab.
    const int slabAxis = axes[0];
    const double width = slabAxis == 1 ? latticeRowSpacing(hexagonal, dx) : dx;
    std::vector<double> slab(n);
    for (std::size_t i = 0; i < n; ++i) slab[i] = std::floor((positions[i][slabAxis] - lo[slabAxis]) / width + 0.25);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (slab[a] != slab[b]) return slab[a] < slab[b];
        for (int k = 1; k < nDim; ++k) {
            const int d = axes[k];
            if (positions[a][d] != positions[b][d]) return positions[a][d] < positions[b][d];
        }
        return false;
    });
    return order;
}

std::vector<std::size_t> bandwidthReducingOrder(const ParticleCloud& cloud)
{
    return bandwidthReducingOrder(cloud.positions, cloud.nDim, cloud.dx, cloud.lattice == "hexagonal");
}

bool inBandwidthReducingOrder(const ParticleCloud& cloud)
{
    const std::vector<std::size_t> order = bandwidthReducingOrder(cloud);
    for (std::size_t k = 0; k < order.size(); ++k)
        if (order[k] != k) return false;
    return true;
}

ParticleCloud reorderedCloud(const ParticleCloud& cloud, const std::vector<std::size_t>& order)
{
    const std::size_t n = cloud.size();
    if (order.size() != n) throw Error("reorderedCloud: an order of " + std::to_string(order.size()) + " for " + std::to_string(n) + " particles");
    std::vector<label> newIndex(n, -1);
    for (std::size_t k = 0; k < n; ++k) {
        if (order[k] >= n || newIndex[order[k]] >= 0) throw Error("reorderedCloud: the order is not a permutation of the particles");
        newIndex[order[k]] = static_cast<label>(k);
    }
    ParticleCloud out = cloud;
    auto permute = [&](auto& values, const char* name) {
        if (values.empty()) return;
        if (values.size() != n)
            throw Error("reorderedCloud: " + std::to_string(values.size()) + " " + name + " for " + std::to_string(n) + " particles");
        values = permuted(values, order);
    };
    permute(out.volumes, "volumes");
    permute(out.material, "material tags");
    permute(out.globalId, "globalIds");
    out.positions = permuted(cloud.positions, order);
    for (auto& [name, members] : out.sets) {
        for (label& m : members) {
            if (m < 0 || static_cast<std::size_t>(m) >= n)
                throw Error("reorderedCloud: set '" + name + "' holds particle " + std::to_string(m) + " of " + std::to_string(n));
            m = newIndex[static_cast<std::size_t>(m)];
        }
        std::sort(members.begin(), members.end());
    }
    return out;
}

} // namespace periSlide
