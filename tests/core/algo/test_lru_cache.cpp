// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "core/algo/lru_cache.h"
#include "core/algo/same_bits.h"

using namespace celfx;

namespace {
struct Key {
  int a = 0;
  std::string b;
  bool operator==(const Key& o) const { return a == o.a && b == o.b; }
};
}  // namespace

TEST(LruCache, EvictsTheLeastRecent) {
  LruCache<Key, int> c(2);
  c.insert({1, "x"}, 10);
  c.insert({2, "x"}, 20);
  c.insert({3, "x"}, 30);
  EXPECT_EQ(c.size(), 2u);
  EXPECT_FALSE(c.find({1, "x"}));
  EXPECT_EQ(c.find({2, "x"}).value_or(0), 20);
  EXPECT_EQ(c.find({3, "x"}).value_or(0), 30);
  EXPECT_FALSE(c.find({3, "y"}));  // every field takes part
}

TEST(LruCache, HitRefreshesRecency) {
  LruCache<Key, int> c(2);
  c.insert({1, ""}, 10);
  c.insert({2, ""}, 20);
  EXPECT_TRUE(c.find({1, ""}));
  c.insert({3, ""}, 30);
  EXPECT_TRUE(c.find({1, ""}));
  EXPECT_FALSE(c.find({2, ""}));
}

TEST(LruCache, InsertReplacesAnEqualKey) {
  LruCache<Key, int> c(3);
  c.insert({1, ""}, 10);
  c.insert({1, ""}, 11);
  EXPECT_EQ(c.size(), 1u);
  EXPECT_EQ(c.find({1, ""}).value_or(0), 11);
}

TEST(LruCache, CapacityOne) {
  LruCache<Key, int> c(0);  // taken as 1
  c.insert({1, ""}, 10);
  EXPECT_EQ(c.find({1, ""}).value_or(0), 10);
  c.insert({2, ""}, 20);
  EXPECT_EQ(c.size(), 1u);
  EXPECT_FALSE(c.find({1, ""}));
  EXPECT_EQ(c.find({2, ""}).value_or(0), 20);
  c.clear();
  EXPECT_EQ(c.size(), 0u);
}

TEST(LruCache, SameBits) {
  EXPECT_TRUE(same_bits(1.5, 1.5));
  EXPECT_FALSE(same_bits(0.0, -0.0));
  EXPECT_FALSE(same_bits(1.0, 2.0));
}

TEST(LruCache, ConcurrentUse) {
  LruCache<Key, int> c(8);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&c, t] {
      for (int i = 0; i < 2000; ++i) {
        const Key k{(i + t) % 12, "k"};
        if (auto v = c.find(k)) EXPECT_EQ(*v, k.a * 7);
        else c.insert(k, k.a * 7);
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_LE(c.size(), 8u);
}
