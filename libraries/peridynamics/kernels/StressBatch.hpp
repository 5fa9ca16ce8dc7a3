#pragma once
// What the fast kernels' stress updates in batches of bonds share (kernels/PlaneStrainStressUpdate.hpp
// in 2D, kernels/StressUpdate3D.hpp in 3D): the batch width, the lanes that are live (intact bonds),
// and the internal variables' rows that the material's batched update reads and writes.

#include "constitutive/ConstitutiveModel.hpp"
#include "peridynamics/BondState.hpp"

#include <cstdint>
#include <cstring>

namespace periSlide::kernels {

/// Bonds updated together: the width of the kernel's material batches (16: two vectors of eight
/// doubles, two independent chains of divisions, whose latency one alone leaves exposed; a
/// material's batch takes any width).
constexpr int stressLanes = 16;
static_assert(stressLanes <= bondRowPadding, "the state's rows have room for a whole batch past the last bond");
static_assert(stressLanes <= 32, "the batches return their inverted lanes as 32 bits");
/// Internal variables per bond at most, for the copies of partial and broken batches.
constexpr int maxInternalVariables = 16;

// Bit c set for the lanes c < count whose flag is set.
inline std::uint32_t invertedLanes(const double* flag, int count)
{
    std::uint32_t mask = 0;
    for (int c = 0; c < count; ++c)
        if (flag[c] != 0.0) mask |= std::uint32_t{1} << c;
    return mask;
}

// The lanes of the bonds b0..b0+count that are updated: intact bonds (not padding, not broken), as
// a double flag (1 or 0), so that the selects of the kernels compare values as wide as the data
// and vectorise. Returns whether all stressLanes lanes are (the common case, from 8-byte reads of
// the flags and one vector fill: flags written lane by lane and then read as a vector stall the
// load, store forwarding).
template <int Dim> bool liveLanes(const BondState<Dim>& state, std::int64_t b0, int count, double* live)
{
    std::uint64_t flags[stressLanes / 8] = {};
    if (count == stressLanes) std::memcpy(flags, state.intact.data() + b0, sizeof flags);
    bool allLive = true;
    for (const std::uint64_t eight : flags) allLive = allLive && eight == 0x0101010101010101ull;
    if (allLive) {
#pragma omp simd
        for (int c = 0; c < stressLanes; ++c) live[c] = 1.0;
    } else {
        for (int c = 0; c < stressLanes; ++c) live[c] = c < count && state.intact[b0 + c] ? 1.0 : 0.0;
    }
    return allLive;
}

// The internal variables of the batch: the state's own rows where all lanes are intact bonds.
// Otherwise qCopy (maxInternalVariables * stressLanes), of which only the live lanes go back
// (storeInternalVariables): a broken bond's variables must not change, and the lanes past `count`
// are the next particle's bonds (perhaps another thread's), here a copy of the first lane's state
// (the material reads and writes all lanes).
template <int Dim, class Batch>
void batchInternalVariables(BondState<Dim>& state, std::int64_t b0, int count, bool allLive, double* qCopy, Batch& batch)
{
    const int nq = state.nInternal;
    const std::size_t st = state.stride;
    batch.qStride = nq > 0 ? st : 0;
    batch.q = nq > 0 ? state.internal.data() + b0 : nullptr;
    if (!allLive && nq > 0) {
        for (int k = 0; k < nq; ++k)
            for (int c = 0; c < stressLanes; ++c) qCopy[k * stressLanes + c] = state.internal[k * st + b0 + (c < count ? c : 0)];
        batch.q = qCopy;
        batch.qStride = stressLanes;
    }
}

// Bond b0 + c's internal variables back from the copy (a batch that was not all live).
template <int Dim> void storeInternalVariables(BondState<Dim>& state, std::int64_t b0, int c, const double* qCopy)
{
    for (int k = 0; k < state.nInternal; ++k) state.internal[k * state.stride + b0 + c] = qCopy[k * stressLanes + c];
}

} // namespace periSlide::kernels
