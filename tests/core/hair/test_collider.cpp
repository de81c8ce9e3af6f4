// SPDX-License-Identifier: Apache-2.0
// The Collider (core/hair/matte_collider.h, core/linkage/collider.h; thesis
// §3.1.35's hair-to-head collision): a disc's distance field against the
// disc's own geometry, and a lock blown into a disc that keeps its joints
// out of it, where without the collider they go in.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/hair/free_motion.h"
#include "core/hair/matte_collider.h"

using namespace celfx;
using namespace celfx::hair;

namespace {

// A one-channel matte of `bounds` with the disc (centre, radius, render-
// scaled pixels) covered: pixel centres inside it are 1.
Image disc_matte(Roi bounds, Vec2 centre, double radius) {
  Image m(bounds, 1);
  for (int y = bounds.y1; y < bounds.y2; ++y)
    for (int x = bounds.x1; x < bounds.x2; ++x)
      m.pixel(x, y)[0] = (Vec2(x + 0.5, y + 0.5) - centre).norm() < radius ? 1.0f : 0.0f;
  return m;
}

std::shared_ptr<const MatteCollider> disc_collider(const std::vector<Vec2>& centres, double radius, double scale = 1) {
  std::vector<std::shared_ptr<const ColliderField>> fields;
  for (const Vec2& c : centres) {
    const Image m = disc_matte(Roi(0, 0, int(400 * scale), int(400 * scale)), c * scale, radius * scale);
    auto f = std::make_shared<ColliderField>();
    EXPECT_TRUE(collider_field(*f, m.view(), 0, 8));
    fields.push_back(f);
  }
  std::shared_ptr<const MatteCollider> c;
  EXPECT_TRUE(MatteCollider::make(c, std::move(fields), 1.0 / 24, scale));
  return c;
}

// A straight lock of 7 links of 10 px from `root` at `angle` (rad).
std::vector<Vec2> straight(Vec2 root, double angle) {
  std::vector<Vec2> j{root};
  for (int i = 0; i < 7; ++i) j.push_back(j.back() + 10.0 * Vec2(std::cos(angle), std::sin(angle)));
  return j;
}

// The smallest distance of a joint of any frame (the root excepted) to the
// disc's centre, less its radius: negative when a joint went in.
double closest_approach(const IntervalResult& r, Vec2 centre, double radius) {
  double m = 1e9;
  for (const auto& pose : r.joints)
    for (size_t j = 1; j < pose.size(); ++j) m = std::min(m, (pose[j] - centre).norm() - radius);
  return m;
}

}  // namespace

TEST(MatteCollider, DistanceIsTheDiscsWithinAPixel) {
  const Vec2 centre(200, 180);
  for (double scale : {1.0, 0.5}) {
    const auto c = disc_collider({centre}, 40, scale);
    ASSERT_TRUE(c);
    // Rasterising moves the edge by up to half a (render) pixel.
    const double tolerance = 0.75 / scale;
    for (int k = 0; k < 32; ++k) {
      const double a = 2 * M_PI * k / 32;
      for (double r : {30.0, 38.0, 41.0, 46.0}) {
        const Vec2 dir(std::cos(a), std::sin(a));
        Vec2 g;
        const double d = c->distance(centre + r * dir, 0.0, g);
        EXPECT_NEAR(d, r - 40, tolerance) << "scale " << scale << " angle " << a << " r " << r;
        // The normal: within a render pixel of the edge the staircase of
        // the raster tilts it (by up to 31 degrees measured at scale 0.5).
        const bool near_edge = std::abs(r - 40) * scale <= 1;
        EXPECT_GT(g.normalized().dot(dir), near_edge ? 0.8 : 0.95) << "scale " << scale << " angle " << a << " r " << r;
      }
    }
  }
}

TEST(MatteCollider, MovesWithTheMatteLinearlyInTime) {
  // The disc 24 px further right each frame; half way between two frames
  // the boundary is half way too.
  const auto c = disc_collider({Vec2(150, 200), Vec2(174, 200)}, 40);
  ASSERT_TRUE(c);
  Vec2 g;
  EXPECT_NEAR(c->distance(Vec2(196, 200), 0.0, g), 46 - 40, 0.75);
  EXPECT_NEAR(c->distance(Vec2(196, 200), 1.0 / 24, g), 22 - 40, 0.75);
  EXPECT_NEAR(c->distance(Vec2(196, 200), 0.5 / 24, g), 34 - 40, 0.75);
  // Beyond the band round the matte: the band's distance, no normal.
  EXPECT_EQ(c->distance(Vec2(20, 200), 0.0, g), 8.0);
  EXPECT_EQ(g, Vec2(0, 0));
}

