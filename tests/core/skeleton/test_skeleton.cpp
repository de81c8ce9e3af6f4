// SPDX-License-Identifier: Apache-2.0
// extract_skeleton on shapes whose skeleton is known: a rectangle (its mid
// line), a bent strand (its centre arc), a rectangle with a spur (pruned),
// a tapered lock (rooted at its thick end); the polygon and mask inputs
// agree; results are deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/skeleton/skeleton.h"
#include "skeleton_test_util.h"

using namespace celfx;
using namespace celfx::skeleton;
using namespace celfx::skeleton::testing;

namespace {
constexpr double kPi = 3.14159265358979323846;

bool in_rect(double x, double y, double x1, double y1, double x2, double y2) {
  return x >= x1 && x < x2 && y >= y1 && y < y2;
}
}  // namespace

// A 100 x 20 rectangle: away from its ends (by more than its half width)
// the trunk is the mid line y = 20, and it spans the rectangle's length.
TEST(Skeleton, RectangleIsItsMidLine) {
  const Image m = mask_of(Roi(0, 0, 120, 40), [](double x, double y) { return in_rect(x, y, 10, 10, 110, 30); });
  Skeleton s;
  ASSERT_TRUE(extract_skeleton(s, m.cview(), 0));
  ASSERT_GE(s.trunk.size(), 80u);
  double xmin = 1e9, xmax = -1e9;
  for (const Vec2& p : s.trunk) {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    if (p.x() > 22 && p.x() < 98) { EXPECT_NEAR(p.y(), 20.0, 1.0) << p.transpose(); }
  }
  EXPECT_LE(xmin, 21);
  EXPECT_GE(xmax, 99);
  ASSERT_EQ(s.joints.size(), 8u);
  EXPECT_EQ(s.joints.front(), s.trunk.front());
  EXPECT_EQ(s.joints.back(), s.trunk.back());
  for (const Vec2& j : s.joints)
    if (j.x() > 22 && j.x() < 98) { EXPECT_NEAR(j.y(), 20.0, 1.0); }
  // No link shorter than half the mean link.
  const double mean_link = polyline_length(s.trunk) / double(s.joints.size() - 1);
  for (size_t k = 1; k < s.joints.size(); ++k) EXPECT_GE((s.joints[k] - s.joints[k - 1]).norm(), 0.5 * mean_link);
  // Radius along the mid line: half the width.
  for (size_t k = 0; k < s.trunk.size(); ++k)
    if (s.trunk[k].x() > 30 && s.trunk[k].x() < 90) { EXPECT_NEAR(s.trunk_radius[k], 10.0, 1.0); }
}

// A strand bent through 120 degrees (annulus sector, radii 40 and 56): the
// trunk follows the centre arc r = 48.
TEST(Skeleton, BentStrandFollowsCentreCurve) {
  const double cx = 70, cy = 10;
  auto inside = [&](double x, double y) {
    const double r = std::hypot(x - cx, y - cy), a = std::atan2(y - cy, x - cx);
    return r >= 40 && r < 56 && a >= 0 && a <= 2 * kPi / 3;
  };
  const Image m = mask_of(Roi(0, 0, 140, 80), inside);
  Skeleton s;
  ASSERT_TRUE(extract_skeleton(s, m.cview(), 0));
  double amin = 10, amax = -10;
  for (const Vec2& p : s.trunk) {
    const double r = std::hypot(p.x() - cx, p.y() - cy), a = std::atan2(p.y() - cy, p.x() - cx);
    amin = std::min(amin, a);
    amax = std::max(amax, a);
    if (a > 0.25 && a < 2 * kPi / 3 - 0.25) { EXPECT_NEAR(r, 48.0, 1.5) << p.transpose(); }
  }
  EXPECT_LT(amin, 0.25);
  EXPECT_GT(amax, 2 * kPi / 3 - 0.25);
  // The joints bend with it: every joint lies in the strand.
  for (const Vec2& j : s.joints) EXPECT_TRUE(inside(j.x(), j.y())) << j.transpose();
}

