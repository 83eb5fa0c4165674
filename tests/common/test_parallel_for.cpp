// common/parallel_for.h: every item of [0, n) is given to exactly one range, for any
// number of threads; small loops stay on the caller's thread; an exception thrown in a
// range reaches the caller.
#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>

#include "common/parallel_for.h"

using geovm::parallelFor;

TEST(ParallelFor, EachItemOnceForAnyThreadCount) {
  for (int threads : {1, 2, 3, 7})
    for (size_t n : {0u, 1u, 5u, 1000u, 1001u}) {
      std::vector<int> seen(n, 0);
      parallelFor(threads, n, 1, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) ++seen[i];
      });
      EXPECT_EQ(seen, std::vector<int>(n, 1)) << threads << " threads, " << n << " items";
    }
}

TEST(ParallelFor, BelowTheGrainOneRangeOnTheCaller) {
  const std::thread::id caller = std::this_thread::get_id();
  int calls = 0;
  parallelFor(4, 100, 1000, [&](size_t b, size_t e) {
    ++calls;
    EXPECT_EQ(b, 0u);
    EXPECT_EQ(e, 100u);
    EXPECT_EQ(std::this_thread::get_id(), caller);
  });
  EXPECT_EQ(calls, 1);
}

TEST(ParallelFor, ExceptionsReachTheCaller) {
  EXPECT_THROW(parallelFor(2, 100, 1,
                           [](size_t b, size_t) {
                             if (b > 0) throw std::runtime_error("second range");
                           }),
               std::runtime_error);
}
