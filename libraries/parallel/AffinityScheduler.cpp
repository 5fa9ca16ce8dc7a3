#include "parallel/AffinityScheduler.hpp"

#include "core/Error.hpp"

#include <limits>
#include <string>

namespace periSlide {

namespace {
constexpr std::uint64_t pack(std::uint64_t begin, std::uint64_t end) { return begin << 32 | end; }
constexpr std::uint64_t beginOf(std::uint64_t bounds) { return bounds >> 32; }
constexpr std::uint64_t endOf(std::uint64_t bounds) { return bounds & 0xffffffffu; }
} // namespace

void AffinityScheduler::reset(std::int64_t nItems, int nThreads)
{
    if (nThreads < 1 || nItems < 0 || nItems > std::numeric_limits<std::uint32_t>::max())
        throw Error("AffinityScheduler: " + std::to_string(nItems) + " items for " + std::to_string(nThreads) + " threads");
    // The same loop again (same items and threads) after a complete round: each thread starts with
    // as many items as it processed in that round, so that a steady difference in speed between the
    // cores moves the split instead of being stolen anew every round (a stolen item's data goes to
    // the thief's core and back every step).
    if (nThreads != nThreads_) {
        ranges_ = std::make_unique<Range[]>(nThreads);
        taken_ = std::make_unique<Taken[]>(nThreads); // no takings: the equal split
        nThreads_ = nThreads;
    }
    for (int t = 0; t < nThreads; ++t) {
        const auto [begin, end] = plannedRange(nItems, nThreads, t);
        ranges_[t].bounds.store(pack(static_cast<std::uint64_t>(begin), static_cast<std::uint64_t>(end)), std::memory_order_relaxed);
    }
    for (int t = 0; t < nThreads; ++t) taken_[t].n = 0;
    nItems_ = nItems;
}

std::pair<std::int64_t, std::int64_t> AffinityScheduler::plannedRange(std::int64_t nItems, int nThreads, int thread) const
{
    bool reuse = nThreads == nThreads_ && nItems == nItems_;
    std::int64_t sum = 0;
    if (reuse) {
        for (int t = 0; t < nThreads; ++t) sum += taken_[t].n;
        reuse = sum == nItems;
    }
    if (!reuse) return {nItems * thread / nThreads, nItems * (thread + 1) / nThreads};
    std::int64_t begin = 0;
    for (int t = 0; t < thread; ++t) begin += taken_[t].n;
    return {begin, begin + taken_[thread].n};
}

bool AffinityScheduler::next(int thread, std::int64_t& item)
{
    // The ranges only hand out indices: the items' data is ordered by the barrier after the loop.
    std::atomic<std::uint64_t>& own = ranges_[thread].bounds;
    std::uint64_t bounds = own.load(std::memory_order_relaxed);
    while (beginOf(bounds) < endOf(bounds)) {
        if (own.compare_exchange_weak(bounds, pack(beginOf(bounds) + 1, endOf(bounds)), std::memory_order_relaxed)) {
            item = static_cast<std::int64_t>(beginOf(bounds));
            ++taken_[thread].n;
            return true;
        }
    }
    for (;;) {
        int victim = -1;
        std::uint64_t victimBounds = 0, most = 0;
        for (int t = 0; t < nThreads_; ++t) {
            const std::uint64_t b = ranges_[t].bounds.load(std::memory_order_relaxed);
            if (endOf(b) > beginOf(b) && endOf(b) - beginOf(b) > most) {
                most = endOf(b) - beginOf(b);
                victim = t;
                victimBounds = b;
            }
        }
        if (victim < 0) return false;
        if (ranges_[victim].bounds.compare_exchange_weak(victimBounds, pack(beginOf(victimBounds), endOf(victimBounds) - 1),
                                                         std::memory_order_relaxed)) {
            item = static_cast<std::int64_t>(endOf(victimBounds) - 1);
            ++taken_[thread].n;
            return true;
        }
    }
}

} // namespace periSlide
