#include "util/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace omokage {
namespace {

TEST(ParallelFor, CallsEveryIndexOnce) {
  for (size_t count : {0u, 1u, 2u, 7u, 1000u}) {
    std::vector<std::atomic<int>> calls(count);
    ParallelFor(count, [&](size_t i) { ++calls[i]; });
    for (size_t i = 0; i < count; ++i) EXPECT_EQ(calls[i], 1) << i << " of " << count;
  }
}

TEST(ParallelFor, RethrowsTheErrorAfterTheOthersFinish) {
  std::atomic<int> running{0};
  EXPECT_THROW(ParallelFor(200,
                           [&](size_t i) {
                             ++running;
                             if (i == 3) {
                               --running;
                               throw std::runtime_error("photo 3 is damaged");
                             }
                             --running;
                           }),
               std::runtime_error);
  EXPECT_EQ(running, 0) << "no call is still running when the error arrives";
}

}  // namespace
}  // namespace omokage
