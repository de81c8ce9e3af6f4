// SPDX-License-Identifier: Apache-2.0
// IntervalCache: one computation per distinct input, shared across threads,
// bitwise equal to a direct simulation; any parameter change is a miss;
// failures are not kept; the capacity bounds it.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "core/hair/interval_cache.h"
#include "tests/core/hair/interval_keys.h"

using namespace celfx;
using namespace celfx::hair;

namespace {
using test::keys_for;
}  // namespace

TEST(IntervalCache, ConcurrentRequestsComputeOnce) {
  IntervalCache cache;
  IntervalParams p;
  p.frames = 8;
  const LockKeys keys = keys_for(4);
  std::vector<std::shared_ptr<const IntervalResult>> got(6);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] { EXPECT_TRUE(cache.get(got[t], keys, p)); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(cache.computations(), 1u);
  for (const auto& g : got) EXPECT_EQ(g.get(), got[0].get());
  // Bitwise what a direct simulation gives.
  IntervalResult direct;
  ASSERT_TRUE(simulate_interval(direct, keys, p));
  ASSERT_EQ(direct.joints.size(), got[0]->joints.size());
  for (size_t f = 0; f < direct.joints.size(); ++f)
    for (size_t j = 0; j < direct.joints[f].size(); ++j) EXPECT_EQ(direct.joints[f][j], got[0]->joints[f][j]);
}

TEST(IntervalCache, AnyChangeIsAMiss) {
  IntervalCache cache;
  IntervalParams p;
  p.frames = 6;
  std::shared_ptr<const IntervalResult> a, b, c, d;
  ASSERT_TRUE(cache.get(a, keys_for(3), p));
  ASSERT_TRUE(cache.get(b, keys_for(3), p));
  EXPECT_EQ(a.get(), b.get());
  IntervalParams q = p;
  q.sim.wind.gust_seed = 2;
  ASSERT_TRUE(cache.get(c, keys_for(3), q));
  EXPECT_NE(c.get(), a.get());
  ASSERT_TRUE(cache.get(d, keys_for(3.0000001), p));
  EXPECT_NE(d.get(), a.get());
  EXPECT_EQ(cache.computations(), 3u);
  EXPECT_NE(interval_cache_key(keys_for(3), p), interval_cache_key(keys_for(3), q));
}

TEST(IntervalCache, FailuresAreNotKeptAndCapacityBounds) {
  IntervalCache cache(2);
  IntervalParams bad;
  bad.frames = 0;
  std::shared_ptr<const IntervalResult> r;
  EXPECT_FALSE(cache.get(r, keys_for(3), bad));
  EXPECT_EQ(r, nullptr);
  EXPECT_EQ(cache.size(), 0u);
  IntervalParams p;
  p.frames = 4;
  for (double bend : {1.0, 2.0, 3.0}) ASSERT_TRUE(cache.get(r, keys_for(bend), p));
  EXPECT_EQ(cache.size(), 2u);
}
