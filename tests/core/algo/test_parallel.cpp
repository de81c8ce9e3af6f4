// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/algo/parallel.h"

using namespace celfx;

TEST(ParallelFor, VisitsEveryIndexOnce) {
  for (int nt : {1, 2, 5, 64}) {
    std::vector<std::atomic<int>> seen(37);
    parallel_for(3, 40, nt, [&](int b, int e) {
      for (int i = b; i < e; ++i) seen[size_t(i - 3)]++;
    });
    for (auto& s : seen) EXPECT_EQ(s.load(), 1) << nt;
  }
}

TEST(ParallelFor, RethrowsBodyException) {
  EXPECT_THROW(parallel_for(0, 100, 4, [](int b, int) {
                 if (b > 0) throw std::runtime_error("boom");
               }),
               std::runtime_error);
  parallel_for(5, 5, 4, [](int, int) { FAIL() << "empty range runs nothing"; });
}

TEST(ParallelForEach, ReportsTheFirstFailureInIndexOrderOnAnyThreadCount) {
  // Items 7 and 23 fail; 7 is reported whatever the split, and every item
  // before it ran.
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> ran(40);
    const Status s = parallel_for_each(40, threads, [&](int i) {
      ran[size_t(i)] = 1;
      return i == 7 || i == 23 ? Status::bad_input("item " + std::to_string(i)) : Status::ok();
    });
    ASSERT_FALSE(s) << threads;
    EXPECT_EQ(s.message(), "item 7") << threads;
    for (int i = 0; i <= 7; ++i) EXPECT_EQ(ran[size_t(i)], 1) << threads << " " << i;
  }
  EXPECT_TRUE(parallel_for_each(0, 2, [](int) { return Status::bad_input("never"); }));
  EXPECT_TRUE(parallel_for_each(5, 2, [](int) { return Status::ok(); }));
}
