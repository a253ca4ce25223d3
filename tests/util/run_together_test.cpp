#include "util/run_together.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace omokage {
namespace {

// How many calls RunTogether makes for `threads`: at most one per core.
int Width(int threads) {
  return std::min(threads, std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
}

TEST(RunTogether, CallsEveryIndexOnceAtTheSameTime) {
  for (int threads : {1, 2, 3, 5, 2, 4, 1}) {  // growing, shrinking, growing again
    std::vector<std::atomic<int>> calls(threads);
    std::atomic<int> arrived{0};
    const int width = Width(threads);
    RunTogether(threads, [&](int i) {
      ++calls[i];
      // Every call waits for all the others: this returns only if they run together.
      ++arrived;
      while (arrived < width) std::this_thread::yield();
    });
    for (int i = 0; i < threads; ++i) {
      EXPECT_EQ(calls[i], i < width ? 1 : 0) << i << " of " << threads;
    }
    EXPECT_EQ(RunTogetherWidth(threads), width);
  }
}

TEST(RunTogether, TheFirstCallRunsOnTheCallerAndHelpersAreKept) {
  std::set<std::thread::id> first_ids, second_ids;
  std::thread::id caller_of_zero;
  std::mutex mutex;
  const auto note = [&](std::set<std::thread::id>& ids) {
    return [&](int i) {
      const std::lock_guard lock(mutex);
      ids.insert(std::this_thread::get_id());
      if (i == 0) caller_of_zero = std::this_thread::get_id();
    };
  };
  RunTogether(3, note(first_ids));
  EXPECT_EQ(caller_of_zero, std::this_thread::get_id());
  RunTogether(3, note(second_ids));
  EXPECT_EQ(first_ids, second_ids) << "the same helper threads serve the next job";
  EXPECT_EQ(static_cast<int>(first_ids.size()), Width(3));
}

TEST(RunTogether, RethrowsAHelpersErrorAfterAllFinish) {
  std::atomic<int> finished{0};
  const int last = Width(3) - 1;  // a helper's call, given two cores
  EXPECT_THROW(RunTogether(3,
                           [&](int i) {
                             if (i == last) throw std::runtime_error("helper failed");
                             ++finished;
                           }),
               std::runtime_error);
  EXPECT_EQ(finished, last);
  // The helpers serve again after an error.
  std::atomic<int> calls{0};
  RunTogether(3, [&](int) { ++calls; });
  EXPECT_EQ(calls, Width(3));
}

TEST(RunTogether, CallersOnDifferentThreadsHaveTheirOwnHelpers) {
  std::atomic<int> total{0};
  std::vector<std::thread> callers;
  for (int c = 0; c < 4; ++c) {
    callers.emplace_back([&] {
      for (int job = 0; job < 50; ++job) RunTogether(2, [&](int) { ++total; });
    });
  }
  for (std::thread& t : callers) t.join();
  EXPECT_EQ(total, 4 * 50 * Width(2));
}

}  // namespace
}  // namespace omokage