// A 4 x 4 bump on the rectangle's top grows a branch into it; DSE removes
// it (its disks add under 2 % of the reconstruction), pruning off keeps it.
TEST(Skeleton, PruningRemovesSpur) {
  auto inside = [](double x, double y) { return in_rect(x, y, 10, 10, 110, 30) || in_rect(x, y, 58, 30, 62, 34); };
  const Image m = mask_of(Roi(0, 0, 120, 44), inside);
  auto reaches_bump = [](const Skeleton& s) {
    for (const Polyline& b : s.branches)
      for (const Vec2& p : b)
        if (p.y() > 25 && p.x() > 50 && p.x() < 70) return true;
    return false;
  };
  SkeletonParams keep;
  keep.prune_area_loss = 0;
  Skeleton unpruned, pruned;
  ASSERT_TRUE(extract_skeleton(unpruned, m.cview(), 0, keep));
  ASSERT_TRUE(extract_skeleton(pruned, m.cview(), 0));
  EXPECT_TRUE(reaches_bump(unpruned));
  EXPECT_FALSE(reaches_bump(pruned));
  ASSERT_FALSE(pruned.pruning.removed_relevance.empty());
  for (double w : pruned.pruning.removed_relevance) {
    EXPECT_GE(w, 0.98);
    EXPECT_LE(w, 1.0);
  }
  EXPECT_LE(pruned.pruning.area_after, pruned.pruning.area_before);
  // The trunk does not enter the bump either way.
  for (const Vec2& p : pruned.trunk)
    if (p.x() > 22 && p.x() < 98) { EXPECT_NEAR(p.y(), 20.0, 1.0); }
}

// A lock tapering from 24 pixels at x = 10 to a point at x = 130: rooted at
// the thick end; a root hint at the tip reverses it.
TEST(Skeleton, TaperedLockIsRootedAtItsThickEnd) {
  auto inside = [](double x, double y) {
    if (x < 10 || x > 130) return false;
    const double half = 12.0 * (130 - x) / 120.0;
    return std::abs(y - 30) <= half;
  };
  const Image m = mask_of(Roi(0, 0, 140, 60), inside);
  Skeleton s;
  ASSERT_TRUE(extract_skeleton(s, m.cview(), 0));
  ASSERT_GE(s.trunk.size(), 2u);
  EXPECT_LT(s.trunk.front().x(), s.trunk.back().x());
  SkeletonParams hint;
  hint.root_hint = Vec2(135, 30);
  Skeleton r;
  ASSERT_TRUE(extract_skeleton(r, m.cview(), 0, hint));
  EXPECT_GT(r.trunk.front().x(), r.trunk.back().x());
  EXPECT_NEAR(double(r.trunk.size()), double(s.trunk.size()), 2.0);
  // The re-aimed ends reach the lock's ends: the root edge at x = 10, and
  // towards the tip at x = 130 where the lock is still 3 px wide (x = 115:
  // an end keeps a pixel between itself and the contour).
  EXPECT_LT(s.trunk.front().x(), 13.0);
  EXPECT_GT(s.trunk.back().x(), 112.0);
}

// tip_width carries the tip along the antialiased alpha to where the ink
// across the lock falls under that many pixels: on a wedge whose width
// falls by 0.2 px a pixel (0.2 (130 - x)), 2 px of ink is at x = 120, a
// point of the drawing, not of its pixels (the mask's trunk stops near
// x = 113, where the width is about 3.4 px, moving with the sampling).
// Tilted by 0.1 rad so that no row lines up with the axis.
TEST(Skeleton, TipWidthEndsWhereTheInkIsThatWide) {
  const double c = std::cos(0.1), sn = std::sin(0.1);
  auto inside = [&](double x, double y) {
    const double u = c * (x - 10) + sn * (y - 30) + 10, v = -sn * (x - 10) + c * (y - 30);
    return u >= 10 && u <= 130 && std::abs(v) <= 12.0 * (130 - u) / 120.0;
  };
  const Image m = coverage_of(Roi(0, 0, 140, 60), inside);
  for (double width : {2.0, 4.0}) {
    SkeletonParams p;
    p.root_hint = Vec2(0, 30);
    p.tip_width = width;
    Skeleton s;
    ASSERT_TRUE(extract_skeleton(s, m.cview(), 0, p));
    const Vec2 tip = s.trunk.back();
    const double u = c * (tip.x() - 10) + sn * (tip.y() - 30) + 10, v = -sn * (tip.x() - 10) + c * (tip.y() - 30);
    EXPECT_NEAR(u, 130 - width / 0.2, 1.0) << "tip_width " << width;
    EXPECT_LT(std::abs(v), 0.5) << "tip_width " << width;  // on the centre line
  }
}

// root_on_alpha puts a contour root on the alpha's 0.5 line, half a pixel
// inside: a bar whose left edge is at x = 10.3 (antialiased), rooted from
// a point level with its middle, starts at (10.8, 20.3); the nearest
// boundary cell's centre is (10.5, 20.5) or (10.5, 19.5).
TEST(Skeleton, RootOnAlphaIsOnTheEdgeNotOnACell) {
  const Image m = coverage_of(Roi(0, 0, 130, 40), [](double x, double y) { return in_rect(x, y, 10.3, 10.3, 110.3, 30.3); });
  SkeletonParams p;
  p.root = Vec2(0, 20.3);
  p.root_on_contour = true;
  p.root_on_alpha = true;
  Skeleton s;
  ASSERT_TRUE(extract_skeleton(s, m.cview(), 0, p));
  EXPECT_NEAR(s.root.x(), 10.8, 0.1);
  EXPECT_NEAR(s.root.y(), 20.3, 0.1);
  p.root_on_alpha = false;
  ASSERT_TRUE(extract_skeleton(s, m.cview(), 0, p));
  EXPECT_NEAR(s.root.x(), 10.5, 1e-9);
}

