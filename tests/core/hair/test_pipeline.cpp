// SPDX-License-Identifier: Apache-2.0
// The core pipeline of the node, end to end on drawn keys: once through
// core/hair/interval_plan.h (the entry the node uses: key images in, frames
// out), and once assembled from its modules on masks: the skeletons
// of a lock at two keys (core/skeleton), B's joints put in correspondence
// with A's by arc length, the interval simulated (core/hair), A's mesh
// deformed by every frame's joints (core/deform). Key B is key A turned by
// 35 degrees about its root, so the last frame's contour must lie on B's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/deform/deform.h"
#include "core/hair/hair.h"
#include "core/hair/interval_plan.h"
#include "core/skeleton/skeleton.h"

using namespace celfx;
using Vec2 = Eigen::Vector2d;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A lock hanging from (100, 180): 16 px wide at the root, tapering to a
// point 120 px below, turned by `turn` about the root.
Image lock_mask(double turn) {
  const Vec2 root(100, 180);
  Image img(Roi(0, 0, 220, 200), 1);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 220; ++x) {
      const Vec2 d = Eigen::Rotation2Dd(-turn) * (Vec2(x + 0.5, y + 0.5) - root);
      const double down = -d.y();
      const bool in = down >= 0 && down <= 120 && std::abs(d.x()) <= 8.0 * (1 - down / 120);
      img.pixel(x, y)[0] = in ? 1.0f : 0.0f;
    }
  return img;
}

bool crosses(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto cr = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cr(b - a, c - a), d2 = cr(b - a, d - a), d3 = cr(d - c, a - c), d4 = cr(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

bool simple(const std::vector<Vec2>& p) {
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 2; j < p.size(); ++j)
      if (!(i == 0 && j == p.size() - 1) && crosses(p[i], p[(i + 1) % p.size()], p[j], p[(j + 1) % p.size()]))
        return false;
  return true;
}

}  // namespace

TEST(Pipeline, DrawnKeysToDeformedFrames) {
  const double turn = 35 * kPi / 180;
  skeleton::SkeletonParams sp;
  sp.joint_count = 6;
  sp.root_hint = Vec2(100, 180);
  skeleton::Skeleton a, b;
  ASSERT_TRUE(skeleton::extract_skeleton(a, lock_mask(0).cview(), 0, sp));
  ASSERT_TRUE(skeleton::extract_skeleton(b, lock_mask(turn).cview(), 0, sp));
  ASSERT_EQ(a.joints.size(), 6u);

  hair::LockKeys keys;
  keys.key_a.assign(a.joints.begin(), a.joints.end());
  const skeleton::Polyline bj =
      skeleton::resample_at_fractions(b.trunk, skeleton::arclength_fractions(a.joints));
  keys.key_b.assign(bj.begin(), bj.end());
  // B's joints are A's turned about the root, to within the pixel grid
  // (5 px: the thin tip's last pixels come and go with the turn).
  for (size_t k = 0; k < keys.key_a.size(); ++k) {
    const Vec2 expect = Vec2(100, 180) + Eigen::Rotation2Dd(turn) * (keys.key_a[k] - Vec2(100, 180));
    EXPECT_LT((keys.key_b[k] - expect).norm(), 5.0) << "joint " << k;
  }
  // Both roots sit on the cut edge, a pixel or two inside it.
  EXPECT_LT((keys.key_a[0] - Vec2(100, 180)).norm(), 3.0);
  EXPECT_LT((keys.key_b[0] - Vec2(100, 180)).norm(), 3.0);

  hair::IntervalParams ip;
  ip.frames = 12;
  ip.sim.wind.speed = 150;
  hair::IntervalResult r;
  ASSERT_TRUE(hair::simulate_interval(r, keys, ip));
  EXPECT_LT(r.final_position_error, 1e-6);

  deform::LockMesh mesh;
  ASSERT_TRUE(deform::build_lock_mesh(mesh, a.contour, keys.key_a));
  deform::ArapDeformer arap;
  ASSERT_TRUE(arap.init(mesh));
  std::vector<Vec2> out;
  for (size_t f = 0; f < r.joints.size(); ++f) {
    ASSERT_TRUE(arap.deform(out, r.joints[f]));
    std::vector<Vec2> ring;
    for (int c : mesh.contour) ring.push_back(out[size_t(c)]);
    EXPECT_TRUE(simple(ring)) << "frame " << f;
    if (f + 1 == r.joints.size()) {
      // Every point of the last contour lies on B's drawn lock (its pixel
      // boundary), to within 3 px.
      for (const Vec2& p : ring) {
        double d = 1e9;
        for (const auto& q : b.contour) d = std::min(d, (p - q).norm());
        EXPECT_LT(d, 3.0) << p.transpose();
      }
    }
  }
}

// The same keys as RGBA drawings through the core entry the node uses
// (build_interval_plan, deformed_contour, render_interval_frame): the last
// frame is key B, so its deformed outline lies on B's drawn lock and its
// pixels cover B's.
TEST(Pipeline, CoreEntryRunsTheIntervalFromKeyImages) {
  const double turn = 35 * kPi / 180;
  auto rgba = [](const Image& mask) {
    Image img(mask.bounds(), 4);
    const Roi& r = mask.bounds();
    for (int y = r.y1; y < r.y2; ++y)
      for (int x = r.x1; x < r.x2; ++x)
        for (int c = 0; c < 4; ++c) img.pixel(x, y)[c] = mask.pixel(x, y)[0];
    return img;
  };
  const Image mask_b = lock_mask(turn);
  const Image key_a = rgba(lock_mask(0)), key_b = rgba(mask_b);
  hair::HairParams p;
  p.auto_anchor = false;
  p.anchor = Vec2(100, 180);
  p.joint_count = 6;
  p.interval.sim.wind.speed = 150;
  hair::IntervalCache cache;
  hair::IntervalPlan plan;
  ASSERT_TRUE(hair::build_interval_plan(plan, key_a.cview(), key_b.cview(), 1, 13, p, cache));
  ASSERT_EQ(plan.frames, 12);
  ASSERT_EQ(plan.locks.size(), 1u);

  std::vector<Vec2> ring;
  ASSERT_TRUE(hair::deformed_contour(ring, plan, 0, plan.frames));
  EXPECT_TRUE(simple(ring));
  for (const Vec2& q : ring) {
    // Within 3 px of one of B's pixels.
    bool near = false;
    for (int dy = -3; dy <= 3 && !near; ++dy)
      for (int dx = -3; dx <= 3 && !near; ++dx) {
        const float* m = mask_b.cview().pixel_checked(int(std::floor(q.x())) + dx, int(std::floor(q.y())) + dy);
        near = m && m[0] > 0.5f;
      }
    EXPECT_TRUE(near) << q.transpose();
  }

  Image last(key_b.bounds(), 4);
  ASSERT_TRUE(hair::render_interval_frame(plan, plan.frames, last.view()));
  long in_b = 0, covered = 0, outside = 0;
  const Roi& r = last.bounds();
  for (int y = r.y1; y < r.y2; ++y)
    for (int x = r.x1; x < r.x2; ++x) {
      const bool b = mask_b.pixel(x, y)[0] > 0.5f, drawn = last.pixel(x, y)[3] > 0.5f;
      in_b += b, covered += b && drawn, outside += drawn && !b;
    }
  ASSERT_GT(in_b, 500);
  EXPECT_GT(double(covered) / double(in_b), 0.9);
  EXPECT_LT(double(outside) / double(in_b), 0.1);
}
