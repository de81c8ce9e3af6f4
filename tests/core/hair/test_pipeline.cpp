// SPDX-License-Identifier: Apache-2.0
// The core pipeline of the node, end to end on drawn masks: the skeletons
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