// A root (where the lock hangs from the head) starts the trunk: given
// inside the lock it is the first trunk point and joint exactly, the trunk
// reaching it by a run of about a pixel a step; with root_on_contour it is
// the contour point nearest the point given. corresponding_root finds the
// same place on another drawing of the lock (here the lock moved).
TEST(Skeleton, RootStartsTheTrunk) {
  const Image m = mask_of(Roi(0, 0, 120, 40), [](double x, double y) { return in_rect(x, y, 10, 10, 110, 30); });
  SkeletonParams p;
  p.root = Vec2(12.5, 26.5);  // inside, near the left end's upper corner
  Skeleton s;
  ASSERT_TRUE(extract_skeleton(s, m.cview(), 0, p));
  EXPECT_EQ(s.trunk.front(), *p.root);
  EXPECT_EQ(s.joints.front(), *p.root);
  EXPECT_EQ(s.root, *p.root);
  EXPECT_GT(s.trunk.back().x(), 90);  // rooted at the left end
  for (size_t k = 1; k < s.trunk.size(); ++k) EXPECT_LT((s.trunk[k] - s.trunk[k - 1]).norm(), 1.6) << k;
  ASSERT_EQ(s.joints.size(), 8u);

  p.root = Vec2(0, 50);  // up and left of the lock
  p.root_on_contour = true;
  Skeleton c;
  ASSERT_TRUE(extract_skeleton(c, m.cview(), 0, p));
  double best = 1e9;
  for (const Vec2& q : c.contour) best = std::min(best, (q - *p.root).norm());
  EXPECT_NEAR((c.trunk.front() - *p.root).norm(), best, 1e-9);
  EXPECT_NEAR(c.trunk.front().x(), 10.5, 1e-9);  // the upper left corner's cell
  EXPECT_NEAR(c.trunk.front().y(), 29.5, 1e-9);
  EXPECT_EQ(c.joints.front(), c.trunk.front());

  // The lock 20 px right and 3 px up: its root moves with it.
  const Image moved = mask_of(Roi(0, 0, 140, 40), [](double x, double y) { return in_rect(x, y, 30, 13, 130, 33); });
  SkeletonParams g;
  g.root_hint = Vec2(20, 50);
  Skeleton b;
  ASSERT_TRUE(extract_skeleton(b, moved.cview(), 0, g));
  const Vec2 rb = corresponding_root(c, b);
  EXPECT_NEAR(rb.x(), 30.5, 1.0) << rb.transpose();
  EXPECT_NEAR(rb.y(), 32.5, 1.0) << rb.transpose();
}

// The same rectangle as a polygon (edges between pixel centres' rows) and
// as a mask: the same trunk.
TEST(Skeleton, PolygonAndMaskAgree) {
  const Image m = mask_of(Roi(0, 0, 120, 40), [](double x, double y) { return in_rect(x, y, 10, 10, 110, 30); });
  const Polyline poly{Vec2(10, 10), Vec2(110, 10), Vec2(110, 30), Vec2(10, 30)};
  Skeleton a, b;
  ASSERT_TRUE(extract_skeleton(a, m.cview(), 0));
  ASSERT_TRUE(extract_skeleton(b, poly));
  ASSERT_EQ(a.trunk.size(), b.trunk.size());
  for (size_t k = 0; k < a.trunk.size(); ++k) EXPECT_EQ(a.trunk[k], b.trunk[k]);
}

TEST(Skeleton, DeterministicAndInside) {
  auto inside = [](double x, double y) {
    return std::hypot((x - 60) / 50, (y - 30) / 12) < 1 && !(std::hypot(x - 80, y - 40) < 6);
  };
  const Image m = mask_of(Roi(0, 0, 120, 60), inside);
  Skeleton a, b;
  ASSERT_TRUE(extract_skeleton(a, m.cview(), 0));
  ASSERT_TRUE(extract_skeleton(b, m.cview(), 0));
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (size_t k = 0; k < a.joints.size(); ++k) EXPECT_EQ(a.joints[k], b.joints[k]);
  for (const Polyline& br : a.branches)
    for (const Vec2& p : br) {
      EXPECT_EQ(p.x() - std::floor(p.x()), 0.5);
      EXPECT_EQ(p.y() - std::floor(p.y()), 0.5);
    }
  // Trunk and joints lie inside the lock.
  for (const Vec2& p : a.trunk) EXPECT_TRUE(inside(p.x(), p.y())) << p.transpose();
}