TEST(MatteCollider, NoCoverageIsNoCollider) {
  Image empty(Roi(0, 0, 64, 64), 1);
  auto field = std::make_shared<ColliderField>();
  ASSERT_TRUE(collider_field(*field, empty.view(), 0, 8));
  EXPECT_TRUE(field->box.empty());
  std::shared_ptr<const MatteCollider> c;
  ASSERT_TRUE(MatteCollider::make(c, {field}, 1.0 / 24, 1));
  EXPECT_FALSE(c);
  EXPECT_FALSE(collider_field(*field, empty.view(), 3, 8)) << "no channel 3";
}

TEST(Collider, WindBlowsTheLockAgainstTheDiscNotIntoIt) {
  // A lock hanging from (100, 300); a disc to its right that the wind
  // (to +x) swings it through: its joints sweep 50..70 px from the root,
  // the disc spans 53..103 px of it.
  const Vec2 centre(150, 240);
  const double radius = 25;
  const std::vector<Vec2> key = straight(Vec2(100, 300), -M_PI / 2);
  IntervalParams p;
  p.frames = 48;
  p.sim.wind.speed = 400;
  IntervalResult free_air, held_off;
  ASSERT_TRUE(simulate_free_motion(free_air, key, p));
  EXPECT_LT(closest_approach(free_air, centre, radius), -5) << "without the collider the wind puts joints inside";
  p.collider = disc_collider({centre}, radius);
  p.collider_id = 1;
  ASSERT_TRUE(p.collider);
  ASSERT_TRUE(simulate_free_motion(held_off, key, p));
  // The joints stay out: the capsule radius (2 px) less the penalty's
  // give (about 1 px at these speeds), less the raster's half pixel.
  EXPECT_GT(closest_approach(held_off, centre, radius), 0.0);
  // And the lock does lean on it: it moved past where it hung.
  EXPECT_GT(held_off.joints.back().back().x(), key.back().x() + 20);
}

TEST(Collider, ALockDrawnOverTheColliderStaysAsDrawn) {
  // The first three links lie inside the disc (a root in the scalp): with
  // nothing acting the key holds exactly, its drawn overlap exempt.
  const std::vector<Vec2> key = straight(Vec2(150, 240), -0.3);
  IntervalParams p;
  p.frames = 24;
  p.sim.gravity = Vec2(0, 0);
  p.collider = disc_collider({Vec2(150, 240)}, 25);
  p.collider_id = 1;
  IntervalResult r;
  ASSERT_TRUE(simulate_free_motion(r, key, p));
  for (const auto& pose : r.joints)
    for (size_t j = 0; j < key.size(); ++j) EXPECT_NEAR((pose[j] - key[j]).norm(), 0.0, 1e-9);
}

TEST(Collider, AMovingColliderPushesTheLockAside) {
  // The matte's motion drives the contact: a disc sweeping in from the
  // right over 24 frames, stopping 10 px past where the lock hangs.
  const std::vector<Vec2> key = straight(Vec2(100, 300), -M_PI / 2);  // down to (100, 230)
  auto centre_at = [](int f) { return Vec2(180 - 70 * std::min(1.0, f / 24.0), 250); };
  std::vector<Vec2> centres;
  for (int f = 0; f <= 36; ++f) centres.push_back(centre_at(f));
  IntervalParams p;
  p.frames = 36;
  p.collider = disc_collider(centres, 20);
  p.collider_id = 1;
  IntervalResult r;
  ASSERT_TRUE(simulate_free_motion(r, key, p));
  double deepest = 1e9;
  for (int f = 0; f <= 36; ++f)
    for (size_t j = 1; j < key.size(); ++j)
      deepest = std::min(deepest, (r.joints[size_t(f)][j] - centre_at(f)).norm() - 20);
  EXPECT_GT(deepest, 0.0) << "no joint inside the disc at any frame";
  // Pushed: the joints beside the disc's stopping place have moved left.
  EXPECT_LT(r.joints.back()[5].x(), 100 - 5);
}
