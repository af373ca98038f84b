// WorkerPool (base/parallel.hpp): every index once, failures passed on, the caller alone
// without a pool.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "keyscope/base/parallel.hpp"

namespace kb = keyscope::base;

namespace {

TEST(WorkerPool, VisitsEveryIndexOnceForAnySizeAndThreadCount) {
  for (int threads : {1, 2, 3, 5}) {
    kb::WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (std::size_t n : {0u, 1u, 7u, 64u, 1000u, 4511u}) {
      for (std::size_t min_chunk : {1u, 16u}) {
        std::vector<std::atomic<int>> visits(n);
        pool.for_each(n, min_chunk, [&](std::size_t begin, std::size_t end) {
          ASSERT_LE(begin, end);
          ASSERT_LE(end, n);
          for (std::size_t i = begin; i < end; ++i) visits[i].fetch_add(1);
        });
        for (std::size_t i = 0; i < n; ++i)
          ASSERT_EQ(visits[i].load(), 1) << "index " << i << " of " << n << ", " << threads << " threads";
      }
    }
  }
}

TEST(WorkerPool, PassesOnTheFirstFailureAndStaysUsable) {
  kb::WorkerPool pool(2);
  EXPECT_THROW(pool.for_each(1000, 1,
                             [](std::size_t begin, std::size_t end) {
                               if (begin <= 500 && 500 < end) throw std::runtime_error("chunk of 500");
                             }),
               std::runtime_error);
  std::atomic<std::size_t> total{0};
  pool.for_each(1000, 1, [&](std::size_t begin, std::size_t end) { total += end - begin; });
  EXPECT_EQ(total.load(), 1000u);
}

TEST(WorkerPool, WithoutAPoolTheCallerRunsTheWholeRange) {
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  kb::for_each_block(nullptr, 10, 1, [&](std::size_t begin, std::size_t end) { calls.emplace_back(begin, end); });
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0], std::make_pair(std::size_t{0}, std::size_t{10}));
}

}  // namespace

// worker_start runs once on each worker's own thread, before any work (the viewer lowers a
// long clip's workers' priority with it); the caller's thread is not one of them.
TEST(WorkerPool, EachWorkerCallsItsStartOnceOnItsOwnThread) {
  std::mutex mutex;
  std::set<std::thread::id> started;
  int calls = 0;
  {
    kb::WorkerPool pool(4, [&] {
      std::lock_guard<std::mutex> lock(mutex);
      started.insert(std::this_thread::get_id());
      ++calls;
    });
    std::atomic<int> visited{0};
    pool.for_each(1000, 1, [&](std::size_t begin, std::size_t end) { visited += static_cast<int>(end - begin); });
    EXPECT_EQ(visited.load(), 1000);
  }  // joined: every worker has started
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(started.size(), 3u);
  EXPECT_EQ(started.count(std::this_thread::get_id()), 0u);
}
