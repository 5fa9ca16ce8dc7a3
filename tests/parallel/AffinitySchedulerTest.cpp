// AffinityScheduler: every item handed out exactly once, each thread first through its own
// contiguous range (the equal split, then the last round's takings), then stealing from the back of
// the fullest range.

#include "core/Error.hpp"
#include "parallel/AffinityScheduler.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

using namespace periSlide;

TEST(AffinityScheduler, OwnRangeFirstThenTheBackOfTheFullest)
{
    AffinityScheduler s;
    s.reset(10, 3); // the static split: [0, 3), [3, 6), [6, 10)
    std::int64_t item = -1;
    std::vector<std::int64_t> got;
    ASSERT_TRUE(s.next(1, item));
    EXPECT_EQ(item, 3);
    while (s.next(0, item)) got.push_back(item);
    // Its own 0, 1, 2; then the back of the fullest, ties to the lower thread: thread 2's [6, 10)
    // (4 left, thread 1's [4, 6) 2) gives 9 and 8; then 2 and 2 left: 5 of thread 1; then 7 of
    // thread 2 (2 against 1), 4 of thread 1 (a tie), 6 of thread 2.
    const std::vector<std::int64_t> expected = {0, 1, 2, 9, 8, 5, 7, 4, 6};
    EXPECT_EQ(got, expected);
    EXPECT_FALSE(s.next(1, item));
    EXPECT_FALSE(s.next(2, item));
    // Reused for the next loop: the same split again.
    s.reset(4, 2);
    ASSERT_TRUE(s.next(1, item));
    EXPECT_EQ(item, 2);
    s.reset(0, 2);
    EXPECT_FALSE(s.next(0, item));
    EXPECT_THROW(s.reset(4, 0), Error);
}

TEST(AffinityScheduler, TheSameLoopAgainStartsFromTheLastRoundsTakings)
{
    AffinityScheduler s;
    std::int64_t item = -1;
    auto takeAll = [&](int thread) {
        std::vector<std::int64_t> got;
        while (s.next(thread, item)) got.push_back(item);
        return got;
    };
    s.reset(10, 2); // [0, 5), [5, 10)
    ASSERT_TRUE(s.next(1, item));
    EXPECT_EQ(item, 5);
    ASSERT_TRUE(s.next(1, item));
    EXPECT_EQ(item, 6);
    // Thread 0 its own five, then from the back of thread 1's [7, 10): 9, 8, 7. It took 8 items.
    EXPECT_EQ(takeAll(0), (std::vector<std::int64_t>{0, 1, 2, 3, 4, 9, 8, 7}));
    s.reset(10, 2); // thread 0 took 8, thread 1 took 2: [0, 8), [8, 10)
    ASSERT_TRUE(s.next(1, item));
    EXPECT_EQ(item, 8);
    EXPECT_EQ(takeAll(1), (std::vector<std::int64_t>{9, 7, 6, 5, 4, 3, 2, 1, 0}));
    EXPECT_TRUE(takeAll(0).empty());
    s.reset(10, 2); // thread 0 took none: [0, 0), [0, 10); it steals from the back at once
    EXPECT_EQ(takeAll(0), (std::vector<std::int64_t>{9, 8, 7, 6, 5, 4, 3, 2, 1, 0}));
    s.reset(10, 2); // thread 0 took all ten: [0, 10), [10, 10)
    ASSERT_TRUE(s.next(1, item));
    EXPECT_EQ(item, 9);
    // A round left unfinished (items not handed out), another item count or thread count: the
    // equal split again.
    s.reset(10, 2);
    ASSERT_TRUE(s.next(1, item));
    EXPECT_EQ(item, 5);
    s.reset(12, 2);
    EXPECT_EQ(takeAll(0), (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 11, 10, 9, 8, 7, 6}));
    s.reset(12, 3);
    ASSERT_TRUE(s.next(2, item));
    EXPECT_EQ(item, 8);
}

