#pragma once
// Independent jobs run at once on the OpenMP threads: the files of one write time. Writing a file
// is mostly the kernel copying it into the page cache, one thread's work for each file; meanwhile
// the solver's other threads would only wait for the next step.

#include <functional>
#include <vector>

namespace periSlide {

/// Runs every job once on the OpenMP threads, each thread taking the next job in the given order
/// when it comes free (so give the longest first). Files that a job writes join the
/// DeferredPublication open on the calling thread, if any. All jobs run even when one fails; then
/// the exception of the first failed job, in the given order, is rethrown.
void runConcurrently(const std::vector<std::function<void()>>& jobs);

} // namespace periSlide
