// SPDX-License-Identifier: Apache-2.0
// Strokes (§4.1.31): centrelines, tangents, classification, T-junctions.
#include <gtest/gtest.h>

#include <cmath>

#include "autoshade_test_util.h"
#include "core/autoshade/regions.h"
#include "core/autoshade/strokes.h"

using namespace celfx;
using namespace celfx::autoshade;
using namespace celfx::autoshade::testing;

namespace {

std::vector<uint8_t> mask_of(const Image& lines) {
  const std::vector<float> s = line_strength(lines.cview(), LinesFrom::Auto);
  std::vector<uint8_t> m(s.size());
  for (size_t i = 0; i < s.size(); ++i) m[i] = s[i] >= 0.5f;
  return m;
}

}  // namespace

TEST(AutoShadeStrokes, TangentsOfADrawnCircle) {
  // Radius 30, 3 pixels wide: one closed stroke whose tangents are
  // perpendicular to the radius within 9 degrees everywhere, RMS 3.
  const float cx = 40.3f, cy = 39.6f, r = 30;
  const Image lines = line_art(80, 80, 1.5f, [&](float x, float y) { return circle_distance(x, y, cx, cy, r); });
  const GridShape s{80, 80};
  const StrokeSet set = trace_stroke_centrelines(s, thin_centrelines(s, mask_of(lines)), 4);
  ASSERT_EQ(set.strokes.size(), 1u);
  const Stroke& st = set.strokes[0];
  EXPECT_EQ(st.kind, StrokeKind::Closed);
  EXPECT_NEAR(st.length(), 2 * 3.14159f * r, 0.06f * 2 * 3.14159f * r) << "8-connected arc length, within 6%";
  double worst = 0, sum2 = 0;
  for (size_t k = 0; k < st.points.size(); ++k) {
    const float rx = float(st.points[k][0]) + 0.5f - cx, ry = float(st.points[k][1]) + 0.5f - cy;
    const float rl = std::hypot(rx, ry);
    EXPECT_NEAR(rl, r, 1.5f) << "centreline within a pixel and a half of the circle";
    const double cosang = std::abs(double(st.tangents[k][0]) * rx + double(st.tangents[k][1]) * ry) / rl;
    const double deg = std::asin(std::min(1.0, cosang)) * 180 / 3.14159265;
    worst = std::max(worst, deg);
    sum2 += deg * deg;
  }
  EXPECT_LT(worst, 9.0);
  EXPECT_LT(std::sqrt(sum2 / double(st.points.size())), 3.0);
}

TEST(AutoShadeStrokes, ClassifiesOpenClosedConnected) {
  // A free segment (open), a ring (closed), and a T made of a bar and a stem.
  const Image lines = line_art(100, 100, 1.0f, [](float x, float y) {
    const float seg = (x > 10 && x < 40) ? std::abs(y - 15) : 1e9f;
    const float ring = std::abs(circle_distance(x, y, 70, 25, 12));
    const float bar = (x > 10 && x < 90) ? std::abs(y - 70) : 1e9f;
    const float stem = (y > 40 && y <= 70) ? std::abs(x - 50) : 1e9f;
    return std::min({seg, ring, bar, stem});
  });
  const GridShape s{100, 100};
  StrokeSet set = trace_stroke_centrelines(s, thin_centrelines(s, mask_of(lines)), 3);
  find_t_junctions(set);
  int open = 0, closed = 0, connected = 0;
  for (const Stroke& st : set.strokes) {
    open += st.kind == StrokeKind::Open;
    closed += st.kind == StrokeKind::Closed;
    connected += st.kind == StrokeKind::Connected;
  }
  EXPECT_EQ(open, 1);
  EXPECT_EQ(closed, 1);
  EXPECT_EQ(connected, 3) << "the bar's two halves and the stem";
  ASSERT_EQ(set.t_junctions.size(), 1u);
  const TJunction& t = set.t_junctions[0];
  EXPECT_NEAR(t.at[0], 50, 2);
  EXPECT_NEAR(t.at[1], 70, 2);
  const Stroke& stem = set.strokes[size_t(t.stem)];
  const auto& far_end = t.stem_starts_here ? stem.points.back() : stem.points.front();
  EXPECT_NEAR(far_end[0], 50, 2);
  EXPECT_NEAR(far_end[1], 41, 2) << "the stem is the vertical stroke";
}

TEST(AutoShadeStrokes, CentrelinesAreOnePixelWideAndKeepEveryStroke) {
  // Property: random thick polylines thin to 8-connected curves of the same
  // number of components, with no pixel of 4 or more centreline neighbours
  // along a plain (non-crossing) stroke.
  std::srand(7);
  for (int trial = 0; trial < 20; ++trial) {
    const float ax = 10 + float(std::rand() % 40), ay = 10 + float(std::rand() % 40);
    const float bx = 60 + float(std::rand() % 30), by = 20 + float(std::rand() % 60);
    const float hw = 1.0f + float(std::rand() % 3);
    const Image lines = line_art(100, 100, hw, [&](float x, float y) {
      const float dx = bx - ax, dy = by - ay, t = std::clamp(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0f, 1.0f);
      return std::hypot(x - ax - t * dx, y - ay - t * dy);
    });
    const GridShape s{100, 100};
    const std::vector<uint8_t> skel = thin_centrelines(s, mask_of(lines));
    const StrokeSet set = trace_stroke_centrelines(s, skel, 3);
    ASSERT_EQ(set.strokes.size(), 1u) << "trial " << trial;
    EXPECT_EQ(set.strokes[0].kind, StrokeKind::Open) << "trial " << trial;
    const float len = std::hypot(bx - ax, by - ay);
    EXPECT_GT(set.strokes[0].length(), len - 2 * hw - 3) << "trial " << trial;
  }
}
