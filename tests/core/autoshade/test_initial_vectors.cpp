// SPDX-License-Identifier: Apache-2.0
// Initial vectors (§4.1.31): outward on boundaries, T-junction damping,
// patterns, guides, hair.
#include <gtest/gtest.h>

#include <cmath>

#include "autoshade_test_util.h"
#include "core/autoshade/colour_wheel.h"
#include "core/autoshade/initial_vectors.h"

using namespace celfx;
using namespace celfx::autoshade;
using namespace celfx::autoshade::testing;

namespace {

struct Drawing {
  Regions regions;
  StrokeSet strokes;
};

Drawing analyse(const Image& flats, const Image& lines) {
  Drawing d;
  const std::vector<float> st = line_strength(lines.cview(), LinesFrom::Auto);
  std::vector<uint8_t> line(st.size());
  for (size_t i = 0; i < st.size(); ++i) line[i] = st[i] >= 0.5f;
  d.regions = find_regions(flats.cview(), line, 0.04f, 16, 0.5f);
  d.strokes = trace_stroke_centrelines(d.regions.shape, thin_centrelines(d.regions.shape, line), 3);
  find_t_junctions(d.strokes);
  return d;
}

}  // namespace

TEST(AutoShadeInitialVectors, OutwardOnADisc) {
  const float c[3] = {0.8f, 0.5f, 0.5f}, cx = 32, cy = 33, r = 22;
  const Image flats = disc_flats(64, cx, cy, r, c);
  const Image lines = line_art(64, 64, 1.5f, [&](float x, float y) { return circle_distance(x, y, cx, cy, r); });
  const Drawing d = analyse(flats, lines);
  AutoShadeGeometryParams p;
  p.magnitude = 0.7f;
  const InitialVectors iv = assign_initial_vectors(d.regions, d.strokes, {}, {}, p);
  const GridShape s = d.regions.shape;
  int n = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const size_t i = s.index(x, y);
      if (iv.weight[i] == 0) continue;
      ++n;
      const float rx = float(x) + 0.5f - cx, ry = float(y) + 0.5f - cy, rl = std::hypot(rx, ry);
      EXPECT_GT(rl, r - 3) << "vectors only on the boundary (no interior stroke here)";
      const float m = std::hypot(iv.n1[i], iv.n2[i]);
      EXPECT_NEAR(m, 0.7f, 1e-5f);
      EXPECT_GT((iv.n1[i] * rx + iv.n2[i] * ry) / (m * rl), std::cos(12 * 3.14159f / 180)) << "outward within 12 deg";
    }
  EXPECT_GT(n, 100);
  EXPECT_EQ(iv.count, n);
}

TEST(AutoShadeInitialVectors, RotationAndPatterns) {
  EXPECT_FLOAT_EQ(magnitude_pattern(MagnitudePattern::Constant, 0.3f), 1.0f);
  EXPECT_FLOAT_EQ(magnitude_pattern(MagnitudePattern::RampUp, 0.25f), 0.25f);
  EXPECT_FLOAT_EQ(magnitude_pattern(MagnitudePattern::RampDown, 0.25f), 0.75f);
  EXPECT_NEAR(magnitude_pattern(MagnitudePattern::Taper, 0.5f), 1.0f, 1e-6f);
  EXPECT_NEAR(magnitude_pattern(MagnitudePattern::Taper, 0.0f), 0.0f, 1e-6f);

  const float c[3] = {0.8f, 0.5f, 0.5f};
  const Image flats = disc_flats(64, 32, 32, 20, c);
  const Image lines = line_art(64, 64, 1.5f, [](float x, float y) { return circle_distance(x, y, 32, 32, 20); });
  const Drawing d = analyse(flats, lines);
  AutoShadeGeometryParams p;
  const InitialVectors a = assign_initial_vectors(d.regions, d.strokes, {}, {}, p);
  p.rotation_deg = 90;
  const InitialVectors b = assign_initial_vectors(d.regions, d.strokes, {}, {}, p);
  for (size_t i = 0; i < a.weight.size(); ++i) {
    if (a.weight[i] == 0) continue;
    EXPECT_NEAR(b.n1[i], -a.n2[i], 1e-5f);
    EXPECT_NEAR(b.n2[i], a.n1[i], 1e-5f);
  }
}

TEST(AutoShadeInitialVectors, TJunctionDampsTheStemNearTheJunction) {
  // A region with an interior T: a horizontal bar and a vertical stem ending
  // on it. The stem's vectors are reduced near the junction by the damping
  // and reach full magnitude beyond the radius; the bar's are untouched.
  const Image flats = paint(96, 96, [](float, float, float* p) {
    p[0] = 0.7f, p[1] = 0.6f, p[2] = 0.5f, p[3] = 1;
  });
  const Image lines = line_art(96, 96, 1.0f, [](float x, float y) {
    const float bar = (x > 15 && x < 81) ? std::abs(y - 60) : 1e9f;
    const float stem = (y > 20 && y <= 60) ? std::abs(x - 48) : 1e9f;
    return std::min(bar, stem);
  });
  const Drawing d = analyse(flats, lines);
  ASSERT_EQ(d.strokes.t_junctions.size(), 1u);
  AutoShadeGeometryParams p;
  p.tjunction_damping = 0.8f;
  p.tjunction_radius = 12;
  p.interior_magnitude = 1;
  const InitialVectors iv = assign_initial_vectors(d.regions, d.strokes, {}, {}, p);
  const GridShape s = d.regions.shape;
  auto magnitude_near = [&](int x0, int y0) {
    // The strongest vector within 2 pixels (the centreline may sit a pixel off).
    float m = -1;
    for (int y = y0 - 2; y <= y0 + 2; ++y)
      for (int x = x0 - 2; x <= x0 + 2; ++x) {
        const size_t i = s.index(x, y);
        if (iv.weight[i] > 0) m = std::max(m, std::hypot(iv.n1[i], iv.n2[i]));
      }
    return m;
  };
  const float at_junction = magnitude_near(48, 57), far = magnitude_near(48, 35), bar = magnitude_near(30, 60);
  EXPECT_GT(far, 0.99f);
  EXPECT_GT(bar, 0.99f);
  EXPECT_LT(at_junction, 0.55f) << "1 - 0.8 * (1 - d / 12) within ~3 px of the junction";
  EXPECT_GT(at_junction, 0.1f);
  // Without damping the stem is uniform.
  p.tjunction_damping = 0;
  const InitialVectors undamped = assign_initial_vectors(d.regions, d.strokes, {}, {}, p);
  const size_t i = s.index(48, 50);
  if (undamped.weight[i] > 0) {
    EXPECT_NEAR(std::hypot(undamped.n1[i], undamped.n2[i]), 1.0f, 1e-5f);
  }
}