TEST(AffinityScheduler, PlannedRangeIsWhatTheNextResetGives)
{
    using Range = std::pair<std::int64_t, std::int64_t>;
    AffinityScheduler s;
    std::int64_t item = -1;
    // Before any round: the equal split, n t / T to n (t + 1) / T.
    EXPECT_EQ(s.plannedRange(10, 3, 0), Range(0, 3));
    EXPECT_EQ(s.plannedRange(10, 3, 2), Range(6, 10));
    s.reset(10, 2);
    ASSERT_TRUE(s.next(1, item));
    while (s.next(0, item)) {
    } // thread 0 took 9 (0-4 and 9-6), thread 1 took 1 (5)
    EXPECT_EQ(s.plannedRange(10, 2, 0), Range(0, 9));
    EXPECT_EQ(s.plannedRange(10, 2, 1), Range(9, 10));
    EXPECT_EQ(s.plannedRange(10, 2, 0), Range(0, 9)); // asking changes nothing
    // Another item or thread count: the equal split.
    EXPECT_EQ(s.plannedRange(12, 2, 1), Range(6, 12));
    EXPECT_EQ(s.plannedRange(10, 3, 1), Range(3, 6));
    // The next reset hands out exactly the planned ranges.
    s.reset(10, 2);
    ASSERT_TRUE(s.next(1, item));
    EXPECT_EQ(item, 9);
    ASSERT_TRUE(s.next(0, item));
    EXPECT_EQ(item, 0);
    // An unfinished round (8 items left): the equal split.
    EXPECT_EQ(s.plannedRange(10, 2, 0), Range(0, 5));
    EXPECT_EQ(s.plannedRange(10, 2, 1), Range(5, 10));
}

TEST(AffinityScheduler, ManyThreadsRacingForFewItemsGetEachOnce)
{
    // No work per item and more threads than cores, few items a range: the owners' and the
    // thieves' claims collide on the same ranges all the time.
    constexpr int nThreads = 6;
    AffinityScheduler s;
    for (int round = 0; round < 500; ++round) {
        const int nItems = 1 + round / 4 % 37; // four rounds each: the later ones split by the takings
        s.reset(nItems, nThreads);
        std::vector<std::atomic<int>> claimed(nItems);
        std::atomic<int> ready{0};
        auto work = [&](int thread) {
            ++ready;
            while (ready.load() < nThreads) {
            } // all start together
            std::int64_t item;
            while (s.next(thread, item)) ++claimed[item];
        };
        std::vector<std::thread> threads;
        for (int t = 0; t < nThreads; ++t) threads.emplace_back(work, t);
        for (auto& t : threads) t.join();
        for (int i = 0; i < nItems; ++i) ASSERT_EQ(claimed[i].load(), 1) << "item " << i << " of " << nItems << ", round " << round;
    }
}

TEST(AffinityScheduler, ConcurrentThreadsGetEveryItemOnceAndAFastOneTakesOverASlowOnesItems)
{
    constexpr int nItems = 2000;
    int stolen = 0;
    for (int round = 0; round < 20; ++round) {
        AffinityScheduler s; // a fresh one: the equal split (a reused one would start from the takings)
        s.reset(nItems, 2);
        std::vector<std::atomic<int>> claimed(nItems);
        std::atomic<int> byFast{0};
        auto work = [&](int thread) {
            std::int64_t item;
            while (s.next(thread, item)) {
                ++claimed[item];
                if (thread == 1) std::this_thread::sleep_for(std::chrono::microseconds(50)); // the slow one
                else ++byFast;
            }
        };
        std::thread slow(work, 1);
        work(0);
        slow.join();
        for (int i = 0; i < nItems; ++i) ASSERT_EQ(claimed[i].load(), 1) << "item " << i << ", round " << round;
        // The slow thread needs at least 50 us an item: in the time the fast one takes for its
        // half, it manages few of its own, and the fast one takes over the rest.
        stolen += byFast.load() > nItems / 2;
    }
    // (Counted over the rounds, not asserted for each: a busy machine may hold the fast one back.)
    EXPECT_GE(stolen, 10) << "the fast thread took over the slow one's items in only " << stolen << " of 20 rounds";
}
