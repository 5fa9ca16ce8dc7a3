#pragma once
// Work sharing with affinity, for a loop that runs again and again over the same items (every time
// step). The items 0..n-1 are split into one contiguous range per thread, so that each thread works
// on the same items (and their data stays in its core's caches) from one step to the next; a
// thread that has finished its range takes items from the back of the range with the most left
// (work stealing), so that a slower or busier core does not hold the others up, as it does with a
// static schedule. The first split gives every thread the same number of items (within one:
// n t / T to n (t + 1) / T); when the same loop runs again, each thread's range is as long as the
// number of items it processed the last time (the counts, in thread order, not the items a thief
// took), so that a steady imbalance moves the split instead of being stolen anew every round.
// A dynamic schedule balances too, but hands the items to the threads in a new order every step,
// so that their data moves between the cores' caches every step.
//
// Which thread processes an item changes nothing in the results as long as items write disjoint
// data, as the solver's do.

#include <atomic>
#include <cstdint>
#include <memory>
#include <utility>

namespace periSlide {

class AffinityScheduler {
public:
    /// Before each loop, by one thread, with the number of threads that will call next(), ordered
    /// after the previous loop's next() calls and before this loop's (a barrier on each side, as
    /// `omp single` inside the parallel region gives). After a round with the same nItems and
    /// nThreads in which every item was handed out, the ranges are the last round's takings in
    /// thread order; otherwise the equal split.
    void reset(std::int64_t nItems, int nThreads);
    /// The range [begin, end) that reset(nItems, nThreads) would give thread `thread` now (the last
    /// round's takings after a complete round with the same nItems and nThreads, else the equal
    /// split), without changing anything: for other loops over the same items that should keep each
    /// item on the thread that will process it (or has just processed it) here.
    std::pair<std::int64_t, std::int64_t> plannedRange(std::int64_t nItems, int nThreads, int thread) const;
    /// The next item for thread `thread` (0 <= thread < nThreads): the next of its own range, else
    /// the last of the range with the most left; false when no item is left.
    bool next(int thread, std::int64_t& item);

private:
    // One cache line per range, so that the threads' claims do not contend for one line.
    struct alignas(64) Range {
        std::atomic<std::uint64_t> bounds; // begin in the high 32 bits, end in the low 32 bits
    };
    std::unique_ptr<Range[]> ranges_;
    struct alignas(64) Taken {
        std::int64_t n = 0; // items handed to the thread since the last reset (by next(): only that thread)
    };
    std::unique_ptr<Taken[]> taken_;
    std::int64_t nItems_ = -1;
    int nThreads_ = 0;
};

} // namespace periSlide
