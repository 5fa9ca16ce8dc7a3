#include "parallel/ConcurrentJobs.hpp"

#include "parallel/DeferredPublication.hpp"

#include <cstdint>
#include <exception>

namespace periSlide {

void runConcurrently(const std::vector<std::function<void()>>& jobs)
{
    DeferredPublication* publication = DeferredPublication::current();
    std::vector<std::exception_ptr> errors(jobs.size()); // an exception cannot leave an OpenMP region
    const auto n = static_cast<std::int64_t>(jobs.size());
#pragma omp parallel
    {
        const DeferredPublication::Joined joined(publication);
#pragma omp for schedule(dynamic, 1)
        for (std::int64_t j = 0; j < n; ++j) {
            try {
                jobs[static_cast<std::size_t>(j)]();
            } catch (...) {
                errors[static_cast<std::size_t>(j)] = std::current_exception();
            }
        }
    }
    for (const auto& error : errors)
        if (error) std::rethrow_exception(error);
}

} // namespace periSlide
