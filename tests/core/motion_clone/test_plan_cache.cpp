// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "core/motion_clone/plan_cache.h"
#include "core/motion_clone/track_set.h"

using namespace celfx;
using namespace celfx::motion_clone;

TEST(PlanKey, EveryInputTakesPartButThoseThatDoNotChangeThePlan) {
  PlanKey a;
  a.kind = "raster";
  a.locks = {{"", 1}, {"", 2}};
  a.a = 1, a.b = 13;
  PlanKey b = a;
  EXPECT_TRUE(a == b);
  b.params.threads = 7;
  b.params.simulation_cache = "sim.####.bin";
  b.params.contour_export = "c.####.svg";
  b.params.key_frames = {1, 13};
  EXPECT_TRUE(a == b);
  auto differs = [&](auto change) {
    PlanKey c = a;
    change(c);
    return !(a == c);
  };
  EXPECT_TRUE(differs([](PlanKey& k) { k.params.joint_count = 9; }));
  EXPECT_TRUE(differs([](PlanKey& k) { k.params.anchor = Vec2(-0.0, 0); }));  // bit for bit
  EXPECT_TRUE(differs([](PlanKey& k) { k.params.interval.fps = 25; }));
  EXPECT_TRUE(differs([](PlanKey& k) { k.params.roots.push_back({}); }));
  EXPECT_TRUE(differs([](PlanKey& k) { k.params.impulses.push_back({}); }));
  EXPECT_TRUE(differs([](PlanKey& k) { k.params.head_path.emplace_back(0, 0); }));
  EXPECT_TRUE(differs([](PlanKey& k) { k.locks[1].second = 3; }));
  EXPECT_TRUE(differs([](PlanKey& k) { k.b = 12; }));
  EXPECT_TRUE(differs([](PlanKey& k) { k.clone.substeps = 5; }));
  EXPECT_TRUE(differs([](PlanKey& k) { k.tracks = 5; }));
}

TEST(TrackKey, EveryField) {
  TrackKey a;
  a.frames = {1, 2};
  TrackKey b = a;
  EXPECT_TRUE(a == b);
  b.reference.radius = 3;
  EXPECT_FALSE(a == b);
  b = a;
  b.control_joints = {2};
  EXPECT_FALSE(a == b);
  b = a;
  b.frames.push_back(0);
  EXPECT_FALSE(a == b);
}

TEST(TrackCache, KeepsASequencesSetsBySettings) {
  TrackCache c;
  TrackKey settings, key;
  key.frames = {7};
  auto set = std::make_shared<const TrackSet>();
  c.insert(key, settings, set);
  EXPECT_EQ(c.for_sequence(settings), nullptr);  // not in a sequence
  EXPECT_EQ(c.find(key, settings), set);
  c.begin_sequence();
  EXPECT_TRUE(c.in_sequence());
  EXPECT_EQ(c.for_sequence(settings), nullptr);
  EXPECT_EQ(c.find(key, settings), set);  // now kept for the sequence too
  EXPECT_EQ(c.for_sequence(settings), set);
  c.end_sequence();
  EXPECT_FALSE(c.in_sequence());
  EXPECT_EQ(c.for_sequence(settings), nullptr);
  EXPECT_EQ(c.find(key, settings), set);
}
