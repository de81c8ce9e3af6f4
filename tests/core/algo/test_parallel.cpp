// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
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
