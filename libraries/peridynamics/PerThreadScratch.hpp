#pragma once
// One work buffer per OpenMP thread, each allocated (and first written) by the thread that uses
// it, inside the parallel region, never by the master thread for all of them before it. On the
// 2-core VM of the benchmarks, with its two cores far apart (a 500-600 ns round trip of a cache
// line), scratch that the master thread had allocated for the other thread made that thread's
// pair products 40-60 % slower (its stores to the scratch held up the loads that followed them)
// and the two-thread step 0.85 -> 0.71 ms; the same scratch allocated by the master with 8 KiB
// between the threads' parts gained little.

#include <omp.h>

#include <cstddef>
#include <vector>

namespace periSlide {

template <class T> class PerThreadScratch {
public:
    /// Before a parallel region, by one thread: a slot for every thread it may have.
    void prepare()
    {
        if (static_cast<int>(slots_.size()) < omp_get_max_threads()) slots_.resize(omp_get_max_threads());
    }
    /// Inside the region: this thread's buffer, at least `size` elements (allocated here the
    /// first time, or when it has to grow).
    std::vector<T>& mine(std::size_t size)
    {
        std::vector<T>& slot = slots_[omp_get_thread_num()];
        if (slot.size() < size) slot.resize(size);
        return slot;
    }

private:
    std::vector<std::vector<T>> slots_;
};

} // namespace periSlide
