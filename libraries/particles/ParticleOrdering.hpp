#pragma once
// The order of the particles in memory. Everything the solver does per particle or per bond runs
// over the particles in index order, and a particle's family lies within the horizon: the closer
// its neighbours' indices, the more of what it reads is already in the cache (their positions for
// F_xi, their force states for the gather), and when the threads take contiguous ranges of
// particles, the fewer particles lie near the boundary between two ranges, whose data goes from
// one core to the other every step. A lattice generated row by row along the long side of a slope
// (121 particles a row, 20 rows) puts a neighbour up to 3 x 121 indices away and cuts the slope
// across its whole width between two threads; ordered column by column along the long side, a
// neighbour is at most 3 x 20 indices away and the cut is the slope's height. (Measured on the
// tutorial, 2 threads: pdFoam 12-15 % faster.) This is what OpenFOAM's renumberMesh does for
// meshes (bandwidth reduction); for particles filling a region, slabs along the longest side of the
// bounding box give it directly, without a graph.
//
// bandwidthReducingOrder sorts by the slab (width dx) along the longest axis of the bounding box,
// then by the coordinate along the second longest axis, then the third; ties keep the given order.
// On a square or cubic lattice a slab is one column of lattice points (the points of a column share
// a coordinate up to round-off: the slab edges lie a quarter of dx away from them); on a hexagonal
// one a column and the half-shifted column beside it.

#include "particles/ParticleCloud.hpp"

#include <cstddef>
#include <vector>

namespace periSlide {

/// order[k] = the index of the particle that goes to position k. dx <= 0: the mean spacing
/// (bounding box measure / number of particles)^(1/nDim).
std::vector<std::size_t> bandwidthReducingOrder(const std::vector<Vector3>& positions, int nDim, double dx);

/// Whether the cloud's particles are in bandwidthReducingOrder already (what blockParticles writes).
bool inBandwidthReducingOrder(const ParticleCloud& cloud);

/// The cloud with its particles in `order` (a permutation of 0..n-1: order[k] = old index of the new
/// particle k): positions, volumes, material and globalId permuted, set members renumbered (and
/// sorted). Throws Error when `order` is not a permutation of the cloud's particles.
ParticleCloud reorderedCloud(const ParticleCloud& cloud, const std::vector<std::size_t>& order);

} // namespace periSlide
