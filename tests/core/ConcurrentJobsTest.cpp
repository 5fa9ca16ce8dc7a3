// runConcurrently: every job runs once, on several threads where there are; files written by the
// jobs join the caller's DeferredPublication (they appear only when it publishes them); a failed job
// does not stop the others, and the first failed job's error (in the given order) comes out.

#include "core/AtomicFile.hpp"
#include "core/ConcurrentJobs.hpp"
#include "core/DeferredPublication.hpp"
#include "core/Error.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <set>
#include <string>
#include <thread>
#include <vector>

using namespace periSlide;
namespace fs = std::filesystem;

namespace {
// Two OpenMP threads for one test, whatever OMP_NUM_THREADS says (the machine may have one core:
// the threads still exist and share the jobs).
struct TwoThreads {
    int before = omp_get_max_threads();
    TwoThreads() { omp_set_num_threads(2); }
    ~TwoThreads() { omp_set_num_threads(before); }
};
} // namespace

TEST(ConcurrentJobs, EveryJobRunsOnceAndTheThreadsShareThem)
{
    const TwoThreads two;
    constexpr int n = 64;
    std::vector<std::atomic<int>> runs(n);
    std::vector<int> thread(n, -1);
    std::vector<std::function<void()>> jobs;
    for (int j = 0; j < n; ++j)
        jobs.emplace_back([&, j] {
            ++runs[j];
            thread[j] = omp_get_thread_num();
            std::this_thread::sleep_for(std::chrono::microseconds(200)); // so that one thread cannot take them all
        });
    runConcurrently(jobs);
    for (int j = 0; j < n; ++j) EXPECT_EQ(runs[j].load(), 1) << "job " << j;
    const std::set<int> threads(thread.begin(), thread.end());
    EXPECT_EQ(threads, (std::set<int>{0, 1})) << "2 OpenMP threads, but not both took jobs";
}

TEST(ConcurrentJobs, FilesOfAllThreadsJoinTheCallersPublication)
{
    const TwoThreads two;
    test::TemporaryDirectory dir;
    std::vector<std::function<void()>> jobs;
    for (int j = 0; j < 8; ++j)
        jobs.emplace_back([&, j] {
            writeFileAtomically(dir.path() / std::to_string(j), [&](std::ostream& os) { os << j; });
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        });
    {
        DeferredPublication publication;
        runConcurrently(jobs);
        EXPECT_EQ(DeferredPublication::current(), &publication) << "the caller's publication is still the open one";
        for (int j = 0; j < 8; ++j) EXPECT_FALSE(fs::exists(dir.path() / std::to_string(j))) << "published before its time: " << j;
        publication.wait();
        for (int j = 0; j < 8; ++j) EXPECT_EQ(readFileToString(dir.path() / std::to_string(j)), std::to_string(j));
    }
    // Without a publication open, each file appears at once, as writeFileAtomically does alone;
    // and a worker thread holds no publication afterwards (a later write there is not deferred).
    std::vector<std::function<void()>> more;
    for (int j = 8; j < 12; ++j)
        more.emplace_back([&, j] {
            EXPECT_EQ(DeferredPublication::current(), nullptr);
            writeFileAtomically(dir.path() / std::to_string(j), [&](std::ostream& os) { os << j; });
            EXPECT_TRUE(fs::exists(dir.path() / std::to_string(j)));
        });
    runConcurrently(more);
}

TEST(ConcurrentJobs, AllRunDespiteAFailureAndTheFirstFailureInOrderIsRethrown)
{
    const TwoThreads two;
    std::vector<std::atomic<int>> runs(6);
    std::vector<std::function<void()>> jobs;
    for (int j = 0; j < 6; ++j)
        jobs.emplace_back([&, j] {
            ++runs[j];
            if (j == 4) throw IOError("file four", "cannot write");
            if (j == 2) throw IOError("file two", "cannot write");
        });
    try {
        runConcurrently(jobs);
        FAIL() << "no error";
    } catch (const IOError& e) {
        EXPECT_NE(std::string(e.what()).find("file two"), std::string::npos) << e.what();
    }
    for (int j = 0; j < 6; ++j) EXPECT_EQ(runs[j].load(), 1) << "job " << j;
}
