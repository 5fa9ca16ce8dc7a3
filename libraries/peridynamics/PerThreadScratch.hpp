#pragma once
// One work buffer per OpenMP thread, each allocated (and first written) by the thread that uses
// it, inside the parallel region, never by the master thread for all of them before it: scratch
// that one thread allocated and first wrote for another starts out in the first one's cache (and,
// on several sockets, memory), and where cores are far apart the other thread's stores to it then
// hold up the loads that follow them. Padding between the threads' parts of one shared buffer
// does not remove that.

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

    /// Bytes held by all threads' buffers.
    std::size_t bytes() const
    {
        std::size_t n = 0;
        for (const auto& slot : slots_) n += slot.capacity() * sizeof(T);
        return n;
    }

private:
    std::vector<std::vector<T>> slots_;
};

} // namespace periSlide
