// SPDX-License-Identifier: Apache-2.0
// Which keys a frame needs, the animated values sampled over an interval,
// and the list parameters' text forms: facts written from the node's
// documented behaviour (plugins/HairInbetween schema hints), not from the
// code under test.
#include <gtest/gtest.h>

#include "core/hair/interval_plan.h"
#include "core/hair/param_text.h"
#include "core/status.h"

namespace celfx::hair {
namespace {

TEST(KeysNeeded, AFrameNeedsItsIntervalsKeysAndASequenceEveryIntervalItTouches) {
  const std::vector<double> keys{1, 7, 13, 19};
  EXPECT_EQ(keys_needed(keys, 4, std::nullopt), (std::vector<double>{1, 7}));
  EXPECT_EQ(keys_needed(keys, 7, std::nullopt), (std::vector<double>{7, 13}));   // a key starts its interval
  EXPECT_EQ(keys_needed(keys, 25, std::nullopt), (std::vector<double>{13, 19}));  // past the last key
  EXPECT_EQ(keys_needed({5}, 9, std::nullopt), (std::vector<double>{5}));
  // Frames 8..14 touch the intervals 7-13 and 13-19: frame 4's keys, then 13 and 19.
  EXPECT_EQ(keys_needed(keys, 4, std::make_pair(8.0, 14.0)), (std::vector<double>{1, 7, 13, 19}));
  // Frames 2..3 lie inside 1-7 only.
  EXPECT_EQ(keys_needed(keys, 2, std::make_pair(2.0, 3.0)), (std::vector<double>{1, 7}));
}

TEST(SampleIntervalPaths, AStillForcingIsKeyAsValueAndAChangingOneIsItsPath) {
  HairParams p;
  p.auto_anchor = false;
  p.feature_oversample = 2;
  std::vector<double> asked;
  sample_interval_paths(p, 10, 13, [&](double t) {
    asked.push_back(t);
    AnimatedValues v;
    v.anchor = Vec2(t, 0);
    return v;
  });
  // 3 frames at 2 samples a frame: 7 times, key A's first and key B's last.
  EXPECT_EQ(asked, (std::vector<double>{10, 10.5, 11, 11.5, 12, 12.5, 13}));
  ASSERT_EQ(p.head_path.size(), 7u);
  EXPECT_EQ(p.head_path.back(), Vec2(13, 0));
  EXPECT_TRUE(p.interval.forcing.empty());  // never changes: sim's values throughout

  sample_interval_paths(p, 10, 12, [&](double t) {
    AnimatedValues v;
    v.forcing.wind_speed = t >= 11 ? 50 : 0;
    return v;
  });
  ASSERT_EQ(p.interval.forcing.size(), 5u);
  EXPECT_EQ(p.interval.sim.wind.speed, 0);  // key A's
  EXPECT_EQ(p.interval.forcing.back().wind_speed, 50);

  sample_interval_paths(p, 10, 10.5, [](double) { return AnimatedValues{}; });  // not whole frames
  EXPECT_TRUE(p.head_path.empty());
  EXPECT_TRUE(p.interval.forcing.empty());
}

TEST(ParamText, ListsReadAsDocumentedAndBadEntriesAreNamed) {
  EXPECT_EQ(parse_key_frames("13, 1;7 1"), (std::vector<double>{1, 7, 13}));
  EXPECT_TRUE(parse_key_frames("").empty());
  EXPECT_EQ(parse_control_joints("0 3,5"), (std::vector<int>{0, 3, 5}));
  const std::vector<LockRoot> roots = parse_lock_roots("fringe@13=200,38; 2=80,130", 0.5);
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_EQ(roots[0].lock, "fringe");
  EXPECT_FALSE(roots[0].any_key);
  EXPECT_EQ(roots[0].key, 13);
  EXPECT_EQ(roots[0].at, Vec2(100, 19));
  EXPECT_TRUE(roots[1].any_key);
  const std::vector<ImpulseSpec> imp = parse_impulses("2 3 10 -5");
  ASSERT_EQ(imp.size(), 1u);
  EXPECT_EQ(imp[0].link, 2);
  EXPECT_EQ(imp[0].impulse, Vec2(10, -5));
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), StatusCode::BadParam);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([] { parse_key_frames("1, 2.5"); }).find("'2.5'"), std::string::npos);
  EXPECT_NE(message([] { parse_lock_roots("a=1,2;a=3,4", 1); }).find("two roots"), std::string::npos);
  EXPECT_NE(message([] { parse_impulses("1 2 3"); }).find("'1 2 3'"), std::string::npos);
  EXPECT_NE(message([] { parse_control_joints("-1"); }).find("'-1'"), std::string::npos);
}

}  // namespace
}  // namespace celfx::hair

namespace celfx::hair {
namespace {

TEST(KeyBWeight, NoneInTheFirstHalfAllAtKeyBRisingSmoothly) {
  for (int frames : {2, 7, 12, 24}) {
    for (int f = 0; 2 * f <= frames; ++f) EXPECT_EQ(key_b_weight(f, frames), 0.0) << f << "/" << frames;
    EXPECT_EQ(key_b_weight(frames, frames), 1.0);
    for (int f = 1; f <= frames; ++f) EXPECT_GE(key_b_weight(f, frames), key_b_weight(f - 1, frames));
  }
  // smoothstep: three quarters of the way through the second half, 27/32.
  EXPECT_DOUBLE_EQ(key_b_weight(21, 24), 27.0 / 32.0);
  EXPECT_EQ(key_b_weight(1, 1), 0.0);  // one step: the key itself follows
}

}  // namespace
}  // namespace celfx::hair