TEST(Skeleton, RejectsBadInput) {
  Skeleton s;
  const Image empty(Roi(0, 0, 8, 8), 1);
  EXPECT_EQ(extract_skeleton(s, empty.cview(), 0).code(), StatusCode::BadInput);
  const Image one = mask_of(Roi(0, 0, 8, 8), [](double, double) { return true; });
  EXPECT_EQ(extract_skeleton(s, one.cview(), 1).code(), StatusCode::BadParam);
  SkeletonParams p;
  p.joint_count = 1;
  EXPECT_EQ(extract_skeleton(s, one.cview(), 0, p).code(), StatusCode::BadParam);
  EXPECT_EQ(extract_skeleton(s, Polyline{Vec2(0, 0), Vec2(1, 1)}).code(), StatusCode::BadInput);
}

// A lock in a whole HD frame, away from the origin and with negative
// bounds, gives the tight image's skeleton moved with it (the grid covers
// the lock's bounding box only).
TEST(Skeleton, PlacementInLargeFrame) {
  const Image tight = mask_of(Roi(0, 0, 120, 40), [](double x, double y) { return in_rect(x, y, 10, 10, 110, 30); });
  const Image big = mask_of(Roi(-100, -50, 1820, 1030),
                            [](double x, double y) { return in_rect(x, y, 10 + 700, 10 + 400, 110 + 700, 30 + 400); });
  Skeleton a, b;
  ASSERT_TRUE(extract_skeleton(a, tight.cview(), 0));
  ASSERT_TRUE(extract_skeleton(b, big.cview(), 0));
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (size_t k = 0; k < a.joints.size(); ++k) EXPECT_LT((b.joints[k] - a.joints[k] - Vec2(700, 400)).norm(), 1e-9);
}

// Forty random locks (a tapering band along a random arc, any direction):
// the trunk runs inside the lock from the root end to the tip end, the
// joints are as many as asked, no link is shorter than half the mean.
TEST(Skeleton, RandomLocksProperties) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const double heading = 2 * kPi * u(rng), bend = (u(rng) - 0.5) * 2.0, len = 60 + 80 * u(rng);
    const double half_root = 5 + 7 * u(rng);
    const Vec2 root(100, 100);
    // The lock's centre line c(s), s in [0, len], turning by `bend` in all.
    auto centre_at = [&](double s) {
      const double a = heading + bend * s / len;
      if (std::abs(bend) < 1e-9) return Vec2(root + s * Vec2(std::cos(heading), std::sin(heading)));
      const double k = bend / len;
      return Vec2(root + Vec2(std::sin(a) - std::sin(heading), std::cos(heading) - std::cos(a)) / k);
    };
    std::vector<Vec2> samples;
    for (int i = 0; i <= 400; ++i) samples.push_back(centre_at(len * i / 400.0));
    auto inside = [&](double x, double y) {
      for (int i = 0; i <= 400; ++i) {
        const double half = half_root * (1 - i / 400.0) + 1.0;
        if ((Vec2(x, y) - samples[size_t(i)]).squaredNorm() <= half * half) return true;
      }
      return false;
    };
    // The mask, disk by disk (the same disks as `inside`).
    Image m(Roi(-60, -60, 260, 260), 1);
    for (int i = 0; i <= 400; ++i) {
      const double half = half_root * (1 - i / 400.0) + 1.0;
      const Vec2& c = samples[size_t(i)];
      for (int y = int(std::floor(c.y() - half)) - 1; y <= int(std::ceil(c.y() + half)); ++y)
        for (int x = int(std::floor(c.x() - half)) - 1; x <= int(std::ceil(c.x() + half)); ++x)
          if (m.bounds().contains(x, y) && (Vec2(x + 0.5, y + 0.5) - c).squaredNorm() <= half * half)
            m.pixel(x, y)[0] = 1.0f;
    }
    SkeletonParams p;
    p.joint_count = 5 + trial % 6;
    p.root_hint = root;
    Skeleton s;
    ASSERT_TRUE(extract_skeleton(s, m.cview(), 0, p)) << "trial " << trial;
    ASSERT_EQ(int(s.joints.size()), p.joint_count) << "trial " << trial;
    for (const Vec2& q : s.trunk) EXPECT_TRUE(inside(q.x(), q.y())) << "trial " << trial << " " << q.transpose();
    EXPECT_LT((s.trunk.front() - root).norm(), half_root + 4) << "trial " << trial;
    EXPECT_LT((s.trunk.back() - samples.back()).norm(), 0.25 * len) << "trial " << trial;
    const double mean_link = polyline_length(s.trunk) / double(s.joints.size() - 1);
    for (size_t k = 1; k < s.joints.size(); ++k)
      EXPECT_GE((s.joints[k] - s.joints[k - 1]).norm(), 0.5 * mean_link - 1e-9) << "trial " << trial;
  }
}
