// runConcurrently: every job runs once, on several threads where there are; files written by the
// jobs join the caller's DeferredPublication (they appear only when it publishes them); a failed job
// does not stop the others, and the first failed job's error (in the given order) comes out.

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "parallel/ConcurrentJobs.hpp"
#include "parallel/DeferredPublication.hpp"

#include "TemporaryDirectory.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <set>
#include <string>
#include <thread>
#include <vector>

using namespace periSlide;
namespace fs = std::filesystem;

namespace {
// Two OpenMP threads for one test, whatever OMP_NUM_THREADS says.
struct TwoThreads {
    int before = omp_get_max_threads();
    TwoThreads() { omp_set_num_threads(2); }
    ~TwoThreads() { omp_set_num_threads(before); }
};
// The number of threads in the team that runConcurrently gets now (OMP_DYNAMIC or OMP_THREAD_LIMIT
// may give fewer than asked).
int teamSize()
{
    int n = 1;
#pragma omp parallel
#pragma omp single
    n = omp_get_num_threads();
    return n;
}
} // namespace

TEST(ConcurrentJobs, EveryJobRunsOnceAndTheThreadsShareThem)
{
    const TwoThreads two;
    if (teamSize() < 2) GTEST_SKIP() << "the OpenMP runtime gives one thread here (OMP_DYNAMIC, OMP_THREAD_LIMIT)";
    constexpr int n = 64;
    std::vector<std::atomic<int>> runs(n);
    std::vector<int> thread(n, -1);
    // Job 0 waits (at most 10 s) until a job has run on another thread, and the others wait (as
    // long) for job 0 to have begun: a runner that kept all jobs on one thread, one after another,
    // never gets a second job going while job 0 waits.
    std::atomic<int> jobZeroThread{-1};
    std::atomic<bool> otherStarted{false};
    auto waitFor = [](auto&& condition) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (!condition() && std::chrono::steady_clock::now() < until) std::this_thread::yield();
    };
    std::vector<std::function<void()>> jobs;
    for (int j = 0; j < n; ++j)
        jobs.emplace_back([&, j] {
            ++runs[j];
            thread[j] = omp_get_thread_num();
            if (j == 0) {
                jobZeroThread = thread[0];
                waitFor([&] { return otherStarted.load(); });
            } else {
                waitFor([&] { return jobZeroThread.load() >= 0; });
                if (jobZeroThread != thread[j]) otherStarted = true;
            }
        });
    runConcurrently(jobs);
    for (int j = 0; j < n; ++j) EXPECT_EQ(runs[j].load(), 1) << "job " << j;
    EXPECT_TRUE(otherStarted) << "no job ran beside job 0";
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
            if (j == 2) {
                // Later in time than job 4's failure (with two threads), first in order: its error is the one.
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
                throw IOError("file two", "cannot write");
            }
        });
    try {
        runConcurrently(jobs);
        FAIL() << "no error";
    } catch (const IOError& e) {
        EXPECT_NE(std::string(e.what()).find("file two"), std::string::npos) << e.what();
    }
    for (int j = 0; j < 6; ++j) EXPECT_EQ(runs[j].load(), 1) << "job " << j;
}
