#pragma once
// The order of the particles in memory. Everything the solver does per particle or per bond runs
// over the particles in index order, and a particle's family lies within the horizon: the closer
// its neighbours' indices, the more of what it reads is already in the cache (their positions for
// F_xi, their force states for the gather), and when the threads take contiguous ranges of
// particles, the fewer particles lie near the boundary between two ranges, whose data goes from
// one core to the other every step. A lattice generated row by row along the long side of a slope
// (121 particles a row, 20 rows) puts a neighbour up to 3 x 121 indices away and cuts the slope
// across its whole width between two threads; ordered column by column along the long side, a
// neighbour is at most 3 x 20 indices away and the cut is the slope's height. This is what
// OpenFOAM's renumberMesh does for
// meshes (bandwidth reduction); for particles filling a region, slabs along the longest side of the
// bounding box give it directly, without a graph.
//
// bandwidthReducingOrder sorts by the slab along the longest axis of the bounding box (as wide as
// the lattice's spacing along that axis), then by the coordinate along the second longest axis,
// then the third; ties keep the given order. On a square or cubic lattice a slab is one column of
// lattice points (the points of a column share a coordinate up to round-off: the slab edges lie a
// quarter of a spacing away from them); on a hexagonal lattice (rows along x, dx sqrt(3)/2 apart,
// every other row shifted by dx/2) a slab along x holds a column and the half-shifted column beside
// it, a slab along y one row.

#include "particles/ParticleCloud.hpp"

#include <cstddef>
#include <vector>

namespace periSlide {

/// order[k] = the index of the particle that goes to position k. dx: the lattice spacing (<= 0: the
/// mean spacing, (bounding box measure / number of particles)^(1/nDim)); hexagonal: the rows along
/// y are dx sqrt(3)/2 apart.
std::vector<std::size_t> bandwidthReducingOrder(const std::vector<Vector3>& positions, int nDim, double dx, bool hexagonal = false);
/// The same for a cloud: its positions, nDim, dx and lattice.
std::vector<std::size_t> bandwidthReducingOrder(const ParticleCloud& cloud);

/// Whether the cloud's particles are in bandwidthReducingOrder already (what blockParticles writes).
bool inBandwidthReducingOrder(const ParticleCloud& cloud);

/// values[order[k]] for k = 0..n-1 (values holds one item per particle).
template <class T> std::vector<T> permuted(const std::vector<T>& values, const std::vector<std::size_t>& order)
{
    std::vector<T> out;
    out.reserve(order.size());
    for (const std::size_t k : order) out.push_back(values[k]);
    return out;
}

/// The cloud with its particles in `order` (a permutation of 0..n-1: order[k] = old index of the new
/// particle k): positions, volumes, material and globalId permuted (each must hold one item per
/// particle, or none), set members renumbered (and sorted). Throws Error when `order` is not a
/// permutation of the cloud's particles, or an array or set does not fit them.
ParticleCloud reorderedCloud(const ParticleCloud& cloud, const std::vector<std::size_t>& order);

} // namespace periSlide
