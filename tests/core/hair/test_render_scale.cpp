// SPDX-License-Identifier: Apache-2.0
// An interval planned from proxy keys (render scale 0.5 and 0.25: the keys
// box-averaged, as a host's proxy is) against the same interval planned at
// full size. The simulation runs in full-resolution pixels whatever the
// scale (interval_plan.h), so the joint tracks of the two plans are
// directly comparable: the fact tested is that the lock is where it is at
// full size on every frame, which holds only if its skeleton does not
// depend on the scale.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/hair/interval_cache.h"
#include "core/hair/interval_plan.h"
#include "core/io/exr_io.h"

using namespace celfx;
using Vec2 = Eigen::Vector2d;

namespace {

// The RGBA of the repository's raster keys (tests/data/hair: 2 locks,
// 160x144, wind-blown from key 1 to key 13).
Image key_rgba(int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "/hair/keys.%04d.exr", frame);
  LayerSet set;
  const Status s = read_layers(set, std::string(CELFX_TEST_DATA) + name);
  EXPECT_TRUE(s) << s.message();
  const Layer* main = set.main();
  EXPECT_TRUE(main && main->image.nchannels() == 4);
  return main ? image_copy(main->image.cview()) : Image(Roi(0, 0, 1, 1), 4);
}

// A k x k box average (k divides both sides): what a host hands a node at
// render scale 1/k.
Image box_average(const Image& src, int k) {
  const Roi& r = src.bounds();
  Image out(Roi(r.x1 / k, r.y1 / k, r.x2 / k, r.y2 / k), 4);
  const Roi& o = out.bounds();
  for (int y = o.y1; y < o.y2; ++y)
    for (int x = o.x1; x < o.x2; ++x)
      for (int c = 0; c < 4; ++c) {
        double sum = 0;
        for (int j = 0; j < k; ++j)
          for (int i = 0; i < k; ++i) sum += src.pixel(x * k + i, y * k + j)[c];
        out.pixel(x, y)[c] = float(sum / (k * k));
      }
  return out;
}

struct Tracks {
  // [lock][frame][joint], full-resolution pixels.
  std::vector<std::vector<std::vector<Vec2>>> joints;
};

Tracks plan_tracks(int k) {
  const Image a = key_rgba(1), b = key_rgba(13);
  hair::HairParams p;
  p.render_scale = 1.0 / k;
  p.mesh_spacing = 4.0 / k;  // a spatial parameter: the host scales it
  hair::IntervalCache cache;
  hair::IntervalPlan plan;
  const Image pa = k == 1 ? image_copy(a.cview()) : box_average(a, k);
  const Image pb = k == 1 ? image_copy(b.cview()) : box_average(b, k);
  const Status s = hair::build_interval_plan(plan, pa.cview(), pb.cview(), 1, 13, p, cache);
  EXPECT_TRUE(s) << "scale 1/" << k << ": " << s.message();
  Tracks t;
  for (const auto& lock : plan.locks) t.joints.push_back(lock->motion->joints);
  return t;
}

double point_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// The larger of the two one-sided distances between two linkages drawn as
// polylines (every joint of one to the nearest point of the other): where
// the lock is, whatever joints DCE picked along a straight run of it.
double polyline_distance(const std::vector<Vec2>& x, const std::vector<Vec2>& y) {
  auto one_sided = [](const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
    double worst = 0;
    for (const Vec2& p : from) {
      double best = INFINITY;
      for (size_t i = 0; i + 1 < to.size(); ++i) best = std::min(best, point_to_segment(p, to[i], to[i + 1]));
      worst = std::max(worst, best);
    }
    return worst;
  };
  return std::max(one_sided(x, y), one_sided(y, x));
}

struct Distances {
  double pose = 0;  ///< polyline_distance, largest over locks and frames
  double root = 0;  ///< the first joints', largest over locks and frames
  double keys = 0;  ///< polyline_distance at the two keys (the skeletons themselves)
};

// How far two plans' linkages are apart; infinity when their shapes differ.
Distances plan_distances(const Tracks& x, const Tracks& y) {
  Distances d;
  if (x.joints.size() != y.joints.size() || x.joints.empty()) return {INFINITY, INFINITY};
  for (size_t l = 0; l < x.joints.size(); ++l) {
    if (x.joints[l].size() != y.joints[l].size()) return {INFINITY, INFINITY};
    for (size_t f = 0; f < x.joints[l].size(); ++f) {
      const std::vector<Vec2>&a = x.joints[l][f], &b = y.joints[l][f];
      if (a.size() < 2 || b.size() < 2) return {INFINITY, INFINITY};
      d.pose = std::max(d.pose, polyline_distance(a, b));
      if (f == 0 || f + 1 == x.joints[l].size()) d.keys = std::max(d.keys, polyline_distance(a, b));
      d.root = std::max(d.root, (a.front() - b.front()).norm());
    }
  }
  return d;
}

}  // namespace

// Measured: at 0.5 the linkages lie within 2.20 px of the full-size ones
// on every frame, 1.40 px at the keys, and the roots within 1.40 px; at
// 0.25 within 2.53, 1.81 and 1.42 px. (With the ends on the thresholded
// mask they were 8.05 and 8.71 px apart, the roots 2.24 and 3.00 px, with
// the anchor on whole proxy pixels 1.2 px more: a trunk stopped where the
// lock was 4 px wide, which on a tail that thins by a pixel in 8 moved
// with the pixels; and before the skeleton was grown at full resolution
// (lock_roots.h) 33 px at 0.5, while 0.25 failed, "joint 5 lies outside
// the contour".) What is left at the keys is the root: the corner of the
// lock nearest the anchor, which a proxy's box filter rounds. The joints
// DCE picks along a straight run move too, which is why the linkage is
// compared as a curve and not joint by joint.
TEST(RenderScale, ProxyKeysGiveTheFullSizeLinkages) {
  const Tracks full = plan_tracks(1), half = plan_tracks(2), quarter = plan_tracks(4);
  ASSERT_EQ(full.joints.size(), 2u);
  const Distances h = plan_distances(full, half), q = plan_distances(full, quarter);
  std::printf("linkages against the full-size plan's, largest over locks and frames: scale 0.5 %.2f px "
              "(keys %.2f, roots %.2f px), scale 0.25 %.2f px (keys %.2f, roots %.2f px)\n",
              h.pose, h.keys, h.root, q.pose, q.keys, q.root);
  // Full-resolution pixels: at the keys within 0.9 proxy pixels at 0.5 and
  // 0.5 at 0.25; on every frame within 1.75 and 1.
  EXPECT_LT(h.keys, 1.8);
  EXPECT_LT(q.keys, 2.0);
  EXPECT_LT(h.pose, 3.5);
  EXPECT_LT(q.pose, 4.0);
  EXPECT_LT(h.root, 2.0);
  EXPECT_LT(q.root, 2.0);
}