TEST(AutoShadeInitialVectors, GuidesReplaceAndHairAddsTangents) {
  const Image flats = paint(64, 64, [](float, float, float* p) {
    p[0] = 0.7f, p[1] = 0.6f, p[2] = 0.5f, p[3] = 1;
  });
  const Image lines = paint(64, 64, [](float, float, float* p) { p[0] = p[1] = p[2] = p[3] = 0; });
  const Drawing d = analyse(flats, lines);
  // A guide pixel painted pure green (120 deg) at alpha 0.5.
  Image guides(Roi(0, 0, 64, 64), 4);
  float* g = guides.pixel(20, 20);
  colour_wheel_rgb(std::cos(2.0944f), std::sin(2.0944f), 1.0f, g);
  g[3] = 0.5f;
  AutoShadeGeometryParams p;
  p.guide_magnitude = 2;
  // A vertical hair lock skeleton, root at the top.
  StrokeSet hair;
  Stroke st;
  for (int y = 50; y >= 10; --y) {
    st.points.push_back({40, y});
    st.tangents.push_back({0.0f, -1.0f});
    st.arc.push_back(float(50 - y));
  }
  hair.strokes.push_back(st);
  const InitialVectors iv = assign_initial_vectors(d.regions, d.strokes, hair, guides.cview(), p);
  const size_t gi = d.regions.shape.index(20, 20);
  ASSERT_GT(iv.weight[gi], 0);
  EXPECT_NEAR(iv.n1[gi], 1.0f * std::cos(2.0944f), 1e-3f);
  EXPECT_NEAR(iv.n2[gi], 1.0f * std::sin(2.0944f), 1e-3f);
  const size_t hi = d.regions.shape.index(40, 30);
  ASSERT_GT(iv.weight[hi], 0);
  EXPECT_NEAR(iv.n1[hi], 0.0f, 1e-5f);
  EXPECT_NEAR(iv.n2[hi], -p.hair_magnitude, 1e-5f) << "tangent, root to tip";
}

TEST(AutoShadeColourWheel, RoundTripsDirections) {
  for (int k = 0; k < 36; ++k) {
    const float a = float(k) * 10 * 3.14159265f / 180;
    float rgb[3], dx, dy;
    colour_wheel_rgb(std::cos(a), std::sin(a), 1.0f, rgb);
    ASSERT_TRUE(colour_wheel_direction(rgb, dx, dy));
    EXPECT_NEAR(dx, std::cos(a), 1e-4f);
    EXPECT_NEAR(dy, std::sin(a), 1e-4f);
  }
  float rgb[3];
  colour_wheel_rgb(1, 0, 1, rgb);
  EXPECT_EQ(rgb[0], 1.0f);
  EXPECT_EQ(rgb[1], 0.0f);
  EXPECT_EQ(rgb[2], 0.0f);
  colour_wheel_rgb(0, 0, 1, rgb);
  float dx, dy;
  EXPECT_FALSE(colour_wheel_direction(rgb, dx, dy)) << "white: no direction";
}

TEST(AutoShadeInitialVectors, StrokeKindSetsHowAnInteriorStrokeEnds) {
  // A straight stroke of 41 points, 1 px apart.
  Stroke st;
  for (int k = 0; k <= 40; ++k) {
    st.points.push_back({k, 0});
    st.tangents.push_back({1.0f, 0.0f});
    st.arc.push_back(float(k));
  }
  st.kind = StrokeKind::Open;  // both ends free: 0 there, full 10 px in
  EXPECT_FLOAT_EQ(stroke_end_factor(st, 0, 10), 0.0f);
  EXPECT_FLOAT_EQ(stroke_end_factor(st, 5, 10), 0.5f);
  EXPECT_FLOAT_EQ(stroke_end_factor(st, 20, 10), 1.0f);
  EXPECT_FLOAT_EQ(stroke_end_factor(st, 38, 10), 0.2f);
  st.kind = StrokeKind::Connected;  // its end on a junction keeps full magnitude
  st.end_junction = 0;
  EXPECT_FLOAT_EQ(stroke_end_factor(st, 0, 10), 0.0f);
  EXPECT_FLOAT_EQ(stroke_end_factor(st, 40, 10), 1.0f);
  st.kind = StrokeKind::Closed;
  st.end_junction = -1;
  EXPECT_FLOAT_EQ(stroke_end_factor(st, 0, 10), 1.0f);
  // A short open stroke fades over half its length.
  st.kind = StrokeKind::Open;
  st.points.resize(9), st.tangents.resize(9), st.arc.resize(9);
  EXPECT_FLOAT_EQ(stroke_end_factor(st, 4, 10), 1.0f);
  EXPECT_FLOAT_EQ(stroke_end_factor(st, 2, 10), 0.5f);
}
